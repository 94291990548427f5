// SPDX-License-Identifier: GPL-3.0-or-later
// Vision readers (vision/src/stereo): PFM disparity maps (QUADROBOT_FUZZ_PFM) and
// Middlebury calib.txt (QUADROBOT_FUZZ_CALIB). Both must either return a value or throw
// std::runtime_error naming the file.
#include "fuzzinput.h"

#include "quadrobot/vision/middlebury.h"
#include "quadrobot/vision/pfm.h"

#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
#if defined(QUADROBOT_FUZZ_PFM)
    const char *suffix = ".pfm";
#else
    const char *suffix = ".txt";
#endif
    const QString path = quadrobot::fuzz::scratchFile(quadrobot::fuzz::bytes(data, size), suffix);
    const std::string file = path.toStdString();
    try {
#if defined(QUADROBOT_FUZZ_PFM)
        const cv::Mat image = quadrobot::vision::readPfm(file);
        if (image.empty() || (image.type() != CV_32FC1 && image.type() != CV_32FC3))
            quadrobot::fuzz::fail("readPfm returned an empty or non-float image");
#else
        quadrobot::vision::readMiddleburyCalib(file);
#endif
    } catch (const std::runtime_error &e) {
        if (std::string(e.what()).find(file) == std::string::npos)
            quadrobot::fuzz::fail("error message does not name the file");
    }
    return 0;
}
