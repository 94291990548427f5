// SPDX-License-Identifier: GPL-3.0-or-later
// Yang et al. 2016 random-dot boards (thesis 4.1.1): coordinate files, the projected image,
// blob detection, local-geometric-consistency matching and the calibration built on them.
#include "quadrobot/vision/procam_random_dots.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

namespace quadrobot::vision {

namespace {

void setError(std::string *error, const std::string &text) {
    if (error)
        *error = text;
}

// Matching constants (see matchRandomDots()).
constexpr int kFrameNeighbours = 3;      // detected frames: pairs among the 3 nearest
constexpr int kModelFrameNeighbours = 5; // model frames: pairs among the 5 nearest, because
                                         // a 26 deg tilt reorders near neighbours
constexpr int kDetectedSupport = 8;      // neighbours whose frame coordinates are compared
constexpr int kModelSupport = 12;        // model side: more, for the same reordering
constexpr int kMinSupport = 3;           // a frame pair needs 3 agreeing neighbours (6 dots)
constexpr int kHypotheses = 300;         // best-scoring frame pairs checked globally
constexpr int kMinMatches = 12;          // fewer cannot calibrate a view reliably

struct Frame {
    int p = 0, a = 0, b = 0;
    std::vector<cv::Point2d> coords; // other neighbours in the affine frame (p; a - p, b - p)
    std::vector<int> ids;            // their indices
    bool positive = true;            // orientation of (a - p, b - p)
};

std::vector<std::vector<int>> nearest(const std::vector<cv::Point2f> &pts, int k) {
    std::vector<std::vector<int>> out(pts.size());
    std::vector<int> order(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        std::iota(order.begin(), order.end(), 0);
        std::vector<double> d(pts.size());
        for (size_t j = 0; j < pts.size(); ++j)
            d[j] = cv::norm(pts[j] - pts[i]);
        const int n = std::min<int>(k + 1, static_cast<int>(pts.size()));
        std::partial_sort(order.begin(), order.begin() + n, order.end(),
                          [&](int x, int y) { return d[size_t(x)] < d[size_t(y)]; });
        for (int j = 0; j < n; ++j)
            if (order[size_t(j)] != static_cast<int>(i))
                out[i].push_back(order[size_t(j)]);
        if (static_cast<int>(out[i].size()) > k)
            out[i].resize(size_t(k));
    }
    return out;
}

std::vector<Frame> frames(const std::vector<cv::Point2f> &pts, int frameNeighbours, int support) {
    const auto nn = nearest(pts, frameNeighbours + support);
    std::vector<Frame> out;
    for (size_t i = 0; i < pts.size(); ++i) {
        const std::vector<int> &n = nn[i];
        const int fn = std::min<int>(frameNeighbours, static_cast<int>(n.size()));
        for (int x = 0; x < fn; ++x) {
            for (int y = 0; y < fn; ++y) {
                if (x == y)
                    continue;
                Frame f;
                f.p = static_cast<int>(i);
                f.a = n[size_t(x)];
                f.b = n[size_t(y)];
                const cv::Point2d u = pts[size_t(f.a)] - pts[i], v = pts[size_t(f.b)] - pts[i];
                const double det = u.x * v.y - u.y * v.x;
                // Nearly collinear frames (< ~11 deg) amplify noise into the coordinates.
                if (std::abs(det) < 0.2 * cv::norm(u) * cv::norm(v))
                    continue;
                f.positive = det > 0;
                for (int id : n) {
                    if (id == f.a || id == f.b)
                        continue;
                    const cv::Point2d w = pts[size_t(id)] - pts[i];
                    f.coords.emplace_back((w.x * v.y - w.y * v.x) / det,
                                          (u.x * w.y - u.y * w.x) / det);
                    f.ids.push_back(id);
                }
                out.push_back(std::move(f));
            }
        }
    }
    return out;
}

// Model dots mapped by \a h (model -> image), each matched to the nearest detected dot within
// \a tol px (one-to-one, nearest wins). Returns detected -> model.
std::vector<int> assign(const cv::Mat &h, const std::vector<cv::Point2f> &detected,
                        const std::vector<cv::Point2f> &model, double tol) {
    std::vector<int> match(detected.size(), -1);
    std::vector<double> best(detected.size(), tol);
    std::vector<cv::Point2f> mapped;
    cv::perspectiveTransform(model, mapped, h);
    for (size_t m = 0; m < mapped.size(); ++m) {
        for (size_t d = 0; d < detected.size(); ++d) {
            const double dist = cv::norm(mapped[m] - detected[d]);
            if (dist < best[d]) {
                best[d] = dist;
                match[d] = static_cast<int>(m);
            }
        }
    }
    // One-to-one: a model dot claimed by two detections keeps the nearer one.
    std::vector<int> owner(model.size(), -1);
    for (size_t d = 0; d < detected.size(); ++d) {
        if (match[d] < 0)
            continue;
        int &o = owner[size_t(match[d])];
        if (o < 0 || best[size_t(o)] > best[d]) {
            if (o >= 0)
                match[size_t(o)] = -1;
            o = static_cast<int>(d);
        } else {
            match[d] = -1;
        }
    }
    return match;
}

int countMatches(const std::vector<int> &m) {
    return static_cast<int>(std::count_if(m.begin(), m.end(), [](int x) { return x >= 0; }));
}

cv::Mat fitHomography(const std::vector<int> &match, const std::vector<cv::Point2f> &detected,
                      const std::vector<cv::Point2f> &model, double *rms) {
    std::vector<cv::Point2f> src, dst;
    for (size_t d = 0; d < match.size(); ++d) {
        if (match[d] >= 0) {
            src.push_back(model[size_t(match[d])]);
            dst.push_back(detected[d]);
        }
    }
    if (src.size() < 4)
        return {};
    cv::Mat h = cv::findHomography(src, dst, 0);
    if (!h.empty() && rms) {
        std::vector<cv::Point2f> back;
        cv::perspectiveTransform(src, back, h);
        double s = 0;
        for (size_t i = 0; i < back.size(); ++i)
            s += std::pow(cv::norm(back[i] - dst[i]), 2);
        *rms = std::sqrt(s / static_cast<double>(back.size()));
    }
    return h;
}

cv::Mat toMat(const cv::Vec<double, 5> &d) {
    return cv::Mat(1, 5, CV_64F, const_cast<double *>(d.val)).clone();
}

} // namespace

bool loadRandomDotPattern(const std::string &path, RandomDotPattern *pattern, std::string *error) {
    std::ifstream in(path);
    if (!in) {
        setError(error, path + ": no such file or not readable");
        return false;
    }
    RandomDotPattern p;
    std::string line;
    int lineNo = 0;
    auto fail = [&](const std::string &what) {
        setError(error, path + ":" + std::to_string(lineNo) + ":1: " + what);
        return false;
    };
    ++lineNo;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!std::getline(in, line) || !(std::istringstream(line) >> x0 >> y0 >> x1 >> y1) ||
        x1 <= x0 || y1 <= y0)
        return fail("expected the extent \"x0 y0 x1 y1\"");
    p.extent = {x0, y0, x1 - x0, y1 - y0};
    ++lineNo;
    long count = 0;
    if (!std::getline(in, line) || !(std::istringstream(line) >> count) || count < 4)
        return fail("expected the number of dots (at least 4)");
    for (long i = 0; i < count; ++i) {
        ++lineNo;
        double x = 0, y = 0;
        if (!std::getline(in, line))
            return fail("file ends after " + std::to_string(i) + " of " + std::to_string(count) +
                        " dots");
        if (!(std::istringstream(line) >> x >> y))
            return fail("expected a dot \"x y\"");
        p.points.emplace_back(static_cast<float>(x), static_cast<float>(y));
    }
    *pattern = std::move(p);
    return true;
}

std::vector<cv::Point3f> randomDotBoardPoints(const RandomDotParams &params) {
    std::vector<cv::Point3f> out;
    for (const cv::Point2f &p : params.printed.points)
        out.emplace_back(
            static_cast<float>((double(p.x) - params.printed.extent.x) * params.unitMm),
            static_cast<float>((double(p.y) - params.printed.extent.y) * params.unitMm), 0.f);
    return out;
}

namespace {
double projectedScale(const RandomDotParams &p) {
    if (p.projectedScalePx > 0)
        return p.projectedScalePx;
    const cv::Rect2d &e = p.projected.extent;
    if (e.width <= 0 || e.height <= 0)
        return 1;
    return 0.6 * std::min(p.projector.width / e.width, p.projector.height / e.height);
}
cv::Point2d projectedTopLeft(const RandomDotParams &p) {
    if (p.projectedOrigin.x >= 0 && p.projectedOrigin.y >= 0)
        return p.projectedOrigin;
    const double s = projectedScale(p);
    return {(p.projector.width - s * p.projected.extent.width) / 2,
            (p.projector.height - s * p.projected.extent.height) / 2};
}
} // namespace

std::vector<cv::Point2f> randomDotProjectorPixels(const RandomDotParams &params) {
    const double s = projectedScale(params);
    const cv::Point2d o = projectedTopLeft(params);
    std::vector<cv::Point2f> out;
    for (const cv::Point2f &p : params.projected.points)
        out.emplace_back(static_cast<float>(o.x + s * (double(p.x) - params.projected.extent.x)),
                         static_cast<float>(o.y + s * (double(p.y) - params.projected.extent.y)));
    return out;
}

cv::Mat randomDotProjectorImage(const RandomDotParams &params) {
    cv::Mat img(params.projector, CV_8UC1, cv::Scalar(0));
    constexpr int kShift = 4; // 1/16 px centres: anti-aliased dots where the model says
    const double r = params.dotRadiusUnits * projectedScale(params);
    for (const cv::Point2f &c : randomDotProjectorPixels(params))
        cv::circle(img, cv::Point(cvRound(c.x * 16), cvRound(c.y * 16)), cvRound(r * 16),
                   cv::Scalar(255), cv::FILLED, cv::LINE_AA, kShift);
    return img;
}

std::vector<int> matchRandomDots(const std::vector<cv::Point2f> &detected,
                                 const std::vector<cv::Point2f> &model, double *rmsPx) {
    const int need =
        std::max<int>(kMinMatches, static_cast<int>(std::min(detected.size(), model.size()) / 3));
    if (static_cast<int>(detected.size()) < need || static_cast<int>(model.size()) < need)
        return {};
    // Median nearest-neighbour distance of the detections: the scale of "the same dot".
    std::vector<double> gaps;
    {
        const auto nn1 = nearest(detected, 1);
        for (size_t i = 0; i < detected.size(); ++i)
            if (!nn1[i].empty())
                gaps.push_back(cv::norm(detected[size_t(nn1[i][0])] - detected[i]));
    }
    std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() / 2), gaps.end());
    const double gap = gaps[gaps.size() / 2];
    // A third of the typical gap: random dots are rarely closer (Yang's boards keep a minimum
    // distance), and lens distortion left over from a homography stays well below it.
    const double tol = gap / 3;

    const std::vector<Frame> det = frames(detected, kFrameNeighbours, kDetectedSupport);
    const std::vector<Frame> mod = frames(model, kModelFrameNeighbours, kModelSupport);
    struct Hypothesis {
        int score;
        size_t d, m;
    };
    std::vector<Hypothesis> hyps;
    for (size_t i = 0; i < det.size(); ++i) {
        for (size_t j = 0; j < mod.size(); ++j) {
            if (det[i].positive != mod[j].positive)
                continue; // a board seen from its front keeps the orientation
            int score = 0;
            const std::vector<cv::Point2d> &coords = det[i].coords;
            for (size_t ci = 0; ci < coords.size(); ++ci) {
                if (score + static_cast<int>(coords.size() - ci) < kMinSupport)
                    break; // cannot reach the support any more: most pairs stop here
                const cv::Point2d &c = coords[ci];
                // Frame coordinates drift with distance from the frame under perspective:
                // 0.15 + 10 % of the coordinate.
                const double t = 0.15 + 0.1 * std::hypot(c.x, c.y);
                for (const cv::Point2d &m : mod[j].coords) {
                    if (std::abs(c.x - m.x) < t && std::abs(c.y - m.y) < t) {
                        ++score;
                        break;
                    }
                }
            }
            if (score >= kMinSupport)
                hyps.push_back({score, i, j});
        }
    }
    std::sort(hyps.begin(), hyps.end(),
              [](const Hypothesis &x, const Hypothesis &y) { return x.score > y.score; });
    if (hyps.size() > size_t(kHypotheses))
        hyps.resize(size_t(kHypotheses));

    std::vector<int> best;
    int bestCount = 0;
    for (const Hypothesis &h : hyps) {
        const Frame &df = det[h.d], &mf = mod[h.m];
        std::vector<int> seed(detected.size(), -1);
        seed[size_t(df.p)] = mf.p;
        seed[size_t(df.a)] = mf.a;
        seed[size_t(df.b)] = mf.b;
        for (size_t k = 0; k < df.coords.size(); ++k) {
            const cv::Point2d &c = df.coords[k];
            const double t = 0.15 + 0.1 * std::hypot(c.x, c.y);
            for (size_t l = 0; l < mf.coords.size(); ++l)
                if (std::abs(c.x - mf.coords[l].x) < t && std::abs(c.y - mf.coords[l].y) < t) {
                    seed[size_t(df.ids[k])] = mf.ids[l];
                    break;
                }
        }
        cv::Mat H = fitHomography(seed, detected, model, nullptr);
        if (H.empty())
            continue;
        // Grow: the seed's homography (local) predicts the rest; refit on what matched.
        std::vector<int> m = assign(H, detected, model, 2 * tol);
        for (int round = 0; round < 3 && countMatches(m) >= 4; ++round) {
            H = fitHomography(m, detected, model, nullptr);
            if (H.empty())
                break;
            m = assign(H, detected, model, tol);
        }
        const int n = countMatches(m);
        if (n > bestCount) {
            bestCount = n;
            best = m;
        }
        // Most dots explained: a random pattern has no second consistent explanation.
        if (bestCount >= 0.8 * static_cast<double>(std::min(detected.size(), model.size())))
            break;
    }
    if (bestCount < need)
        return {};
    if (rmsPx)
        fitHomography(best, detected, model, rmsPx);
    return best;
}

RandomDotDetection detectRandomDots(const cv::Mat &gray, const RandomDotParams &params) {
    RandomDotDetection out;
    cv::SimpleBlobDetector::Params bp;
    // Dots of 1.2-25 px radius: Yang's 4 mm dots from ~2 m down to 0.3 m with f ~ 1000 px.
    bp.minArea = 4;
    bp.maxArea = 2000;
    bp.minDistBetweenBlobs = 3;
    // As detectDots(): thresholds from 10 levels for a dim room.
    bp.minThreshold = 10;
    bp.maxThreshold = 245;
    bp.thresholdStep = 10;
    bp.filterByColor = true;
    bp.filterByCircularity = true;
    bp.minCircularity = 0.6f; // a dot seen at 60 deg is still an ellipse of circularity ~0.7
    auto blobs = [&](uchar colour) {
        bp.blobColor = colour;
        std::vector<cv::KeyPoint> kp;
        cv::SimpleBlobDetector::create(bp)->detect(gray, kp);
        std::vector<cv::Point2f> pts;
        for (const cv::KeyPoint &k : kp)
            pts.push_back(k.pt);
        return pts;
    };
    const std::vector<cv::Point2f> dark = blobs(0);
    std::vector<cv::Point2f> boardModel;
    for (const cv::Point3f &p : randomDotBoardPoints(params))
        boardModel.emplace_back(p.x, p.y);
    const std::vector<int> printed = matchRandomDots(dark, boardModel);
    if (printed.empty())
        return out;
    for (size_t i = 0; i < dark.size(); ++i) {
        if (printed[i] >= 0) {
            out.printed.push_back(dark[i]);
            out.printedIds.push_back(printed[i]);
        }
    }
    // Bright blobs off the board (the projector also lights the wall) are another plane:
    // keep those inside the printed dots' hull.
    std::vector<cv::Point2f> hull;
    cv::convexHull(out.printed, hull);
    std::vector<cv::Point2f> bright;
    for (const cv::Point2f &p : blobs(255))
        if (cv::pointPolygonTest(hull, p, false) > 0)
            bright.push_back(p);
    const std::vector<int> projected = matchRandomDots(bright, randomDotProjectorPixels(params));
    for (size_t i = 0; i < projected.size(); ++i) {
        if (projected[i] >= 0) {
            out.projected.push_back(bright[i]);
            out.projectedIds.push_back(projected[i]);
        }
    }
    return out;
}

bool calibrateRandomDots(const std::vector<cv::Mat> &frames,
                         const std::vector<RandomDotParams> &params, ProcamCalibration *out,
                         std::string *error, std::vector<int> *usedFrames) {
    if (frames.empty() || params.size() != frames.size()) {
        setError(error, "need one random-dot description per frame");
        return false;
    }
    std::vector<RandomDotDetection> found;
    std::vector<int> used;
    cv::Size cameraSize;
    for (size_t i = 0; i < frames.size(); ++i) {
        RandomDotDetection d = detectRandomDots(frames[i], params[i]);
        if (!d.complete())
            continue;
        cameraSize = frames[i].size();
        found.push_back(std::move(d));
        used.push_back(static_cast<int>(i));
    }
    if (found.size() < 3) {
        setError(error, "printed and projected random dots matched in " +
                            std::to_string(found.size()) + " of " + std::to_string(frames.size()) +
                            " frames; need at least 3");
        return false;
    }
    // Zhang on the printed dots first: H_cb needs undistorted camera points (thesis step 3).
    std::vector<std::vector<cv::Point3f>> obj;
    std::vector<std::vector<cv::Point2f>> img;
    for (size_t k = 0; k < found.size(); ++k) {
        const std::vector<cv::Point3f> board = randomDotBoardPoints(params[size_t(used[k])]);
        std::vector<cv::Point3f> o;
        for (int id : found[k].printedIds)
            o.push_back(board[size_t(id)]);
        obj.push_back(o);
        img.push_back(found[k].printed);
    }
    PinholeModel camera;
    try {
        cv::Mat k, dist;
        std::vector<cv::Mat> rv, tv;
        cv::calibrateCamera(obj, img, cameraSize, k, dist, rv, tv);
        camera = {cameraSize, cv::Matx33d(k), cv::Vec<double, 5>(dist.ptr<double>())};
    } catch (const cv::Exception &e) {
        setError(error, std::string("camera calibration failed: ") + e.what());
        return false;
    }
    std::vector<ProcamView> views;
    const cv::TermCriteria iter(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-6);
    for (size_t k = 0; k < found.size(); ++k) {
        const RandomDotParams &p = params[size_t(used[k])];
        ProcamView v;
        v.cameraObject = obj[k];
        v.cameraImage = img[k];
        // Thesis 4.1.1 step 4: board -> camera homography from the undistorted printed dots,
        // the projected dots through its inverse onto the board.
        std::vector<cv::Point2f> printedU, projectedU, board2d, onBoard;
        cv::undistortPoints(found[k].printed, printedU, cv::Mat(camera.K), toMat(camera.D),
                            cv::noArray(), cv::Mat(camera.K), iter);
        cv::undistortPoints(found[k].projected, projectedU, cv::Mat(camera.K), toMat(camera.D),
                            cv::noArray(), cv::Mat(camera.K), iter);
        for (const cv::Point3f &b : obj[k])
            board2d.emplace_back(b.x, b.y);
        const cv::Mat hcb = cv::findHomography(board2d, printedU, 0);
        if (hcb.empty()) {
            setError(error, "board-camera homography failed");
            return false;
        }
        cv::perspectiveTransform(projectedU, onBoard, hcb.inv());
        const std::vector<cv::Point2f> pix = randomDotProjectorPixels(p);
        for (size_t i = 0; i < onBoard.size(); ++i) {
            v.projObject.emplace_back(onBoard[i].x, onBoard[i].y, 0.f);
            v.projCamera.push_back(found[k].projected[i]);
            v.projImage.push_back(pix[size_t(found[k].projectedIds[i])]);
        }
        views.push_back(std::move(v));
    }
    if (!calibrateViews(views, cameraSize, params.front().projector, out, error, true))
        return false;
    out->method = "randomdots";
    if (usedFrames)
        *usedFrames = used;
    return true;
}

} // namespace quadrobot::vision
