// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Runs the real quadrobot-calibrate binary of this build (tests of its command line) and
// writes recorded-capture folders the way a live session would leave them.

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace quadrobot::vision::test {

struct CliResult {
    int exitCode = -1;
    std::string output; ///< stdout and stderr
};

/// quadrobot-calibrate \a args (already shell-quoted where needed).
inline CliResult runCalibrate(const std::string &args) {
    const std::string cmd =
        std::string(QUADROBOT_BINARY_DIR) + "/bin/quadrobot-calibrate " + args + " 2>&1";
    CliResult r;
    FILE *pipe = ::popen(cmd.c_str(), "r");
    if (!pipe)
        return r;
    std::array<char, 4096> buf{};
    size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
        r.output.append(buf.data(), n);
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// A "continuous recording" of a board held still: \a frame written once and linked
/// \a copies - 1 more times as frame_000.png, frame_001.png, ... in \a dir, plus
/// projected_origin.txt holding \a origin (where that folder's pattern was projected).
inline void writeStillRecording(const std::filesystem::path &dir, const cv::Mat &frame, int copies,
                                const std::string &origin) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    const fs::path first = dir / "frame_000.png";
    cv::imwrite(first.string(), frame);
    for (int i = 1; i < copies; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.png", i);
        fs::create_symlink(first.filename(), dir / name);
    }
    std::ofstream(dir / "projected_origin.txt") << origin << "\n";
}

inline int countLines(const std::string &text, const std::string &prefix) {
    int n = 0;
    size_t at = 0;
    while ((at = text.find(prefix, at)) != std::string::npos) {
        if (at == 0 || text[at - 1] == '\n')
            ++n;
        at += prefix.size();
    }
    return n;
}

} // namespace quadrobot::vision::test
