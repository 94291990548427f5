// SPDX-License-Identifier: GPL-3.0-or-later
// RGB-D sources without PCL headers (the PCD parser itself is in pcl_pipeline.cpp).
#include "quadrobot/vision/rgbd_source.h"
#include "quadrobot/vision/tabletop_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <regex>
#include <sstream>

namespace quadrobot::vision {

bool RgbdPoint::isValid() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

std::size_t RgbdFrame::validCount() const {
    return std::size_t(std::count_if(points.begin(), points.end(),
                                     [](const RgbdPoint &p) { return p.isValid(); }));
}

const char *shapeName(ObjectShape shape) {
    switch (shape) {
    case ObjectShape::Model:
        return "model";
    case ObjectShape::Cylinder:
        return "cylinder";
    case ObjectShape::Sphere:
        return "sphere";
    case ObjectShape::Box:
        return "box";
    }
    return "box";
}

std::optional<double> timestampFromFileName(const std::string &fileName) {
    // PCL's openni grabber / pcl_openni_grab_frame name: frame_YYYYMMDDTHHMMSS.ffffff.pcd
    static const std::regex kStamp(R"((\d{4})(\d{2})(\d{2})T(\d{2})(\d{2})(\d{2})(\.\d+)?)");
    std::smatch m;
    if (!std::regex_search(fileName, m, kStamp))
        return std::nullopt;
    std::tm tm{};
    tm.tm_year = std::stoi(m[1]) - 1900;
    tm.tm_mon = std::stoi(m[2]) - 1;
    tm.tm_mday = std::stoi(m[3]);
    tm.tm_hour = std::stoi(m[4]);
    tm.tm_min = std::stoi(m[5]);
    tm.tm_sec = std::stoi(m[6]);
    const double whole = double(timegm(&tm));
    const double frac = m[7].matched ? std::stod("0" + m[7].str()) : 0.0;
    return whole + frac;
}

namespace {
double wallClockSeconds() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}
} // namespace

PcdFileSource::PcdFileSource(std::filesystem::path path, bool repeat)
    : m_path(std::move(path)), m_repeat(repeat) {}

std::optional<RgbdFrame> PcdFileSource::grab(std::string *error) {
    if (m_done) {
        if (error)
            *error = "end of sequence";
        return std::nullopt;
    }
    if (!m_cached) {
        m_cached = loadPcd(m_path, error);
        if (!m_cached)
            return std::nullopt;
    }
    if (!m_repeat)
        m_done = true;
    RgbdFrame frame = *m_cached;
    frame.timestamp = wallClockSeconds();
    return frame;
}

std::string PcdFileSource::describe() const { return "PCD file " + m_path.string(); }

PcdSequenceSource::PcdSequenceSource(std::filesystem::path folder, bool loop, double periodSec)
    : m_folder(std::move(folder)), m_loop(loop), m_period(periodSec) {
    std::error_code ec;
    for (const auto &entry : std::filesystem::directory_iterator(m_folder, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".pcd")
            m_files.push_back(entry.path());
    std::sort(m_files.begin(), m_files.end());
}

std::optional<RgbdFrame> PcdSequenceSource::grab(std::string *error) {
    if (m_files.empty()) {
        if (error)
            *error = m_folder.string() + ": no .pcd files";
        return std::nullopt;
    }
    if (m_next >= m_files.size()) {
        if (!m_loop) {
            if (error)
                *error = "end of sequence";
            return std::nullopt;
        }
        m_next = 0;
        m_loopOffset = m_lastStamp + m_period; // the replay continues after the last frame
    }
    const auto &path = m_files[m_next++];
    auto frame = loadPcd(path, error);
    if (!frame)
        return std::nullopt;
    const auto stamp = timestampFromFileName(path.filename().string());
    double t;
    if (stamp) {
        if (m_loopOffset > 0.0) {
            const double first = timestampFromFileName(m_files.front().filename().string())
                                     .value_or(*stamp);
            t = m_loopOffset + (*stamp - first);
        } else {
            t = *stamp;
        }
    } else {
        t = (m_next == 1 && m_loopOffset == 0.0) ? 0.0 : m_lastStamp + m_period;
    }
    frame->timestamp = t;
    m_lastStamp = t;
    return frame;
}

std::string PcdSequenceSource::describe() const {
    return "PCD sequence " + m_folder.string() + " (" + std::to_string(m_files.size()) +
           " frames)";
}

std::unique_ptr<RgbdSource> openRgbdSource(const std::filesystem::path &path, bool loop,
                                           std::string *error) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return std::make_unique<PcdSequenceSource>(path, loop);
    if (std::filesystem::is_regular_file(path, ec))
        return std::make_unique<PcdFileSource>(path, loop);
    if (error)
        *error = path.string() + ": no such file or folder";
    return nullptr;
}

std::optional<ObjectModel> loadObjectModel(const std::filesystem::path &path,
                                           std::string *error) {
    ObjectModel model;
    model.name = path.stem().string();
    const std::string ext = path.extension().string();
    if (ext == ".pcd") {
        auto frame = loadPcd(path, error);
        if (!frame)
            return std::nullopt;
        for (const auto &p : frame->points)
            if (p.isValid())
                model.points.emplace_back(p.x, p.y, p.z);
    } else if (ext == ".obj") {
        std::ifstream in(path);
        if (!in) {
            if (error)
                *error = path.string() + ": no such file";
            return std::nullopt;
        }
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line)) {
            ++lineNo;
            if (line.rfind("v ", 0) != 0)
                continue;
            std::istringstream s(line.substr(2));
            float x;
            float y;
            float z;
            if (!(s >> x >> y >> z)) {
                if (error)
                    *error = path.string() + ":" + std::to_string(lineNo) + ":1: bad vertex";
                return std::nullopt;
            }
            model.points.emplace_back(x, y, z);
        }
    } else {
        if (error)
            *error = path.string() + ": unknown model format (want .pcd or .obj)";
        return std::nullopt;
    }
    if (model.points.empty()) {
        if (error)
            *error = path.string() + ": model has no points";
        return std::nullopt;
    }
    return model;
}

} // namespace quadrobot::vision
