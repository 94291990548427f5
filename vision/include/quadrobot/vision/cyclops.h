// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace quadrobot::vision {

/// Matcher of Cyclops's last stage (thesis 4.3.4), run only inside matched region ROIs.
enum class CyclopsFinalMatcher {
    Sgbm,   ///< thesis: OpenCV SGBM on the ROI pair over the small range around the estimate
    Census, ///< 5x5 census + 5x5 Hamming aggregation, winner-take-all with sub-pixel fit
    /// SGBM once per sub-image over the whole row band, restricted to the disparity range
    /// the sub-image's matches span (their 10th..90th percentile, +- searchRadius): the
    /// regions only narrow the search space and every pixel gets a value (not in the thesis;
    /// its 5.5.2 "reduce the search space of the final stage" taken to the whole strip).
    SgbmStrip,
};

/// Post-processing of unmatched pixels (the thesis's suggested improvement, 5.5.2).
enum class CyclopsHoleFilling {
    None,     ///< thesis: pixels outside matched regions stay invalid
    Scanline, ///< fill horizontal gaps up to maxFillGap between two valid pixels
};

/// Parameters of Cyclops. Defaults are the thesis configuration (5.5.1) unless stated.
struct CyclopsParams {
    // --- Stage 1: MSER extraction on horizontal sub-images (thesis 4.3.1, eq. 4.12)
    int subImageHeight = 50;        ///< h_sub, pixels (thesis 5.5.1)
    int subImageOverlap = 0;        ///< rows shared by consecutive sub-images (thesis: 0)
    bool useColour = false;         ///< detect (MSCR) and compare regions on BGR instead of grey
    bool detectBright = true;       ///< MSER+ : regions on the intensity image
    bool detectDark = false;        ///< MSER- : regions on the inverted image (thesis option)
    int mserDelta = 5;              ///< OpenCV default stability step, grey levels
    /// Pixels. Half OpenCV's default 60, for quarter-size images (the thesis gives none;
    /// 60 measured the same bad/invalid % on trainingQ, so the value is not critical).
    int mserMinArea = 30;
    int mserMaxArea = 14400;        ///< pixels; OpenCV default (a 50-row strip bounds it anyway)
    double mserMaxVariation = 0.25; ///< OpenCV default
    double mserMinDiversity = 0.2;  ///< OpenCV default

    /// Run stages 1-3 on the image downsampled by 2^frontEndLevels (sizes, areas and
    /// disparities above are full-resolution values and are scaled for it); stage 4 runs at
    /// full resolution with the estimates scaled back. 0 = thesis.
    int frontEndLevels = 0;

    // --- Stage 2: normalisation (thesis 4.3.2)
    int normalizedSize = 50; ///< I_f is normalizedSize x normalizedSize pixels (thesis 50)

    // --- Stage 3: matching (thesis 4.3.3)
    int minDisparity = 0;            ///< pixels
    int numDisparities = 64;         ///< bounding-box-centre disparity must be < min + num, pixels
    double minVerticalOverlap = 0.9; ///< row intersection / taller box height (thesis 0.9)
    /// Maximal SAD between two 50x50 normalised grey images for a fully filled region
    /// (thesis 120000 = mean 48 grey levels per pixel); scaled by the region's fill ratio,
    /// by (normalizedSize/50)^2 and by the channel count.
    double maxSad = 120000.0;
    /// Keep a match only if the left region is also the best left match of its right region
    /// (not in the thesis, which keeps each left region's best right region).
    bool mutualBest = false;
    /// Shift each region's pixels so that their mean is mid-grey before the SAD: two views
    /// exposed or lit differently (Middlebury's MotorcycleE, PianoL) then still match (not in
    /// the thesis, whose SAD compares raw intensities).
    bool zeroMeanRegions = false;

    // --- Stage 4: disparity inside matched ROIs (thesis 4.3.4)
    CyclopsFinalMatcher finalMatcher = CyclopsFinalMatcher::Sgbm;
    int searchRadius = 8; ///< range is [estimate - r, estimate + r), pixels (2r = 16)
    int roiMargin = 0;    ///< extra pixels around the left box (thesis 0; its 5.5.2 idea)
    /// Search from the smaller to the larger of the left-edge and right-edge box disparities
    /// (+- searchRadius/2) instead of +- searchRadius around the centre estimate: a region cut
    /// by an occlusion or the image border keeps one edge right (not in the thesis).
    bool edgeRange = false;
    /// With edgeRange, matches whose two edge disparities differ by more than this are
    /// dropped: the regions are shaped too differently to be one surface. Pixels.
    int maxEdgeDisagreement = 32;
    int sgbmBlockSize = 3; ///< pixels, as the full-image SGBM reference
    /// Final-stage SGBM uniquenessRatio, percent: the best cost must beat every other by this
    /// margin, else the pixel stays invalid. 10 as the full-image reference; larger trades
    /// wrong values for holes (SGBM's own check applied inside each ROI or strip).
    int finalUniqueness = 10;
    /// Final-stage SGBM in OpenCV's MODE_SGBM_3WAY (3 paths, vectorised) instead of the
    /// thesis's 5-path MODE_SGBM.
    bool sgbmThreeWay = false;
    /// Drop pixels whose final disparity lies within this many pixels of either end of the
    /// searched range: the true disparity is then probably outside it (0 = keep all; thesis).
    int rangeBorderReject = 0;
    /// Skip a match when at least this share of its pixels was already computed by an
    /// enclosing region with an estimate within searchRadius/2 (MSERs nest; > 1 = never
    /// skip, as in the thesis).
    double skipCoveredFraction = 2.0;
    /// Also copy the final matcher's valid results for the ROI's non-region pixels into
    /// pixels no region claimed (thesis: region pixels only).
    bool copyWholeRoi = false;
    /// SgbmStrip: split each sub-image into this many column tiles, each searched over the
    /// range of the matches whose boxes reach into it (narrower than the whole strip's).
    int stripTiles = 1;
    /// SgbmStrip: the range of a strip spans the matches' search windows from this quantile
    /// of their lower ends to the same upper quantile of their upper ends (0.1: one wrong
    /// match cannot widen it; 0: every match counts, so a thin object with a single matched
    /// region keeps its disparities in the range).
    double rangeQuantile = 0.1;
    /// SgbmStrip: pixels added to both ends of each strip's range.
    int rangeMargin = 0;
    /// SgbmStrip: rows of the neighbouring strips matched with each strip (and dropped), so
    /// that SGBM's poor first and last rows fall outside it. 0 = issue 8's strips.
    int stripContextRows = 0;
    /// SgbmStrip: a strip whose range rests on fewer matches than this also takes those of
    /// its nearest strips, and the whole range when all strips together have fewer: a few
    /// regions can all be wrong (1 = only strips without any match, the earlier behaviour).
    int rangeMinMatches = 1;
    /// SgbmStrip validation: after a strip is matched, a block of 16 columns in which more
    /// than this share of the pixels ended within one pixel of an end of the searched range
    /// (where the true disparity is probably beyond it) is searched again with the range
    /// extended by half its width on that side, up to 3 times. > 1 = never.
    double revalidateShare = 2.0;

    // --- Image size (issue 24; not in the thesis)
    /// The image sizes, as sqrt(rows x cols) in pixels, the pixel-valued parameters were
    /// chosen on. An image larger than tunedSizeHigh (smaller than tunedSizeLow) gets them
    /// scaled by its size over that end (scaleCyclopsParams); inside the range, or with both
    /// 0 (thesis), they are used as they are.
    double tunedSizeLow = 0.0;
    double tunedSizeHigh = 0.0;

    // --- Stage 5: hole filling (not in the thesis)
    CyclopsHoleFilling holeFilling = CyclopsHoleFilling::None;
    int maxFillGap = 32; ///< longest horizontal run of invalid pixels filled, pixels
    /// Gap ends closer than this are interpolated; farther apart means an occlusion, which
    /// is filled with the farther (smaller) disparity. Pixels.
    float fillSlopeTolerance = 2.0f;
};

/// The factor by which an image of \a imageSize lies outside the tuned size range of \a params:
/// sqrt(rows x cols) / tunedSizeHigh above it, / tunedSizeLow below it, else (and without a
/// range) 1.
double cyclopsSizeScale(const CyclopsParams &params, cv::Size imageSize);

/// The parameters Cyclops::compute uses on an image of \a imageSize. With s =
/// cyclopsSizeScale(): lengths in input pixels times s (subImageHeight, subImageOverlap,
/// searchRadius, maxEdgeDisagreement, roiMargin, rangeMargin, maxFillGap), MSER areas times
/// s^2, frontEndLevels + round(log2 s) (at least 0), so that the front end sees about the same
/// image and each strip the same share of the scene as at the tuned size. Not scaled: what is
/// not a length in the image (normalizedSize, SAD, ratios, the scene's
/// minDisparity/numDisparities), the final SGBM's block size (the full-image reference keeps
/// its 3 px at every size), stripContextRows (the rows SGBM's fixed-size block spoils at a
/// crop border) and rangeBorderReject (one pixel of sub-pixel slack). The result
/// has no tuned range (it is already scaled): scaling it again changes nothing. s = 1 gives
/// \a params unchanged, apart from the cleared range.
CyclopsParams scaleCyclopsParams(const CyclopsParams &params, cv::Size imageSize);

/// Seconds spent per stage of the last compute() (thesis table 5.3), as CPU time of the
/// calling thread: unaffected by other processes' load. The benchmarks run OpenCV on that one
/// thread (cv::setNumThreads(1)); work OpenCV hands to worker threads is not counted.
struct CyclopsStageTimes {
    double mser = 0.0;
    double normalization = 0.0;
    double matching = 0.0;
    double disparity = 0.0;
    double holeFilling = 0.0;
    double total() const { return mser + normalization + matching + disparity + holeFilling; }
};

/// Counts from the last compute().
struct CyclopsStats {
    int leftRegions = 0;
    int rightRegions = 0;
    int matches = 0;
};

/// One extremal region in image coordinates, with its normalised image I_f.
struct CyclopsRegion {
    std::vector<cv::Point> points; ///< region pixels, full-image coordinates
    cv::Rect box;                  ///< bounding box b, full-image coordinates
    int subImage = 0;              ///< index i of the sub-image it was found in
    cv::Mat normalized;            ///< I_f, CV_8UC1/CV_8UC3 normalizedSize^2 (after normalise)
    double fillRatio = 0.0;        ///< region pixels / box area (share of I_f covered)
};

/// Why a left/right pair of regions is not a match (thesis 4.3.3 checks, in order).
enum class CyclopsRejection {
    Accepted,
    OtherSubImage,        ///< found in different sub-images
    DisparityOutOfRange,  ///< box-centre disparity outside [min, min + num)
    NoVerticalOverlap,    ///< boxes do not intersect along the rows
    SmallVerticalOverlap, ///< intersection below minVerticalOverlap
    SadAboveThreshold,    ///< SAD of the normalised images above the fill-scaled maximum
};

/// A matched pair: indices into the left and right region lists.
struct CyclopsMatch {
    int left = 0;
    int right = 0;
    double sad = 0.0;
    double disparity = 0.0;     ///< box-centre estimate, pixels
    int leftEdgeDisparity = 0;  ///< left-box x minus right-box x, pixels
    int rightEdgeDisparity = 0; ///< difference of the boxes' right ends, pixels
};

/// Builds I_f (thesis 4.3.2): a box-sized black image I_l holding only the region's pixels
/// of `image`, resized to size x size. Sets region.normalized and region.fillRatio.
/// \a zeroMean: the region's pixels are first shifted so that their mean is 128 (per channel).
void normalizeRegion(const cv::Mat &image, CyclopsRegion &region, int size, bool zeroMean = false);

/// The geometric thesis 4.3.3 checks only (sub-image, disparity range, vertical overlap).
CyclopsRejection checkGeometry(const CyclopsRegion &left, const CyclopsRegion &right,
                               const CyclopsParams &params);

/// Runs the thesis 4.3.3 checks on one candidate pair (both already normalised).
/// `sad` receives the SAD when it was computed.
CyclopsRejection checkCandidate(const CyclopsRegion &left, const CyclopsRegion &right,
                                const CyclopsParams &params, double *sad = nullptr);

/// For each left region, the accepted right region of minimal SAD (thesis 4.3.3).
std::vector<CyclopsMatch> matchRegions(const std::vector<CyclopsRegion> &left,
                                       const std::vector<CyclopsRegion> &right,
                                       const CyclopsParams &params);

/// Cyclops MSER stereo matching (thesis 4.3, Gelsvartas et al. 2016).
class Cyclops {
public:
    using Params = CyclopsParams;

    explicit Cyclops(const Params &params = {});

    /// Disparity of the rectified pair `left`/`right` (CV_8UC1 or CV_8UC3 BGR, same size) in
    /// the left view: CV_32F pixels, kInvalidDisparity where no region covered the pixel.
    /// Throws std::invalid_argument on empty, differently sized or typed images.
    cv::Mat compute(const cv::Mat &left, const cv::Mat &right);

    /// Regions found in one image (stage 1 only, full resolution), for inspection and tests.
    std::vector<CyclopsRegion> detectRegions(const cv::Mat &image) const;

    /// Stage 1 with explicit parameters.
    static std::vector<CyclopsRegion> detectRegions(const cv::Mat &image, const Params &params);

    const Params &params() const { return m_params; }
    const CyclopsStageTimes &lastStageTimes() const { return m_times; }
    const CyclopsStats &lastStats() const { return m_stats; }

private:
    // Stage 4 with the strip matcher, `p` the parameters scaled for the image; `toGrey`: left/right
    // are BGR and each strip is converted to grey before matching.
    void computeStrips(const Params &p, const cv::Mat &left, const cv::Mat &right, bool toGrey,
                       const std::vector<CyclopsRegion> &regions,
                       const std::vector<CyclopsMatch> &matches, int stripHeight, int stripStep,
                       cv::Mat &disparity) const;

    Params m_params;
    CyclopsStageTimes m_times;
    CyclopsStats m_stats;
};

/// Fills gaps of at most maxGap invalid pixels in place, rows then columns
/// (CyclopsHoleFilling::Scanline): interpolated when the two ends differ by <= slopeTolerance
/// pixels, else set to the smaller (background) end.
void fillDisparityHoles(cv::Mat &disparity, int maxGap, float slopeTolerance);

} // namespace quadrobot::vision
