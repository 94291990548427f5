// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/cyclops.h"

#include "quadrobot/vision/stereo_matchers.h"
#include "quadrobot/vision/stereo_metrics.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <limits>
#include <stdexcept>

namespace quadrobot::vision {
namespace {

// Stage times are CPU time of the calling thread: Cyclops runs on that thread, and on a shared
// machine the wall clock also counts the time other processes had the core (docs/stereo.md).
struct Clock {
    using time_point = double;
    static double now() {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
};

double secondsSince(Clock::time_point start) {
    return Clock::now() - start;
}

// The thesis's maxSad of 120000 was stated for 50x50 normalised images (5.5.1).
constexpr double kThesisNormalizedArea = 50.0 * 50.0;

// Census window 5x5 = 24 comparisons with the centre: fits a 32-bit word, and 5x5 is the
// usual trade-off between robustness and blurring object borders at quarter resolution.
constexpr int kCensusRadius = 2;
// Hamming costs are summed over a 5x5 window: a single census code is too noisy for
// winner-take-all, a larger window blurs the region borders the MSERs give us.
constexpr int kCensusAggregation = 5;
// Best aggregated cost must beat the best cost outside +-1 of it by this factor, else the
// pixel is ambiguous and left invalid (the same role as SGBM's uniquenessRatio 10%).
constexpr float kCensusUniqueness = 0.9f;

int roundUpTo16(int value) {
    return std::max(16, (value + 15) / 16 * 16);
}

double boxCentreX(const cv::Rect &box) {
    return box.x + box.width / 2.0;
}

cv::Mat census5x5(const cv::Mat &grey) {
    cv::Mat padded;
    cv::copyMakeBorder(grey, padded, kCensusRadius, kCensusRadius, kCensusRadius, kCensusRadius,
                       cv::BORDER_REPLICATE);
    cv::Mat codes(grey.size(), CV_32S);
    for (int y = 0; y < grey.rows; ++y) {
        std::uint32_t *out = reinterpret_cast<std::uint32_t *>(codes.ptr<int>(y));
        for (int x = 0; x < grey.cols; ++x) {
            const std::uint8_t centre =
                padded.at<std::uint8_t>(y + kCensusRadius, x + kCensusRadius);
            std::uint32_t code = 0;
            for (int dy = 0; dy <= 2 * kCensusRadius; ++dy) {
                const std::uint8_t *row = padded.ptr<std::uint8_t>(y + dy) + x;
                for (int dx = 0; dx <= 2 * kCensusRadius; ++dx) {
                    if (dy == kCensusRadius && dx == kCensusRadius)
                        continue;
                    code = (code << 1) | (row[dx] < centre ? 1u : 0u);
                }
            }
            out[x] = code;
        }
    }
    return codes;
}

// Where a matched region's final-stage search happens (thesis 4.3.4).
struct RoiWindow {
    int top = 0;
    int bottom = 0;
    int left = 0;    // first column of the left crop
    int right = 0;   // one past the last column
    int roiLeft = 0; // first column of the box plus margin
    int disparityLow = 0;
    int disparityCount = 16;
};

RoiWindow roiWindow(const CyclopsRegion &region, const CyclopsMatch &match, const CyclopsParams &p,
                    cv::Size imageSize) {
    RoiWindow w;
    if (p.edgeRange) {
        const int low = std::min(match.leftEdgeDisparity, match.rightEdgeDisparity);
        const int high = std::max(match.leftEdgeDisparity, match.rightEdgeDisparity);
        w.disparityCount = roundUpTo16(high - low + p.searchRadius);
        w.disparityLow = std::max(p.minDisparity, (low + high) / 2 - w.disparityCount / 2);
    } else {
        w.disparityCount = roundUpTo16(2 * p.searchRadius);
        w.disparityLow = std::max(p.minDisparity, static_cast<int>(std::floor(match.disparity)) -
                                                      w.disparityCount / 2);
    }
    const cv::Rect roi =
        cv::Rect(region.box.x - p.roiMargin, region.box.y - p.roiMargin,
                 region.box.width + 2 * p.roiMargin, region.box.height + 2 * p.roiMargin) &
        cv::Rect(0, 0, imageSize.width, imageSize.height);
    w.top = roi.y;
    w.bottom = roi.y + roi.height;
    w.right = roi.x + roi.width;
    w.roiLeft = roi.x;
    // SGBM leaves its leftmost disparityCount columns invalid, so the crop starts that far to
    // the left of the box; the right crop is shifted by disparityLow and must stay inside.
    w.left = std::max({roi.x - w.disparityCount, w.disparityLow, 0});
    return w;
}

} // namespace

void normalizeRegion(const cv::Mat &image, CyclopsRegion &region, int size, bool zeroMean) {
    // Thesis 4.3.2 steps 1-3: box-sized black I_l, copy region pixels, resize to I_f.
    cv::Mat temporary = cv::Mat::zeros(region.box.size(), image.type());
    const int channels = image.channels();
    std::array<int, 3> shift{0, 0, 0};
    if (zeroMean && !region.points.empty()) {
        std::array<long, 3> sum{0, 0, 0};
        for (const cv::Point &p : region.points) {
            const std::uint8_t *src = image.ptr<std::uint8_t>(p.y) + p.x * channels;
            for (int c = 0; c < channels; ++c)
                sum[static_cast<std::size_t>(c)] += src[c];
        }
        const long n = static_cast<long>(region.points.size());
        for (std::size_t c = 0; c < static_cast<std::size_t>(channels); ++c)
            shift[c] = 128 - static_cast<int>(sum[c] / n);
    }
    for (const cv::Point &p : region.points) {
        const std::uint8_t *src = image.ptr<std::uint8_t>(p.y) + p.x * channels;
        std::uint8_t *dst =
            temporary.ptr<std::uint8_t>(p.y - region.box.y) + (p.x - region.box.x) * channels;
        for (int c = 0; c < channels; ++c)
            dst[c] = cv::saturate_cast<std::uint8_t>(src[c] + shift[static_cast<std::size_t>(c)]);
    }
    // Bilinear (cv::resize's default): the thesis names no filter, and both views go
    // through the same one, so its blur cancels in the SAD.
    cv::resize(temporary, region.normalized, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
    region.fillRatio = static_cast<double>(region.points.size()) / region.box.area();
}

CyclopsRejection checkGeometry(const CyclopsRegion &left, const CyclopsRegion &right,
                               const CyclopsParams &params) {
    if (left.subImage != right.subImage)
        return CyclopsRejection::OtherSubImage;
    // Check 1: disparity estimated from the bounding-box centres.
    const double disparity = boxCentreX(left.box) - boxCentreX(right.box);
    if (disparity < params.minDisparity || disparity >= params.minDisparity + params.numDisparities)
        return CyclopsRejection::DisparityOutOfRange;
    // Checks 2-3: rectified views, so the boxes must share rows; the share is measured against
    // the taller box so that a small region cannot match inside a much taller one.
    const int overlap = std::min(left.box.y + left.box.height, right.box.y + right.box.height) -
                        std::max(left.box.y, right.box.y);
    if (overlap <= 0)
        return CyclopsRejection::NoVerticalOverlap;
    if (overlap < params.minVerticalOverlap * std::max(left.box.height, right.box.height))
        return CyclopsRejection::SmallVerticalOverlap;
    return CyclopsRejection::Accepted;
}

CyclopsRejection checkCandidate(const CyclopsRegion &left, const CyclopsRegion &right,
                                const CyclopsParams &params, double *sad) {
    if (const auto geometry = checkGeometry(left, right, params);
        geometry != CyclopsRejection::Accepted)
        return geometry;
    // Similarity: SAD of the normalised images against a maximum scaled by how much of I_f
    // the region covers (square regions fill I_f and have larger SADs than elongated ones).
    const double value = cv::norm(left.normalized, right.normalized, cv::NORM_L1);
    if (sad)
        *sad = value;
    const double scale = params.normalizedSize * params.normalizedSize / kThesisNormalizedArea *
                         left.normalized.channels() * left.fillRatio;
    if (value > params.maxSad * scale)
        return CyclopsRejection::SadAboveThreshold;
    return CyclopsRejection::Accepted;
}

std::vector<CyclopsMatch> matchRegions(const std::vector<CyclopsRegion> &left,
                                       const std::vector<CyclopsRegion> &right,
                                       const CyclopsParams &params) {
    // Sub-images are matched independently (thesis 4.3.1): bucket the right regions.
    int subImages = 0;
    for (const auto &r : right)
        subImages = std::max(subImages, r.subImage + 1);
    std::vector<std::vector<int>> bySubImage(static_cast<std::size_t>(subImages));
    for (int j = 0; j < static_cast<int>(right.size()); ++j)
        bySubImage[static_cast<std::size_t>(right[j].subImage)].push_back(j);

    std::vector<CyclopsMatch> matches;
    for (int i = 0; i < static_cast<int>(left.size()); ++i) {
        const CyclopsRegion &l = left[static_cast<std::size_t>(i)];
        if (l.subImage >= subImages)
            continue;
        CyclopsMatch best{i, -1, std::numeric_limits<double>::max(), 0.0};
        for (int j : bySubImage[static_cast<std::size_t>(l.subImage)]) {
            double sad = 0.0;
            if (checkCandidate(l, right[static_cast<std::size_t>(j)], params, &sad) !=
                CyclopsRejection::Accepted)
                continue;
            if (sad < best.sad) {
                const cv::Rect &rb = right[static_cast<std::size_t>(j)].box;
                best = {i,
                        j,
                        sad,
                        boxCentreX(l.box) - boxCentreX(rb),
                        l.box.x - rb.x,
                        l.box.x + l.box.width - rb.x - rb.width};
            }
        }
        if (best.right >= 0)
            matches.push_back(best);
    }
    if (params.mutualBest) {
        // A right region claimed by several left regions keeps only the lowest-SAD one.
        std::vector<double> bestSad(right.size(), std::numeric_limits<double>::max());
        for (const auto &m : matches)
            bestSad[static_cast<std::size_t>(m.right)] =
                std::min(bestSad[static_cast<std::size_t>(m.right)], m.sad);
        std::erase_if(matches, [&](const CyclopsMatch &m) {
            return m.sad > bestSad[static_cast<std::size_t>(m.right)];
        });
    }
    return matches;
}

double cyclopsSizeScale(const CyclopsParams &params, cv::Size imageSize) {
    if (params.tunedSizeHigh <= 0.0 || imageSize.area() <= 0)
        return 1.0;
    const double size = std::sqrt(static_cast<double>(imageSize.width) * imageSize.height);
    if (size > params.tunedSizeHigh)
        return size / params.tunedSizeHigh;
    if (size < params.tunedSizeLow)
        return size / params.tunedSizeLow;
    return 1.0;
}

CyclopsParams scaleCyclopsParams(const CyclopsParams &params, cv::Size imageSize) {
    const double s = cyclopsSizeScale(params, imageSize);
    CyclopsParams p = params;
    p.tunedSizeLow = p.tunedSizeHigh = 0.0;
    if (s == 1.0)
        return p;
    auto length = [s](int pixels, int least) {
        return std::max(least, static_cast<int>(std::lround(pixels * s)));
    };
    p.subImageHeight = length(params.subImageHeight, 4);
    p.subImageOverlap = std::min(p.subImageHeight - 1, length(params.subImageOverlap, 0));
    p.searchRadius = length(params.searchRadius, 1);
    p.maxEdgeDisagreement = length(params.maxEdgeDisagreement, 0);
    p.roiMargin = length(params.roiMargin, 0);
    p.rangeMargin = length(params.rangeMargin, 0);
    // stripContextRows is not scaled: the rows it covers are those SGBM's own 3 px block and
    // pre-filter spoil at a crop border, and those keep their size (session 10: at twice the
    // trainingQ sizes 4 rows gave the accuracy of 8 in 5 % less time, docs/stereo.md).
    p.maxFillGap = length(params.maxFillGap, 1);
    p.mserMinArea = std::max(1, static_cast<int>(std::lround(params.mserMinArea * s * s)));
    p.mserMaxArea =
        std::max(p.mserMinArea + 1, static_cast<int>(std::lround(params.mserMaxArea * s * s)));
    // The front end downsamples by powers of two: the nearest one to s.
    p.frontEndLevels =
        std::max(0, params.frontEndLevels + static_cast<int>(std::lround(std::log2(s))));
    return p;
}

Cyclops::Cyclops(const Params &params)
    : m_params(params) {
    if (m_params.subImageHeight < 4 || m_params.subImageOverlap < 0 ||
        m_params.subImageOverlap >= m_params.subImageHeight)
        throw std::invalid_argument("Cyclops: need subImageHeight >= 4 and "
                                    "0 <= subImageOverlap < subImageHeight");
    if (m_params.normalizedSize < 1 || m_params.numDisparities < 1 || m_params.searchRadius < 1)
        throw std::invalid_argument("Cyclops: normalizedSize, numDisparities and searchRadius "
                                    "must be positive");
    if (m_params.tunedSizeLow < 0 || m_params.tunedSizeHigh < m_params.tunedSizeLow ||
        (m_params.tunedSizeLow == 0 && m_params.tunedSizeHigh != 0))
        throw std::invalid_argument("Cyclops: need 0 < tunedSizeLow <= tunedSizeHigh, or both 0");
    if (!m_params.detectBright && !m_params.detectDark && !m_params.useColour)
        throw std::invalid_argument("Cyclops: enable detectBright and/or detectDark");
}

std::vector<CyclopsRegion> Cyclops::detectRegions(const cv::Mat &image) const {
    return detectRegions(image, m_params);
}

namespace {

cv::Ptr<cv::MSER> createMser(const CyclopsParams &p) {
    auto mser = cv::MSER::create(p.mserDelta, p.mserMinArea, p.mserMaxArea, p.mserMaxVariation,
                                 p.mserMinDiversity);
    // OpenCV runs two grey passes by default; one pass per requested polarity keeps MSER+
    // and MSER- separately switchable as in thesis 4.3.1.
    mser->setPass2Only(true);
    return mser;
}

// Stage 1 on sub-image `index` (rows [y0, y0 + height)), appending to `regions`.
void detectSubImage(const cv::Mat &image, int y0, int height, int index, const CyclopsParams &p,
                    cv::MSER &mser, std::vector<CyclopsRegion> &regions) {
    // OpenCV's MSER rejects images under 3x3; such a last sliver of rows has no regions.
    if (height < 3 || image.cols < 3)
        return;
    std::vector<std::vector<cv::Point>> points;
    std::vector<cv::Rect> boxes;
    auto collect = [&](const cv::Mat &strip) {
        mser.detectRegions(strip, points, boxes);
        for (std::size_t k = 0; k < points.size(); ++k) {
            CyclopsRegion region;
            region.points = std::move(points[k]);
            for (cv::Point &pt : region.points)
                pt.y += y0;
            region.box = boxes[k] + cv::Point(0, y0);
            region.subImage = index;
            regions.push_back(std::move(region));
        }
    };
    const cv::Mat strip = image.rowRange(y0, y0 + height);
    if (image.channels() == 3) {
        collect(strip); // colour: OpenCV's MSCR, polarity-free
        return;
    }
    if (p.detectBright)
        collect(strip);
    if (p.detectDark) {
        cv::Mat inverted;
        cv::bitwise_not(strip, inverted);
        collect(inverted);
    }
}

// Eq. 4.12: horizontal sub-images of height h_sub, optionally overlapping; calls
// visit(y0, height, index) for each.
template <typename Visit> void forEachSubImage(int rows, const CyclopsParams &p, Visit visit) {
    const int step = p.subImageHeight - p.subImageOverlap;
    for (int y0 = 0, index = 0; y0 < rows; y0 += step, ++index) {
        const int height = std::min(p.subImageHeight, rows - y0);
        visit(y0, height, index);
        if (y0 + height >= rows)
            break;
    }
}

} // namespace

std::vector<CyclopsRegion> Cyclops::detectRegions(const cv::Mat &image, const Params &p) {
    auto mser = createMser(p);
    std::vector<CyclopsRegion> regions;
    forEachSubImage(image.rows, p, [&](int y0, int height, int index) {
        detectSubImage(image, y0, height, index, p, *mser, regions);
    });
    return regions;
}

cv::Mat Cyclops::compute(const cv::Mat &left, const cv::Mat &right) {
    if (left.empty() || right.empty())
        throw std::invalid_argument("Cyclops::compute: empty image");
    if (left.size() != right.size() || left.type() != right.type())
        throw std::invalid_argument("Cyclops::compute: left and right differ in size or type");
    if (left.type() != CV_8UC1 && left.type() != CV_8UC3)
        throw std::invalid_argument("Cyclops::compute: images must be CV_8UC1 or CV_8UC3");
    // The pixel-valued parameters for this image's size (identity within the tuned sizes).
    const Params p = scaleCyclopsParams(m_params, left.size());
    m_times = {};
    m_stats = {};

    auto start = Clock::now();
    // Greyscale unless colour MSER was asked for. With the strip matcher and a downsampled
    // front end no full-size grey copy is made: the front end is converted and downsampled
    // band by band and each SGBM strip converts its own rows (computeStrips), which keeps two
    // full-size 8-bit images out of the peak memory (issue 8 memory target, thesis 5.5.1).
    // The result is the same as for a grey input (cvtColor works pixel by pixel).
    const bool toGrey = !p.useColour && left.channels() == 3;
    const int scale = 1 << std::max(0, p.frontEndLevels);
    const bool stripMatcher = p.finalMatcher == CyclopsFinalMatcher::SgbmStrip;
    cv::Mat leftWork = left;
    cv::Mat rightWork = right;
    if (toGrey && !(stripMatcher && scale > 1)) {
        cv::cvtColor(left, leftWork, cv::COLOR_BGR2GRAY);
        cv::cvtColor(right, rightWork, cv::COLOR_BGR2GRAY);
    }
    // Front-end parameters and images (the pyramid option; identity when frontEndLevels = 0).
    Params fp = p;
    cv::Mat leftFront = leftWork;
    cv::Mat rightFront = rightWork;
    if (scale > 1) {
        fp.subImageHeight = std::max(4, p.subImageHeight / scale);
        fp.subImageOverlap = std::min(fp.subImageHeight - 1, p.subImageOverlap / scale);
        fp.minDisparity = p.minDisparity / scale;
        fp.numDisparities = (p.numDisparities + scale - 1) / scale;
        // Areas shrink with the square of the scale; keep at least a few pixels per region.
        fp.mserMinArea = std::max(8, p.mserMinArea / (scale * scale));
        fp.mserMaxArea = std::max(fp.mserMinArea + 1, p.mserMaxArea / (scale * scale));
        const cv::Size small((left.cols + scale - 1) / scale, (left.rows + scale - 1) / scale);
        auto shrink = [&](const cv::Mat &image, cv::Mat &out) {
            if (!(toGrey && image.channels() == 3)) {
                cv::resize(image, out, small, 0, 0, cv::INTER_AREA);
                return;
            }
            // Grey, then area-downsampled, as the full-size path does, but band by band:
            // with sizes divisible by the scale each output row depends only on its own
            // `scale` input rows, so the bands give exactly the full-image result.
            if (image.rows % scale != 0 || image.cols % scale != 0) {
                cv::Mat grey;
                cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
                cv::resize(grey, out, small, 0, 0, cv::INTER_AREA);
                return;
            }
            out.create(small, CV_8UC1);
            constexpr int kBandRows = 32; // output rows per band: a few KB of grey buffer
            cv::Mat grey;
            for (int y = 0; y < small.height; y += kBandRows) {
                const int rows = std::min(kBandRows, small.height - y);
                cv::cvtColor(image.rowRange(y * scale, (y + rows) * scale), grey,
                             cv::COLOR_BGR2GRAY);
                cv::Mat band = out.rowRange(y, y + rows);
                cv::resize(grey, band, band.size(), 0, 0, cv::INTER_AREA);
            }
        };
        shrink(leftWork, leftFront);
        shrink(rightWork, rightFront);
    }
    m_times.mser = secondsSince(start);

    // Stages 1-3 run sub-image by sub-image (thesis 4.3.1: each is processed independently),
    // so only one sub-image's regions and pixel lists are alive at a time; the left regions
    // that found a partner are kept for stage 4, with their pixels only if it needs them.
    const bool keepPoints = !stripMatcher;
    auto mser = createMser(fp);
    std::vector<CyclopsRegion> leftRegions; // matched left regions, full resolution
    std::vector<CyclopsMatch> matches;
    std::vector<CyclopsRegion> stripLeft;
    std::vector<CyclopsRegion> stripRight;
    forEachSubImage(leftFront.rows, fp, [&](int y0, int height, int index) {
        auto t = Clock::now();
        stripLeft.clear();
        stripRight.clear();
        detectSubImage(leftFront, y0, height, index, fp, *mser, stripLeft);
        detectSubImage(rightFront, y0, height, index, fp, *mser, stripRight);
        m_stats.leftRegions += static_cast<int>(stripLeft.size());
        m_stats.rightRegions += static_cast<int>(stripRight.size());
        m_times.mser += secondsSince(t);

        t = Clock::now();
        // Only regions with at least one geometrically possible partner are normalised: the
        // checks are cheap, resizing every one of the (nested, overlapping) MSERs is not.
        std::vector<char> leftNeeded(stripLeft.size(), 0);
        std::vector<char> rightNeeded(stripRight.size(), 0);
        for (std::size_t i = 0; i < stripLeft.size(); ++i)
            for (std::size_t j = 0; j < stripRight.size(); ++j)
                if (checkGeometry(stripLeft[i], stripRight[j], fp) == CyclopsRejection::Accepted) {
                    leftNeeded[i] = 1;
                    rightNeeded[j] = 1;
                }
        for (std::size_t i = 0; i < stripLeft.size(); ++i)
            if (leftNeeded[i])
                normalizeRegion(leftFront, stripLeft[i], p.normalizedSize, p.zeroMeanRegions);
        for (std::size_t j = 0; j < stripRight.size(); ++j)
            if (rightNeeded[j])
                normalizeRegion(rightFront, stripRight[j], p.normalizedSize, p.zeroMeanRegions);
        m_times.normalization += secondsSince(t);

        t = Clock::now();
        for (CyclopsMatch m : matchRegions(stripLeft, stripRight, fp)) {
            CyclopsRegion region = std::move(stripLeft[static_cast<std::size_t>(m.left)]);
            region.normalized.release();
            if (!keepPoints)
                std::vector<cv::Point>().swap(region.points);
            if (scale > 1) {
                // Back to full resolution: boxes and estimates scale, each point a block.
                m.disparity *= scale;
                m.leftEdgeDisparity *= scale;
                m.rightEdgeDisparity *= scale;
                region.box = cv::Rect(region.box.x * scale, region.box.y * scale,
                                      region.box.width * scale, region.box.height * scale) &
                             cv::Rect(0, 0, left.cols, left.rows);
                std::vector<cv::Point> full;
                full.reserve(region.points.size() * static_cast<std::size_t>(scale * scale));
                for (const cv::Point &pt : region.points)
                    for (int dy = 0; dy < scale; ++dy)
                        for (int dx = 0; dx < scale; ++dx) {
                            const cv::Point q(pt.x * scale + dx, pt.y * scale + dy);
                            if (q.x < left.cols && q.y < left.rows)
                                full.push_back(q);
                        }
                region.points = std::move(full);
            }
            m.left = static_cast<int>(leftRegions.size());
            leftRegions.push_back(std::move(region));
            matches.push_back(m);
        }
        m_times.matching += secondsSince(t);
    });
    m_stats.matches = static_cast<int>(matches.size());
    // (the greyscale conversion and downsampling above are counted as MSER time)

    start = Clock::now();
    // The strip matcher writes every pixel itself (computeStrips): no pre-filled output, which
    // on a full-size image is a pass over 4 bytes per pixel of freshly allocated memory.
    cv::Mat disparity = stripMatcher ? cv::Mat(left.size(), CV_32F)
                                     : cv::Mat(left.size(), CV_32F, cv::Scalar(kInvalidDisparity));
    // Larger regions first, so that the nested smaller MSERs, which localise better,
    // overwrite them.
    std::sort(matches.begin(), matches.end(), [&](const CyclopsMatch &a, const CyclopsMatch &b) {
        return leftRegions[static_cast<std::size_t>(a.left)].points.size() >
               leftRegions[static_cast<std::size_t>(b.left)].points.size();
    });
    // ROI matchers only: pixels some matched region set (region pixels take priority over
    // ROI fill-in) and the estimate each pixel was last computed with (nested duplicates).
    cv::Mat claimed;
    cv::Mat estimates;
    if (keepPoints) {
        claimed = cv::Mat(left.size(), CV_8U, cv::Scalar(0));
        estimates = cv::Mat(left.size(), CV_32F, cv::Scalar(kInvalidDisparity));
    }
    const float sameEstimate = static_cast<float>(p.searchRadius) / 2.0f;
    auto isCovered = [&](const CyclopsRegion &region, double estimate) {
        const float e = static_cast<float>(estimate);
        if (p.skipCoveredFraction <= 1.0) {
            std::size_t covered = 0;
            for (const cv::Point &pt : region.points)
                if (std::abs(estimates.at<float>(pt) - e) <= sameEstimate)
                    ++covered;
            if (static_cast<double>(covered) >= p.skipCoveredFraction * region.points.size())
                return true;
            for (const cv::Point &pt : region.points)
                estimates.at<float>(pt) = e;
        }
        return false;
    };
    if (p.finalMatcher == CyclopsFinalMatcher::SgbmStrip) {
        computeStrips(p, leftWork, rightWork, toGrey, leftRegions, matches,
                      fp.subImageHeight * scale, (fp.subImageHeight - fp.subImageOverlap) * scale,
                      disparity);
    } else if (p.finalMatcher == CyclopsFinalMatcher::Sgbm) {
        SgbmParams sp;
        sp.blockSize = p.sgbmBlockSize;
        sp.uniquenessRatio = p.finalUniqueness;
        sp.numDisparities = roundUpTo16(2 * p.searchRadius);
        // Speckle filtering would delete whole small ROIs: a region is one segment already.
        sp.speckleWindowSize = 0;
        auto sgbm = createSgbm(sp, leftWork.channels());
        if (p.sgbmThreeWay)
            sgbm->setMode(cv::StereoSGBM::MODE_SGBM_3WAY);
        cv::Mat roiDisparity;
        const int lowest = 16 * p.rangeBorderReject;
        for (const CyclopsMatch &m : matches) {
            const CyclopsRegion &region = leftRegions[static_cast<std::size_t>(m.left)];
            const RoiWindow w = roiWindow(region, m, p, left.size());
            if (p.edgeRange &&
                std::abs(m.leftEdgeDisparity - m.rightEdgeDisparity) > p.maxEdgeDisagreement)
                continue;
            if (w.right - w.left <= w.disparityCount || isCovered(region, m.disparity))
                continue;
            sgbm->setNumDisparities(w.disparityCount);
            const int highest = 16 * (w.disparityCount - 1 - p.rangeBorderReject);
            const cv::Mat l = leftWork(cv::Range(w.top, w.bottom), cv::Range(w.left, w.right));
            const cv::Mat r =
                rightWork(cv::Range(w.top, w.bottom),
                          cv::Range(w.left - w.disparityLow, w.right - w.disparityLow));
            sgbm->compute(l, r, roiDisparity);
            for (const cv::Point &pt : region.points) {
                if (pt.x < w.left || pt.y < w.top || pt.y >= w.bottom)
                    continue;
                const short v = roiDisparity.at<short>(pt.y - w.top, pt.x - w.left);
                if (v >= lowest && v <= highest)
                    disparity.at<float>(pt) = static_cast<float>(w.disparityLow) + v / 16.0f;
                claimed.at<std::uint8_t>(pt) = 1;
            }
            if (!p.copyWholeRoi)
                continue;
            for (int y = w.top; y < w.bottom; ++y) {
                const short *in = roiDisparity.ptr<short>(y - w.top);
                float *out = disparity.ptr<float>(y);
                const std::uint8_t *mine = claimed.ptr<std::uint8_t>(y);
                for (int x = std::max(w.roiLeft, w.left); x < w.right; ++x) {
                    const short v = in[x - w.left];
                    if (!mine[x] && !std::isfinite(out[x]) && v >= lowest && v <= highest)
                        out[x] = static_cast<float>(w.disparityLow) + v / 16.0f;
                }
            }
        }
    } else {
        cv::Mat leftGrey = leftWork;
        cv::Mat rightGrey = rightWork;
        if (leftWork.channels() == 3) {
            cv::cvtColor(leftWork, leftGrey, cv::COLOR_BGR2GRAY);
            cv::cvtColor(rightWork, rightGrey, cv::COLOR_BGR2GRAY);
        }
        const cv::Mat leftCensus = census5x5(leftGrey);
        const cv::Mat rightCensus = census5x5(rightGrey);
        std::vector<cv::Mat> costs;
        cv::Mat raw;
        for (const CyclopsMatch &m : matches) {
            const CyclopsRegion &region = leftRegions[static_cast<std::size_t>(m.left)];
            if (p.edgeRange &&
                std::abs(m.leftEdgeDisparity - m.rightEdgeDisparity) > p.maxEdgeDisagreement)
                continue;
            if (isCovered(region, m.disparity))
                continue;
            RoiWindow w = roiWindow(region, m, p, left.size());
            // Census needs no invalid band; start at the box (minus margin) instead.
            w.left = std::max({region.box.x - p.roiMargin, 0});
            const int rows = w.bottom - w.top;
            const int cols = w.right - w.left;
            if (rows <= 0 || cols <= 0)
                continue;
            costs.resize(static_cast<std::size_t>(w.disparityCount));
            for (int k = 0; k < w.disparityCount; ++k) {
                const int d = w.disparityLow + k;
                raw.create(rows, cols, CV_32F);
                for (int y = 0; y < rows; ++y) {
                    const auto *cl =
                        reinterpret_cast<const std::uint32_t *>(leftCensus.ptr<int>(w.top + y));
                    const auto *cr =
                        reinterpret_cast<const std::uint32_t *>(rightCensus.ptr<int>(w.top + y));
                    float *out = raw.ptr<float>(y);
                    for (int x = 0; x < cols; ++x) {
                        const int xl = w.left + x;
                        // Outside the right image: the worst Hamming distance.
                        out[x] = xl - d < 0
                                     ? 24.0f
                                     : static_cast<float>(std::popcount(cl[xl] ^ cr[xl - d]));
                    }
                }
                cv::blur(raw, costs[static_cast<std::size_t>(k)],
                         cv::Size(kCensusAggregation, kCensusAggregation), cv::Point(-1, -1),
                         cv::BORDER_REPLICATE);
            }
            const int border = std::max(1, p.rangeBorderReject);
            auto winner = [&](int y, int x) -> float {
                int bestK = 0;
                float best = std::numeric_limits<float>::max();
                for (int k = 0; k < w.disparityCount; ++k) {
                    const float c = costs[static_cast<std::size_t>(k)].at<float>(y, x);
                    if (c < best) {
                        best = c;
                        bestK = k;
                    }
                }
                float second = std::numeric_limits<float>::max();
                for (int k = 0; k < w.disparityCount; ++k)
                    if (std::abs(k - bestK) > 1)
                        second =
                            std::min(second, costs[static_cast<std::size_t>(k)].at<float>(y, x));
                // A winner on the range border may be a better disparity outside the range.
                if (bestK < border || bestK > w.disparityCount - 1 - border ||
                    best > kCensusUniqueness * second)
                    return kInvalidDisparity;
                // Sub-pixel: vertex of the parabola through the three costs around the winner.
                const float cm = costs[static_cast<std::size_t>(bestK - 1)].at<float>(y, x);
                const float cp = costs[static_cast<std::size_t>(bestK + 1)].at<float>(y, x);
                const float denom = cm - 2.0f * best + cp;
                const float offset = denom > 0.0f ? 0.5f * (cm - cp) / denom : 0.0f;
                return static_cast<float>(w.disparityLow + bestK) + offset;
            };
            for (const cv::Point &pt : region.points) {
                if (pt.x < w.left || pt.x >= w.right || pt.y < w.top || pt.y >= w.bottom)
                    continue;
                const float v = winner(pt.y - w.top, pt.x - w.left);
                if (std::isfinite(v))
                    disparity.at<float>(pt) = v;
                claimed.at<std::uint8_t>(pt) = 1;
            }
            if (!p.copyWholeRoi)
                continue;
            for (int y = w.top; y < w.bottom; ++y)
                for (int x = w.left; x < w.right; ++x)
                    if (!claimed.at<std::uint8_t>(y, x) &&
                        !std::isfinite(disparity.at<float>(y, x)))
                        disparity.at<float>(y, x) = winner(y - w.top, x - w.left);
        }
    }
    m_times.disparity = secondsSince(start);

    start = Clock::now();
    if (p.holeFilling == CyclopsHoleFilling::Scanline)
        fillDisparityHoles(disparity, p.maxFillGap, p.fillSlopeTolerance);
    m_times.holeFilling = secondsSince(start);
    return disparity;
}

void Cyclops::computeStrips(const Params &p, const cv::Mat &left, const cv::Mat &right, bool toGrey,
                            const std::vector<CyclopsRegion> &regions,
                            const std::vector<CyclopsMatch> &matches, int stripHeight,
                            int stripStep, cv::Mat &disparity) const {
    const int dMin = p.minDisparity;
    const int dEnd = p.minDisparity + p.numDisparities;
    // Every sub-image of the image, also those below the last matched region.
    int subImages = 0;
    for (int y0 = 0; y0 < left.rows; y0 += stripStep) {
        ++subImages;
        if (y0 + stripHeight >= left.rows)
            break;
    }
    const int tiles = std::max(1, p.stripTiles);
    const int tileWidth = (left.cols + tiles - 1) / tiles;
    // Search-range ends of the matches, per (sub-image, tile).
    const std::size_t cells = static_cast<std::size_t>(subImages * tiles);
    std::vector<std::vector<int>> lows(cells);
    std::vector<std::vector<int>> highs(cells);
    // Whole-sub-image lists: a tile no matched box reaches falls back to its strip's range.
    std::vector<std::vector<int>> stripLows(static_cast<std::size_t>(subImages));
    std::vector<std::vector<int>> stripHighs(static_cast<std::size_t>(subImages));
    for (const CyclopsMatch &m : matches) {
        const CyclopsRegion &region = regions[static_cast<std::size_t>(m.left)];
        if (region.subImage >= subImages)
            continue;
        if (p.edgeRange &&
            std::abs(m.leftEdgeDisparity - m.rightEdgeDisparity) > p.maxEdgeDisagreement)
            continue;
        const RoiWindow w = roiWindow(region, m, p, left.size());
        stripLows[static_cast<std::size_t>(region.subImage)].push_back(w.disparityLow);
        stripHighs[static_cast<std::size_t>(region.subImage)].push_back(w.disparityLow +
                                                                        w.disparityCount);
        const int first = region.box.x / tileWidth;
        const int last = std::min(tiles - 1, (region.box.x + region.box.width - 1) / tileWidth);
        for (int t = first; t <= last; ++t) {
            const auto cell = static_cast<std::size_t>(region.subImage * tiles + t);
            lows[cell].push_back(w.disparityLow);
            highs[cell].push_back(w.disparityLow + w.disparityCount);
        }
    }
    SgbmParams sp;
    sp.blockSize = p.sgbmBlockSize;
    sp.uniquenessRatio = p.finalUniqueness;
    auto sgbm = createSgbm(sp, toGrey ? 1 : left.channels());
    if (p.sgbmThreeWay)
        sgbm->setMode(cv::StereoSGBM::MODE_SGBM_3WAY);
    cv::Mat stripDisparity;
    cv::Mat leftGrey;
    cv::Mat rightGrey;
    // Validation counts per block of kBlock columns of the strip last matched: pixels, and
    // pixels that ended within one pixel of the low / high end of the searched range while
    // the range could still be extended on that side.
    constexpr int kBlock = 16; // wide enough to count on, narrow enough to stay local
    const auto blocks = static_cast<std::size_t>((left.cols + kBlock - 1) / kBlock);
    std::vector<int> blockPixels(blocks);
    std::vector<int> lowHits(blocks);
    std::vector<int> highHits(blocks);
    // A share >= 1 can never be exceeded: no block is searched again, nothing to count.
    const bool revalidate = p.revalidateShare < 1.0;
    // SGBM on rows [y0, y1), columns [x0, x1), disparities [low, high). `first`: the strip's
    // first pass, which also writes the columns SGBM leaves without a value (the output is not
    // pre-filled); a revalidation pass keeps the first pass's values there.
    auto match = [&](int y0, int y1, int x0, int x1, int low, int high, bool first) {
        for (auto b = static_cast<std::size_t>(x0 / kBlock); b * kBlock < std::size_t(x1); ++b)
            blockPixels[b] = lowHits[b] = highHits[b] = 0;
        const int count = roundUpTo16(high - low);
        // SGBM's leftmost `count` output columns are invalid: start the crop that far left.
        const int a = std::max(x0 - count, low);
        const int xStart = std::min(x1, std::max(x0, a + count));
        if (first)
            for (int y = y0; y < y1; ++y)
                std::fill(disparity.ptr<float>(y) + x0, disparity.ptr<float>(y) + xStart,
                          kInvalidDisparity);
        if (y0 >= y1 || a + count >= x1)
            return;
        sgbm->setNumDisparities(count);
        // SGBM's first and last rows are poor (its block cost and pre-filter reach beyond the
        // crop; on trainingQ 40-60 % of the 2 rows either side of a strip border were bad):
        // match a few rows of context above and below and keep the strip's own rows only.
        const int c0 = std::max(0, y0 - p.stripContextRows);
        const int c1 = std::min(left.rows, y1 + p.stripContextRows);
        cv::Mat l = left(cv::Range(c0, c1), cv::Range(a, x1));
        cv::Mat r = right(cv::Range(c0, c1), cv::Range(a - low, x1 - low));
        if (toGrey) { // only this strip's rows, into buffers reused from strip to strip
            cv::cvtColor(l, leftGrey, cv::COLOR_BGR2GRAY);
            cv::cvtColor(r, rightGrey, cv::COLOR_BGR2GRAY);
            l = leftGrey;
            r = rightGrey;
        }
        sgbm->compute(l, r, stripDisparity);
        const int lowest = 16 * p.rangeBorderReject;
        const int highest = 16 * (count - 1 - p.rangeBorderReject);
        const bool lowOpen = low > dMin;
        const bool highOpen = low + count < dEnd;
        // With overlapping sub-images a row takes the later strip.
        const auto lowF = static_cast<float>(low);
        for (int y = y0; y < y1; ++y) {
            const short *in = stripDisparity.ptr<short>(y - c0);
            float *out = disparity.ptr<float>(y);
            for (int x = xStart; x < x1; ++x) {
                const short v = in[x - a];
                out[x] = v >= lowest && v <= highest ? lowF + v / 16.0f : kInvalidDisparity;
            }
            if (!revalidate)
                continue;
            for (int x = xStart; x < x1; ++x) {
                const short v = in[x - a];
                const auto b = static_cast<std::size_t>(x / kBlock);
                ++blockPixels[b];
                lowHits[b] += lowOpen && v >= 0 && v < 16;
                highHits[b] += highOpen && v > 16 * (count - 2);
            }
        }
    };
    struct Span {
        int x0, x1, low, high;
    };
    std::vector<Span> spans;
    std::vector<Span> again;
    for (std::size_t cell = 0; cell < cells; ++cell) {
        const int s = static_cast<int>(cell) / tiles;
        const int t = static_cast<int>(cell) % tiles;
        const bool own = !lows[cell].empty();
        std::vector<int> lo = own ? lows[cell] : stripLows[static_cast<std::size_t>(s)];
        std::vector<int> hi = own ? highs[cell] : stripHighs[static_cast<std::size_t>(s)];
        // A sub-image with fewer than rangeMinMatches matches (no texture, below the last
        // region, or a few regions that may all be wrong) also takes the matches of its
        // nearest sub-images, and the whole range when all of them together have too few.
        const auto enough = static_cast<std::size_t>(std::max(1, p.rangeMinMatches));
        for (int ds = 1; lo.size() < enough && ds < subImages; ++ds)
            for (const int nb : {s - ds, s + ds})
                if (nb >= 0 && nb < subImages) {
                    const auto n = static_cast<std::size_t>(nb);
                    lo.insert(lo.end(), stripLows[n].begin(), stripLows[n].end());
                    hi.insert(hi.end(), stripHighs[n].begin(), stripHighs[n].end());
                }
        if (lo.size() < enough) {
            lo.assign(1, dMin);
            hi.assign(1, dEnd);
        }
        std::sort(lo.begin(), lo.end());
        std::sort(hi.begin(), hi.end());
        const std::size_t k =
            std::min(lo.size() - 1,
                     static_cast<std::size_t>(std::clamp(p.rangeQuantile, 0.0, 0.5) * lo.size()));
        // Never beyond the scene's range: a wider count also widens the invalid band SGBM
        // leaves at the image's left edge.
        const int low = std::max(dMin, lo[k] - p.rangeMargin);
        const int high = std::min(dEnd, hi[hi.size() - 1 - k] + p.rangeMargin);
        const int y0 = s * stripStep;
        const int y1 = std::min(left.rows, y0 + stripHeight);
        const int x0 = t * tileWidth;
        const int x1 = std::min(left.cols, x0 + tileWidth);
        match(y0, y1, x0, x1, low, high, true);
        // Validation: blocks where the truth is probably beyond the range are matched again
        // over a range extended on that side; neighbouring blocks with the same new range
        // are one SGBM call.
        spans.assign(1, Span{x0, x1, low, high});
        constexpr int kRevalidations = 3; // each grows the range by half: up to 3.4x
        constexpr int kSpanMargin = 16;   // columns of context on either side of a block
        for (int round = 0; revalidate && round < kRevalidations && !spans.empty(); ++round) {
            again.clear();
            for (const Span &span : spans)
                for (int b = span.x0 / kBlock; b * kBlock < span.x1; ++b) {
                    const auto bb = static_cast<std::size_t>(b);
                    const double n = blockPixels[bb];
                    const bool lower = n > 0 && lowHits[bb] > p.revalidateShare * n;
                    const bool higher = n > 0 && highHits[bb] > p.revalidateShare * n;
                    if (!lower && !higher)
                        continue;
                    const int grow = std::max(16, (span.high - span.low) / 2);
                    const Span wider{std::max(x0, b * kBlock - kSpanMargin),
                                     std::min(x1, (b + 1) * kBlock + kSpanMargin),
                                     lower ? std::max(dMin, span.low - grow) : span.low,
                                     higher ? std::min(dEnd, span.high + grow) : span.high};
                    if (!again.empty() && again.back().x1 >= wider.x0 &&
                        again.back().low == wider.low && again.back().high == wider.high)
                        again.back().x1 = wider.x1;
                    else
                        again.push_back(wider);
                }
            spans.swap(again);
            for (const Span &span : spans)
                match(y0, y1, span.x0, span.x1, span.low, span.high, false);
        }
    }
}

namespace {

// Fills the runs of invalid values of one line (stride = distance between neighbours).
void fillLine(float *line, int length, std::ptrdiff_t stride, int maxGap, float tolerance) {
    int lastValid = -1;
    for (int i = 0; i < length; ++i) {
        const float v = line[i * stride];
        if (!std::isfinite(v))
            continue;
        const int gap = i - lastValid - 1;
        if (lastValid >= 0 && gap > 0 && gap <= maxGap) {
            const float a = line[lastValid * stride];
            if (std::abs(v - a) <= tolerance) {
                for (int k = 1; k <= gap; ++k) // smooth surface: interpolate
                    line[(lastValid + k) * stride] = a + (v - a) * k / (gap + 1);
            } else {
                const float background = std::min(a, v); // occlusion: the farther side
                for (int k = 1; k <= gap; ++k)
                    line[(lastValid + k) * stride] = background;
            }
        }
        lastValid = i;
    }
}

} // namespace

void fillDisparityHoles(cv::Mat &disparity, int maxGap, float slopeTolerance) {
    CV_Assert(disparity.type() == CV_32FC1);
    // Rows first (occlusions in rectified pairs are horizontal), then columns, which closes
    // the seams sub-images leave between strips.
    for (int y = 0; y < disparity.rows; ++y)
        fillLine(disparity.ptr<float>(y), disparity.cols, 1, maxGap, slopeTolerance);
    const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(disparity.step1());
    for (int x = 0; x < disparity.cols; ++x)
        fillLine(disparity.ptr<float>(0) + x, disparity.rows, stride, maxGap, slopeTolerance);
}

} // namespace quadrobot::vision
