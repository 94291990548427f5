// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/stereo_algorithm.h"

#include "quadrobot/vision/stereo_matchers.h"

#include <opencv2/imgproc.hpp>

#include <sstream>
#include <stdexcept>

namespace quadrobot::vision {
namespace {

class SgbmAlgorithm final : public StereoAlgorithm {
public:
    explicit SgbmAlgorithm(int numDisparities) {
        SgbmParams p;
        p.numDisparities = numDisparities;
        // Colour input as in OpenCV's stereo_match sample (the Middlebury SGBM entries).
        m_sgbm = createSgbm(p, 3);
    }
    cv::Mat compute(const cv::Mat &left, const cv::Mat &right) override {
        return computeDisparityFloat(*m_sgbm, left, right);
    }

private:
    cv::Ptr<cv::StereoSGBM> m_sgbm;
};

class BmAlgorithm final : public StereoAlgorithm {
public:
    explicit BmAlgorithm(int numDisparities)
        : m_bm(createBm(numDisparities)) {}
    cv::Mat compute(const cv::Mat &left, const cv::Mat &right) override {
        cv::cvtColor(left, m_left, cv::COLOR_BGR2GRAY); // StereoBM takes grey only
        cv::cvtColor(right, m_right, cv::COLOR_BGR2GRAY);
        return computeDisparityFloat(*m_bm, m_left, m_right);
    }

private:
    cv::Ptr<cv::StereoBM> m_bm;
    cv::Mat m_left;
    cv::Mat m_right;
};

class CyclopsAlgorithm final : public StereoAlgorithm {
public:
    explicit CyclopsAlgorithm(const CyclopsParams &params)
        : m_cyclops(params) {}
    cv::Mat compute(const cv::Mat &left, const cv::Mat &right) override {
        return m_cyclops.compute(left, right);
    }
    const CyclopsStageTimes *stageTimes() const override { return &m_cyclops.lastStageTimes(); }
    const CyclopsStats *stats() const override { return &m_cyclops.lastStats(); }

private:
    Cyclops m_cyclops;
};

int toInt(const std::string &key, const std::string &value) {
    std::size_t used = 0;
    int v = 0;
    try {
        v = std::stoi(value, &used);
    } catch (const std::exception &) {
        used = 0;
    }
    if (used == 0 || used != value.size())
        throw std::invalid_argument("Cyclops option '" + key + "': not an integer: '" + value +
                                    "'");
    return v;
}

double toDouble(const std::string &key, const std::string &value) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(value, &used);
    } catch (const std::exception &) {
        used = 0;
    }
    if (used == 0 || used != value.size())
        throw std::invalid_argument("Cyclops option '" + key + "': not a number: '" + value + "'");
    return v;
}

} // namespace

CyclopsParams parseCyclopsOptions(const std::string &options, CyclopsParams p) {
    std::istringstream in(options);
    std::string item;
    while (std::getline(in, item, ':')) {
        if (item.empty())
            continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw std::invalid_argument("Cyclops option '" + item + "': expected key=value");
        const std::string key = item.substr(0, eq);
        const std::string value = item.substr(eq + 1);
        if (key == "h")
            p.subImageHeight = toInt(key, value);
        else if (key == "overlap")
            p.subImageOverlap = toInt(key, value);
        else if (key == "colour")
            p.useColour = toInt(key, value) != 0;
        else if (key == "bright")
            p.detectBright = toInt(key, value) != 0;
        else if (key == "dark")
            p.detectDark = toInt(key, value) != 0;
        else if (key == "delta")
            p.mserDelta = toInt(key, value);
        else if (key == "minarea")
            p.mserMinArea = toInt(key, value);
        else if (key == "maxarea")
            p.mserMaxArea = toInt(key, value);
        else if (key == "size")
            p.normalizedSize = toInt(key, value);
        else if (key == "overlapmin")
            p.minVerticalOverlap = toDouble(key, value);
        else if (key == "maxsad")
            p.maxSad = toDouble(key, value);
        else if (key == "radius")
            p.searchRadius = toInt(key, value);
        else if (key == "margin")
            p.roiMargin = toInt(key, value);
        else if (key == "block")
            p.sgbmBlockSize = toInt(key, value);
        else if (key == "threeway")
            p.sgbmThreeWay = toInt(key, value) != 0;
        else if (key == "tiles")
            p.stripTiles = toInt(key, value);
        else if (key == "levels")
            p.frontEndLevels = toInt(key, value);
        else if (key == "wholeroi")
            p.copyWholeRoi = toInt(key, value) != 0;
        else if (key == "edges")
            p.edgeRange = toInt(key, value) != 0;
        else if (key == "edgediff")
            p.maxEdgeDisagreement = toInt(key, value);
        else if (key == "mutual")
            p.mutualBest = toInt(key, value) != 0;
        else if (key == "border")
            p.rangeBorderReject = toInt(key, value);
        else if (key == "skip")
            p.skipCoveredFraction = toDouble(key, value);
        else if (key == "gap")
            p.maxFillGap = toInt(key, value);
        else if (key == "slope")
            p.fillSlopeTolerance = static_cast<float>(toDouble(key, value));
        else if (key == "matcher" && value == "sgbm")
            p.finalMatcher = CyclopsFinalMatcher::Sgbm;
        else if (key == "matcher" && value == "census")
            p.finalMatcher = CyclopsFinalMatcher::Census;
        else if (key == "matcher" && value == "strip")
            p.finalMatcher = CyclopsFinalMatcher::SgbmStrip;
        else if (key == "fill" && (value == "none" || value == "scanline"))
            p.holeFilling =
                value == "none" ? CyclopsHoleFilling::None : CyclopsHoleFilling::Scanline;
        else
            throw std::invalid_argument("unknown Cyclops option '" + item + "'");
    }
    return p;
}

CyclopsParams tunedCyclopsParams() {
    // Each choice measured on trainingQ against the thesis configuration (docs/stereo.md).
    CyclopsParams p;
    p.frontEndLevels = 1;    // MSER/normalise/match at half size: ~4x cheaper front end
    p.normalizedSize = 25;   // 25x25 I_f suffices once regions are half size
    p.mutualBest = true;     // halves the wrong region matches
    p.edgeRange = true;      // occlusion-cut regions keep one correct edge
    p.rangeBorderReject = 1; // values at the range ends are mostly out-of-range truths
    p.finalMatcher = CyclopsFinalMatcher::SgbmStrip;
    p.sgbmThreeWay = true; // 3-path SGBM: as accurate here (bad 12.9 vs 14.4%), faster
    p.subImageHeight = 70; // fewer, taller strips: fewer SGBM calls, fewer seams
    return p;
}

std::unique_ptr<StereoAlgorithm> createStereoAlgorithm(const std::string &spec,
                                                       int numDisparities) {
    const auto colon = spec.find(':');
    const std::string name = spec.substr(0, colon);
    const std::string options = colon == std::string::npos ? "" : spec.substr(colon + 1);
    if (name == "sgbm" && options.empty())
        return std::make_unique<SgbmAlgorithm>(numDisparities);
    if (name == "bm" && options.empty())
        return std::make_unique<BmAlgorithm>(numDisparities);
    if (name == "cyclops" || name == "cyclops-thesis") {
        CyclopsParams base = name == "cyclops" ? tunedCyclopsParams() : CyclopsParams{};
        base.numDisparities = numDisparities;
        return std::make_unique<CyclopsAlgorithm>(parseCyclopsOptions(options, base));
    }
    throw std::invalid_argument("unknown algorithm '" + spec +
                                "' (sgbm, bm, cyclops[:opts], cyclops-thesis[:opts])");
}

} // namespace quadrobot::vision
