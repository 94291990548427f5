// SPDX-License-Identifier: GPL-3.0-or-later
// A simulated camera-projector pair with known parameters (tests and docs of issue 11): a
// flat board with printed dark circles, lit by ambient light and by the projector's image
// (thesis fig. 4.4). Rendering is physical enough for the calibration to be tested honestly:
// each camera pixel's ray (through the real, distorted camera model) meets the board, that
// board point is projected through the distorted projector model into the projector image,
// and the pixel's brightness is albedo x (ambient + projector light), 2x2 supersampled.
#include "quadrobot/vision/procam_calibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace quadrobot::vision {

namespace {
constexpr double kBoardAlbedo = 0.85;        // white paper
constexpr double kPrintAlbedo = 0.08;        // black toner
constexpr double kBackground = 0.15;         // a dark wall behind the board
constexpr double kPrintedRadius = 1.0 / 3.0; // printed circle radius, in grid spacings
constexpr double kMarginMm = 30;             // printed grid starts 30 mm in from the board corner
constexpr int kSuper = 2;                    // 2x2 supersampling: anti-aliased circle edges

cv::Rect2d boundsOf(const std::vector<cv::Point2f> &pts) {
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (const cv::Point2f &p : pts) {
        x0 = std::min(x0, double(p.x));
        y0 = std::min(y0, double(p.y));
        x1 = std::max(x1, double(p.x));
        y1 = std::max(y1, double(p.y));
    }
    return {x0, y0, x1 - x0, y1 - y0};
}
} // namespace

ProcamSimulator::Params ProcamSimulator::defaultParams() {
    Params p;
    ProcamCalibration &t = p.truth;
    // 960x720 keeps a render (2x2 supersampled) under a second on the shared build machine.
    t.camera.size = {960, 720};
    t.camera.K = {1050, 0, 485, 0, 1046, 362, 0, 0, 1};
    t.camera.D = {-0.12, 0.08, 0.0005, -0.0003, 0};
    t.projector.size = {1024, 768};
    // A projector's principal point sits low (its image is shifted up by the lens offset).
    t.projector.K = {1800, 0, 520, 0, 1790, 700, 0, 0, 1};
    t.projector.D = {0.03, -0.05, 0, 0, 0};
    cv::Mat r;
    // Turned so that both views meet ~1 m ahead (projector 120 mm to the camera's right, its
    // principal point low in its image): 0.17 rad down and 0.12 rad in.
    cv::Rodrigues(cv::Vec3d(0.17, 0.12, 0.01), r);
    t.R_cp = cv::Matx33d(r);
    t.T_cp = {-120, 10, 15};
    p.pattern.projector = t.projector.size;
    return p;
}

ProcamSimulator::ProcamSimulator(Params params)
    : m_params(std::move(params)) {}

cv::Point2d ProcamSimulator::printedOffsetMm() const {
    return {kMarginMm, kMarginMm};
}

cv::Mat ProcamSimulator::render(const cv::Vec3d &rvec, const cv::Vec3d &tvec,
                                const cv::Mat &projectorImage) const {
    const ProcamCalibration &t = m_params.truth;
    const cv::Mat proj =
        projectorImage.empty() ? projectedDotImage(m_params.pattern) : projectorImage;
    const cv::Size big(t.camera.size.width * kSuper, t.camera.size.height * kSuper);

    // Rays of every (supersampled) pixel through the distorted camera model: the same for
    // every pose, so computed once (undistortPoints is the slow step).
    if (m_rays.empty()) {
        std::vector<cv::Point2f> pix;
        pix.reserve(static_cast<size_t>(big.area()));
        for (int y = 0; y < big.height; ++y)
            for (int x = 0; x < big.width; ++x)
                pix.emplace_back((x + 0.5f) / kSuper - 0.5f, (y + 0.5f) / kSuper - 0.5f);
        cv::undistortPoints(pix, m_rays, cv::Mat(t.camera.K),
                            cv::Mat(1, 5, CV_64F, (void *)t.camera.D.val), cv::noArray(),
                            cv::noArray(),
                            {cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-6});
    }
    const std::vector<cv::Point2f> &rays = m_rays;

    cv::Matx33d rb;
    cv::Rodrigues(rvec, rb);
    const cv::Vec3d n = rb * cv::Vec3d(0, 0, 1); // board normal in the camera frame
    const cv::Vec3d ex = rb * cv::Vec3d(1, 0, 0), ey = rb * cv::Vec3d(0, 1, 0);
    const double nd = n.dot(tvec);

    // Board coordinates of each ray's hit, and its 3-D point.
    std::vector<cv::Point3f> hits(rays.size());
    std::vector<cv::Point2f> boardXY(rays.size());
    std::vector<uchar> onBoard(rays.size(), 0);
    const bool randomDots = !m_params.printedDotsMm.empty();
    // Random-dot boards have their origin at the corner; the circle grid starts inside.
    const double x0 = randomDots ? 0.0 : -kMarginMm, y0 = randomDots ? 0.0 : -kMarginMm;
    const double x1 = x0 + m_params.boardMm.width, y1 = y0 + m_params.boardMm.height;
    for (size_t i = 0; i < rays.size(); ++i) {
        const cv::Vec3d d(rays[i].x, rays[i].y, 1.0);
        const double denom = n.dot(d);
        if (std::abs(denom) < 1e-9)
            continue;
        const double s = nd / denom;
        if (s <= 0)
            continue;
        const cv::Vec3d p = s * d;
        const cv::Vec3d rel = p - tvec;
        const double bx = rel.dot(ex), by = rel.dot(ey);
        if (bx < x0 || bx > x1 || by < y0 || by > y1)
            continue;
        hits[i] = cv::Point3f(static_cast<float>(p[0]), static_cast<float>(p[1]),
                              static_cast<float>(p[2]));
        boardXY[i] = cv::Point2f(static_cast<float>(bx), static_cast<float>(by));
        onBoard[i] = 1;
    }
    // Where the projector puts each board point (distorted projector model).
    std::vector<cv::Point2f> projPix;
    cv::Mat rcp;
    cv::Rodrigues(cv::Mat(t.R_cp), rcp);
    cv::projectPoints(hits, rcp, cv::Mat(t.T_cp), cv::Mat(t.projector.K),
                      cv::Mat(1, 5, CV_64F, (void *)t.projector.D.val), projPix);

    const std::vector<cv::Point3f> printed = printedDotCentres(m_params.pattern);
    const double pr = kPrintedRadius * m_params.pattern.spacingMm;
    const double s = m_params.pattern.spacingMm;
    // Random dots: buckets of 10 mm cells, each listing the dots that reach into it.
    constexpr double kCell = 10;
    const int cols = static_cast<int>(std::ceil(m_params.boardMm.width / kCell)) + 1;
    const int rows = static_cast<int>(std::ceil(m_params.boardMm.height / kCell)) + 1;
    std::vector<std::vector<cv::Point2d>> buckets(randomDots ? size_t(cols * rows) : 0);
    const double rr2 = m_params.printedDotRadiusMm * m_params.printedDotRadiusMm;
    for (const cv::Point2f &df : m_params.printedDotsMm) {
        const cv::Point2d d(df);
        const double r = m_params.printedDotRadiusMm;
        for (int cy = std::max(0, int((d.y - r) / kCell));
             cy <= std::min(rows - 1, int((d.y + r) / kCell)); ++cy)
            for (int cx = std::max(0, int((d.x - r) / kCell));
                 cx <= std::min(cols - 1, int((d.x + r) / kCell)); ++cx)
                buckets[size_t(cy * cols + cx)].push_back(d);
    }
    cv::Mat big32(big, CV_32F);
    for (size_t i = 0; i < rays.size(); ++i) {
        float &out = big32.at<float>(static_cast<int>(i / static_cast<size_t>(big.width)),
                                     static_cast<int>(i % static_cast<size_t>(big.width)));
        if (!onBoard[i]) {
            out = static_cast<float>(kBackground * m_params.ambient);
            continue;
        }
        double albedo = kBoardAlbedo;
        const double bx = boardXY[i].x, by = boardXY[i].y;
        if (randomDots) {
            const int cx = std::clamp(int(bx / kCell), 0, cols - 1);
            const int cy = std::clamp(int(by / kCell), 0, rows - 1);
            for (const cv::Point2d &d : buckets[size_t(cy * cols + cx)]) {
                if ((bx - d.x) * (bx - d.x) + (by - d.y) * (by - d.y) <= rr2) {
                    albedo = kPrintAlbedo;
                    break;
                }
            }
        }
        // Nearest printed circle: the grid is regular, so look only at the cell around it.
        const int row = cvRound(by / s);
        for (int rr = row - 1; rr <= row + 1 && albedo == kBoardAlbedo && !randomDots; ++rr) {
            if (rr < 0 || rr >= m_params.pattern.grid.height)
                continue;
            for (int j = 0; j < m_params.pattern.grid.width; ++j) {
                const cv::Point3f &c =
                    printed[static_cast<size_t>(rr * m_params.pattern.grid.width + j)];
                const double dx = bx - double(c.x), dy = by - double(c.y);
                if (dx * dx + dy * dy <= pr * pr) {
                    albedo = kPrintAlbedo;
                    break;
                }
            }
        }
        double light = m_params.ambient;
        const cv::Point2f &q = projPix[i];
        if (hits[i].z > 0 && q.x >= 0 && q.y >= 0 && q.x < proj.cols - 1 && q.y < proj.rows - 1) {
            // Bilinear sample of the projector image (its pixels are small squares of light).
            const int qx = static_cast<int>(q.x), qy = static_cast<int>(q.y);
            const double fx = q.x - qx, fy = q.y - qy;
            const double v = (1 - fx) * (1 - fy) * proj.at<uchar>(qy, qx) +
                             fx * (1 - fy) * proj.at<uchar>(qy, qx + 1) +
                             (1 - fx) * fy * proj.at<uchar>(qy + 1, qx) +
                             fx * fy * proj.at<uchar>(qy + 1, qx + 1);
            light += v / 255.0;
        }
        out = static_cast<float>(albedo * light);
    }
    cv::Mat small;
    cv::resize(big32, small, t.camera.size, 0, 0, cv::INTER_AREA);
    cv::Mat noise(small.size(), CV_32F);
    cv::RNG rng(m_params.seed + static_cast<unsigned>(std::abs(tvec[0] * 1000 + tvec[1])));
    rng.fill(noise, cv::RNG::NORMAL, 0, m_params.noiseSigma);
    cv::Mat out;
    cv::Mat(small * 160.0 + noise).convertTo(out, CV_8U); // full light on white: 136 levels
    return out;
}

bool ProcamSimulator::projectedOnRightHalf(const cv::Vec3d &rvec, const cv::Vec3d &tvec,
                                           const DotPatternParams &pattern) const {
    const ProcamCalibration &t = m_params.truth;
    // Projector pixel -> ray in the projector frame -> camera frame -> board plane.
    std::vector<cv::Point2f> dots = projectedDotCentres(pattern), rays;
    cv::undistortPoints(dots, rays, cv::Mat(t.projector.K),
                        cv::Mat(1, 5, CV_64F, (void *)t.projector.D.val));
    cv::Matx33d rb;
    cv::Rodrigues(rvec, rb);
    const cv::Matx33d rpc = t.R_cp.t();
    const cv::Vec3d origin = -(rpc * t.T_cp);
    const cv::Vec3d n = rb * cv::Vec3d(0, 0, 1);
    const cv::Vec3d ex = rb * cv::Vec3d(1, 0, 0), ey = rb * cv::Vec3d(0, 1, 0);
    const double printedRight =
        (2.0 * (m_params.pattern.grid.width - 1) + 1) * m_params.pattern.spacingMm;
    const double margin = 15; // keep projected dots 15 mm off the printed grid and board edge
    const double x0 = -kMarginMm, y0 = -kMarginMm;
    const double x1 = x0 + m_params.boardMm.width, y1 = y0 + m_params.boardMm.height;
    std::vector<cv::Point3f> onBoard;
    for (const cv::Point2f &r : rays) {
        const cv::Vec3d d = rpc * cv::Vec3d(r.x, r.y, 1.0);
        const double s = n.dot(tvec - origin) / n.dot(d);
        if (s <= 0)
            return false;
        const cv::Vec3d rel = origin + s * d - tvec;
        const double bx = rel.dot(ex), by = rel.dot(ey);
        if (bx < printedRight + margin || bx > x1 - margin || by < y0 + margin || by > y1 - margin)
            return false;
        const cv::Vec3d p = origin + s * d;
        onBoard.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]),
                             static_cast<float>(p[2]));
    }
    (void)x0;
    // The camera sees every projected dot and the whole printed grid, 40 px off the edges.
    std::vector<cv::Point3f> all = onBoard;
    for (const cv::Point3f &p : printedDotCentres(m_params.pattern)) {
        const cv::Vec3d c = rb * cv::Vec3d(p.x, p.y, 0) + tvec;
        all.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]),
                         static_cast<float>(c[2]));
    }
    for (const cv::Point2f &q : t.camera.project(all)) {
        if (q.x < 40 || q.y < 40 || q.x > t.camera.size.width - 40 ||
            q.y > t.camera.size.height - 40)
            return false;
    }
    return true;
}

std::vector<ProcamSimulator::View> ProcamSimulator::views(int count) const {
    std::vector<View> out;
    std::mt19937 rng(m_params.seed);
    std::uniform_real_distribution<double> tilt(-0.45, 0.45); // up to ~26 deg about x and y
    std::uniform_real_distribution<double> spin(-0.15, 0.15);
    std::uniform_real_distribution<double> dist(750, 1150); // mm
    std::uniform_real_distribution<double> shift(-60, 60);  // mm
    std::bernoulli_distribution flip(0.5); // the board turned round: printed half on the right
    const ProcamCalibration &t = m_params.truth;
    const cv::Vec3d projCentreCam = -(t.R_cp.t() * t.T_cp);
    const double rightCentreX = m_params.boardMm.width * 0.75 - kMarginMm;
    const double centreY = m_params.boardMm.height * 0.5 - kMarginMm;
    // The grid's extent in projector pixels, and 3 x 3 places for it 40 px off the edges.
    DotPatternParams base = m_params.pattern;
    const std::vector<cv::Point2f> centred = projectedDotCentres(base);
    const cv::Rect2d box = boundsOf(centred);
    const double spacing = centred.size() > 1 ? cv::norm(centred[1] - centred[0]) / 2 : 20;
    const double r = spacing / 3;
    const double freeX = base.projector.width - box.width - 2 * (40 + r);
    const double freeY = base.projector.height - box.height - 2 * (40 + r);
    for (int v = 0; v < count; ++v) {
        DotPatternParams pattern = base;
        pattern.projectedSpacingPx = spacing;
        // 10 %, 50 %, 90 % of the free range: the extreme corners of the projector image
        // leave no room for the printed half inside the narrower camera view.
        pattern.projectedOrigin = {40 + r + freeX * (0.1 + 0.4 * (v % 3)),
                                   40 + r + freeY * (0.1 + 0.4 * ((v / 3) % 3))};
        // The ray through the grid's centre: the board's right half goes where it lands.
        const std::vector<cv::Point2f> dots = projectedDotCentres(pattern);
        const cv::Rect2d b = boundsOf(dots);
        std::vector<cv::Point2f> c{{float(b.x + b.width / 2), float(b.y + b.height / 2)}}, ray;
        cv::undistortPoints(c, ray, cv::Mat(t.projector.K),
                            cv::Mat(1, 5, CV_64F, (void *)t.projector.D.val));
        cv::Vec3d axis = t.R_cp.t() * cv::Vec3d(ray[0].x, ray[0].y, 1.0);
        axis /= cv::norm(axis);
        for (int attempt = 0; attempt < 20000; ++attempt) {
            const double turn = flip(rng) ? CV_PI : 0.0;
            cv::Matx33d rb, rt, rr;
            cv::Rodrigues(cv::Vec3d(tilt(rng), tilt(rng), 0), rt);
            cv::Rodrigues(cv::Vec3d(0, 0, turn + spin(rng)), rr);
            rb = rt * rr;
            cv::Vec3d rvec;
            cv::Rodrigues(cv::Mat(rb), rvec);
            const cv::Vec3d target =
                projCentreCam + dist(rng) * axis + cv::Vec3d(shift(rng), shift(rng), 0);
            const cv::Vec3d tvec = target - rb * cv::Vec3d(rightCentreX, centreY, 0);
            if (projectedOnRightHalf(rvec, tvec, pattern)) {
                out.push_back({rvec, tvec, pattern});
                break;
            }
        }
    }
    return out;
}

cv::Mat ProcamSimulator::render(const View &view) const {
    return render(view.rvec, view.tvec, projectedDotImage(view.pattern));
}

} // namespace quadrobot::vision
