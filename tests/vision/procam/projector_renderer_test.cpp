// SPDX-License-Identifier: GPL-3.0-or-later
// The projector window rendered offscreen (Xvfb + Mesa) and read back, against the analytic
// projection of the same shapes through the true projector model (issue 11: within 3 px).
#include "quadrobot/vision/projector_renderer.h"

#include "xvfb_display.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

using namespace quadrobot::vision;

namespace {

// Camera-frame point (m) whose projector image is pixel (u, v) at depth z mm.
Eigen::Vector3f atProjectorPixel(const ProcamCalibration &c, double u, double v, double zMm) {
    std::vector<cv::Point2f> px{{float(u), float(v)}}, n;
    cv::undistortPoints(px, n, cv::Mat(c.projector.K),
                        cv::Mat(1, 5, CV_64F, (void *)c.projector.D.val));
    const cv::Vec3d xp(double(n[0].x) * zMm, double(n[0].y) * zMm, zMm);
    const cv::Vec3d xc = c.R_cp.t() * (xp - c.T_cp);
    return Eigen::Vector3f(float(xc[0] / 1000), float(xc[1] / 1000), float(xc[2] / 1000));
}

// Dense surface samples of the true shape (not the renderer's mesh), camera frame, m.
std::vector<Eigen::Vector3f> surfaceSamples(const DetectedObject &o) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1), a(0, float(2 * CV_PI));
    std::vector<Eigen::Vector3f> pts;
    const Eigen::Matrix3f r = o.orientation.toRotationMatrix();
    for (int i = 0; i < 40000; ++i) {
        if (o.shape == ObjectShape::Sphere) {
            Eigen::Vector3f d(u(rng), u(rng), u(rng));
            if (d.norm() < 1e-3f)
                continue;
            pts.push_back(o.position + o.radius * d.normalized());
        } else if (o.shape == ObjectShape::Cylinder) {
            const Eigen::Vector3f ax = o.axis.normalized(), e1 = ax.unitOrthogonal(),
                                  e2 = ax.cross(e1);
            const float t = a(rng), h = u(rng) * o.size.z() / 2;
            const float rr = (i % 3 == 0) ? o.radius * std::sqrt(std::abs(u(rng))) : o.radius;
            const float hh = (i % 3 == 0) ? ((i % 2) ? 1.f : -1.f) * o.size.z() / 2 : h;
            pts.push_back(o.position + ax * hh + rr * (std::cos(t) * e1 + std::sin(t) * e2));
        } else {
            Eigen::Vector3f l(u(rng), u(rng), u(rng));
            l[i % 3] = (i % 2) ? 1.f : -1.f; // on a face
            pts.push_back(o.position + r * Eigen::Vector3f(l.cwiseProduct(o.size / 2)));
        }
    }
    return pts;
}

// Where the true projector model lights the object: convex hull of the undistorted
// projections of its surface (a convex solid's silhouette), then the hull outline through
// the lens distortion, filled.
cv::Mat analyticMask(const DetectedObject &o, const ProcamCalibration &c) {
    std::vector<cv::Point2f> normalised;
    for (const Eigen::Vector3f &p : surfaceSamples(o)) {
        const cv::Point3d q =
            c.toProjector({double(p.x()) * 1000.0, double(p.y()) * 1000.0, double(p.z()) * 1000.0});
        normalised.emplace_back(float(q.x / q.z), float(q.y / q.z));
    }
    std::vector<cv::Point2f> hull;
    cv::convexHull(normalised, hull);
    std::vector<cv::Point3f> outline;
    for (size_t i = 0; i < hull.size(); ++i) {
        const cv::Point2f a = hull[i], b = hull[(i + 1) % hull.size()];
        for (int k = 0; k < 50; ++k) {
            const cv::Point2f p = a + (b - a) * (k / 50.f);
            outline.emplace_back(p.x, p.y, 1.f);
        }
    }
    std::vector<cv::Point2f> px = c.projector.project(outline);
    std::vector<cv::Point> poly;
    for (const cv::Point2f &p : px)
        poly.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
    cv::Mat mask(c.projector.size, CV_8UC1, cv::Scalar(0));
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255), cv::LINE_8, 4);
    return mask;
}

// Largest distance (px) of any pixel of mask a from mask b.
double farthestOutside(const cv::Mat &a, const cv::Mat &b) {
    cv::Mat notB = 255 - b, dist;
    cv::distanceTransform(notB, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    double worst = 0;
    cv::minMaxLoc(dist, nullptr, &worst, nullptr, nullptr, a);
    return worst;
}

cv::Mat colourMask(const cv::Mat &bgr, const std::array<std::uint8_t, 3> &rgb) {
    cv::Mat mask;
    const cv::Scalar c(rgb[2], rgb[1], rgb[0]);
    cv::inRange(bgr, c - cv::Scalar::all(8), c + cv::Scalar::all(8), mask);
    return mask;
}

class ProjectorWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (m_display.name().empty())
            GTEST_SKIP() << "no X display and no Xvfb to render the projector image";
        m_calibration = ProcamSimulator::defaultParams().truth;
    }
    // Three objects on a table ~1 m in front of the projector, kept apart in its image.
    ProjectorScene scene() const {
        ProjectorScene s;
        DetectedObject can;
        can.id = 4;
        can.shape = ObjectShape::Cylinder;
        can.position = atProjectorPixel(m_calibration, 300, 380, 950);
        can.axis = Eigen::Vector3f(0.1f, -0.85f, -0.5f).normalized(); // standing, seen from above
        can.radius = 0.04f;
        can.size = {0.08f, 0.08f, 0.12f};
        DetectedObject box;
        box.id = 7;
        box.shape = ObjectShape::Box;
        box.position = atProjectorPixel(m_calibration, 620, 330, 1050);
        box.orientation = Eigen::Quaternionf(
            Eigen::AngleAxisf(0.6f, Eigen::Vector3f(0.1f, -0.9f, -0.4f).normalized()));
        box.size = {0.10f, 0.06f, 0.15f};
        DetectedObject ball;
        ball.id = 9;
        ball.shape = ObjectShape::Sphere;
        ball.position = atProjectorPixel(m_calibration, 820, 520, 900);
        ball.radius = 0.05f;
        ball.size = {0.1f, 0.1f, 0.1f};
        s.objects = {can, box, ball};
        s.currentId = 4;
        return s;
    }

    quadrobot::testing::XvfbDisplay m_display;
    ProcamCalibration m_calibration;
};

} // namespace

TEST_F(ProjectorWindowTest, HighlightsLandWithinThreePixelsOfTheTrueProjection) {
    ProjectorWindow::Options options;
    options.visible = false;
    options.keepLastFrame = true;
    options.style.animate = false;
    ProjectorWindow window(m_calibration, options);
    std::string error;
    ASSERT_TRUE(window.start(&error)) << error;
    const ProjectorScene s = scene();
    window.setScene(s);
    ASSERT_TRUE(window.waitForFrame(5000));
    const cv::Mat frame = window.lastFrame();
    ASSERT_EQ(frame.size(), m_calibration.projector.size);
    cv::imwrite(std::string(QUADROBOT_BINARY_DIR) + "/procam_highlights.png", frame);

    for (const DetectedObject &o : s.objects) {
        const auto &colour =
            o.id == s.currentId ? options.style.currentColour : options.style.otherColour;
        cv::Mat rendered = colourMask(frame, colour);
        // Only this object's pixels: the others have the other colour or lie elsewhere.
        const cv::Mat truth = analyticMask(o, m_calibration);
        cv::Mat near;
        cv::dilate(truth, near, cv::Mat(), {-1, -1}, 20);
        rendered &= near;
        ASSERT_GT(cv::countNonZero(rendered), 500) << "object " << o.id << " not drawn";
        const double out = farthestOutside(rendered, truth);
        const double missed = farthestOutside(truth, rendered);
        EXPECT_LE(out, 3.0) << "object " << o.id << " drawn " << out << " px outside";
        EXPECT_LE(missed, 3.0) << "object " << o.id << " misses " << missed << " px of itself";
        std::printf("[ highlight ] object %d: %d px, drawn outside by %.2f px, missed by %.2f px\n",
                    o.id, cv::countNonZero(rendered), out, missed);
    }
    // The current object is the only one in the current colour.
    cv::Mat canArea;
    cv::dilate(analyticMask(s.objects[0], m_calibration), canArea, cv::Mat(), {-1, -1}, 3);
    EXPECT_EQ(cv::countNonZero(colourMask(frame, options.style.currentColour) & (255 - canArea)),
              0);
    // Outside the objects the projector stays dark.
    cv::Mat grey, lit;
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    cv::Mat all = analyticMask(s.objects[0], m_calibration) |
                  analyticMask(s.objects[1], m_calibration) |
                  analyticMask(s.objects[2], m_calibration);
    cv::dilate(all, all, cv::Mat(), {-1, -1}, 3);
    EXPECT_EQ(cv::countNonZero((grey > 0) & (255 - all)), 0);
}

TEST_F(ProjectorWindowTest, CurrentObjectFollowsTheSceneAndPulses) {
    ProjectorWindow::Options options;
    options.visible = false;
    options.keepLastFrame = true;
    ProjectorWindow window(m_calibration, options);
    std::string error;
    ASSERT_TRUE(window.start(&error)) << error;
    ProjectorScene s = scene();
    s.currentId = 9; // the ball
    const auto before = std::chrono::steady_clock::now();
    window.setScene(s);
    // setScene hands over and returns: the caller (GUI thread) never waits for GL.
    const double handOverMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before)
            .count();
    // 50 ms, not 5: the hand-over is a locked copy (microseconds), but on a loaded 2-core
    // machine the scheduler alone once took 8 ms, and this test also runs under ASan.
    EXPECT_LT(handOverMs, 50.0);
    ASSERT_TRUE(window.waitForFrame(5000));
    const cv::Mat ballMask = analyticMask(s.objects[2], m_calibration);
    const cv::Mat canMask = analyticMask(s.objects[0], m_calibration);
    // Sample the pulsing ball over a second: its brightness changes, the can's does not.
    double ballMin = 1e9, ballMax = 0, canMin = 1e9, canMax = 0;
    for (int i = 0; i < 10; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const cv::Mat f = window.lastFrame();
        const double ball = cv::mean(f, ballMask)[1]; // green: yellow's strong channel
        const double can = cv::mean(f, canMask)[0];   // blue
        ballMin = std::min(ballMin, ball);
        ballMax = std::max(ballMax, ball);
        canMin = std::min(canMin, can);
        canMax = std::max(canMax, can);
    }
    EXPECT_GT(ballMax - ballMin, 40) << "current object does not pulse";
    EXPECT_LT(canMax - canMin, 3) << "other objects must stay steady";
    EXPECT_GT(canMin, 150) << "the can is lit in the other-objects colour";
    EXPECT_GT(window.framesDrawn(), 5);
}

namespace {

// Every triangle of \a mesh at pose (R, t) (model -> camera, m) through the true projector
// model, filled: where the projector lights the real object (its CAD surface).
cv::Mat meshMask(const ObjectMesh &mesh, const Eigen::Matrix3f &r, const Eigen::Vector3f &t,
                 const ProcamCalibration &c) {
    std::vector<cv::Point3f> pts;
    for (const Eigen::Vector3f &v : mesh.vertices) {
        const Eigen::Vector3f x = r * v + t;
        pts.emplace_back(
            c.toProjector({double(x.x()) * 1000, double(x.y()) * 1000, double(x.z()) * 1000}));
    }
    const std::vector<cv::Point2f> px = c.projector.project(pts);
    cv::Mat mask(c.projector.size, CV_8UC1, cv::Scalar(0));
    for (const auto &tri : mesh.triangles) {
        std::vector<cv::Point> poly;
        for (int k : tri)
            poly.emplace_back(cvRound(px[size_t(k)].x * 16), cvRound(px[size_t(k)].y * 16));
        cv::fillConvexPoly(mask, poly, cv::Scalar(255), cv::LINE_8, 4);
    }
    return mask;
}

cv::Mat trianglesMask(const std::vector<ProjectedTriangle> &tris, cv::Size size) {
    cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
    for (const ProjectedTriangle &t : tris) {
        std::vector<cv::Point> poly;
        for (const cv::Point3f &v : t.vertex)
            poly.emplace_back(cvRound(v.x * 16), cvRound(v.y * 16));
        cv::fillConvexPoly(mask, poly, cv::Scalar(255), cv::LINE_8, 4);
    }
    return mask;
}

} // namespace

// Classified objects (thesis 4.1.3): drawn as their CAD mesh, posed as the SHOT classifier
// reports them (orientation + centre of the model cloud's box), not as their box.
TEST_F(ProjectorWindowTest, ClassifiedObjectsAreDrawnAsTheirMeshWithinThreePixels) {
    namespace fs = std::filesystem;
    const fs::path data = fs::path(QUADROBOT_SHARED_DATA_DIR) / "object-models";
    const fs::path models = fs::path(QUADROBOT_SOURCE_DIR) / "config" / "models";
    const fs::path mugObj = data / "mujoco_mug" / "mug.obj";
    const fs::path soupObj =
        data / "ycb_pybullet" / "YcbTomatoSoupCan" / "textured_simple_reoriented.obj";
    if (!fs::exists(mugObj) || !fs::exists(soupObj))
        GTEST_SKIP() << "no object meshes in " << data;
    auto mug = std::make_shared<ObjectMesh>();
    auto soup = std::make_shared<ObjectMesh>();
    std::string error;
    ASSERT_TRUE(
        loadObjectMesh(mugObj.string(), 0.01, (models / "mug.pcd").string(), mug.get(), &error))
        << error;
    ASSERT_TRUE(loadObjectMesh(soupObj.string(), 1.0, (models / "soup_can.pcd").string(),
                               soup.get(), &error))
        << error;

    // True poses (model -> camera) and the objects as the pipeline builds them from a match:
    // position = the pose applied to the model cloud's box centre.
    struct Placed {
        DetectedObject object;
        Eigen::Matrix3f r;
        Eigen::Vector3f t;
        const ObjectMesh *mesh;
    };
    std::vector<Placed> placed;
    auto place = [&](int id, const char *name, const ObjectMesh &mesh, double u, double v,
                     double zMm, const Eigen::AngleAxisf &turn) {
        Placed p;
        p.r = turn.toRotationMatrix();
        p.t = atProjectorPixel(m_calibration, u, v, zMm) - p.r * mesh.boxCentre;
        p.mesh = &mesh;
        p.object.id = id;
        p.object.shape = ObjectShape::Model;
        p.object.className = name;
        p.object.orientation = Eigen::Quaternionf(p.r);
        p.object.position = p.r * mesh.boxCentre + p.t;
        Eigen::Vector3f lo = mesh.vertices.front(), hi = lo;
        for (const Eigen::Vector3f &x : mesh.vertices) {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        p.object.size = hi - lo;
        placed.push_back(p);
    };
    // Upright as the camera sees it (model z up -> camera -y), turned so the handle shows.
    place(3, "mug", *mug, 360, 400, 900,
          Eigen::AngleAxisf(
              Eigen::Matrix3f(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(float(CV_PI / 2), Eigen::Vector3f::UnitX()))));
    place(5, "soup_can", *soup, 700, 380, 1000,
          Eigen::AngleAxisf(1.2f, Eigen::Vector3f(1.0f, 0.3f, 0.0f).normalized()));

    ProjectorWindow::Options options;
    options.visible = false;
    options.keepLastFrame = true;
    options.style.animate = false;
    options.meshes = {{"mug", mug}, {"soup_can", soup}};
    ProjectorWindow window(m_calibration, options);
    ASSERT_TRUE(window.start(&error)) << error;
    ProjectorScene s;
    for (const Placed &p : placed)
        s.objects.push_back(p.object);
    s.currentId = 3;
    window.setScene(s);
    ASSERT_TRUE(window.waitForFrame(5000));
    const cv::Mat frame = window.lastFrame();
    cv::imwrite(std::string(QUADROBOT_BINARY_DIR) + "/procam_mesh_highlights.png", frame);
    for (const Placed &p : placed) {
        const auto &colour =
            p.object.id == s.currentId ? options.style.currentColour : options.style.otherColour;
        const cv::Mat truth = meshMask(*p.mesh, p.r, p.t, m_calibration);
        cv::Mat near, rendered = colourMask(frame, colour);
        cv::dilate(truth, near, cv::Mat(), {-1, -1}, 20);
        rendered &= near;
        ASSERT_GT(cv::countNonZero(rendered), 500) << p.object.className << " not drawn";
        const double out = farthestOutside(rendered, truth);
        const double missed = farthestOutside(truth, rendered);
        EXPECT_LE(out, 3.0) << p.object.className << " drawn " << out << " px outside";
        EXPECT_LE(missed, 3.0) << p.object.className << " misses " << missed << " px";
        // Its box would light the table around it: the mesh is what is drawn.
        const double boxOut = farthestOutside(
            trianglesMask(projectObject(p.object, m_calibration), m_calibration.projector.size),
            truth);
        EXPECT_GT(boxOut, 3.0 + out) << p.object.className;
        std::printf("[ mesh highlight ] %s: %d px, drawn outside by %.2f px, missed by %.2f px "
                    "(its box: %.1f px outside)\n",
                    p.object.className.c_str(), cv::countNonZero(rendered), out, missed, boxOut);
    }
}

TEST(ProjectorWindow, MissingMonitorIsReportedNotFatal) {
    quadrobot::testing::XvfbDisplay display;
    if (display.name().empty())
        GTEST_SKIP() << "no X display and no Xvfb";
    ProjectorWindow::Options options;
    options.monitor = 5; // Xvfb has one screen
    ProjectorWindow window(ProcamSimulator::defaultParams().truth, options);
    std::string error;
    EXPECT_FALSE(window.start(&error));
    EXPECT_NE(error.find("projector monitor 5 not connected"), std::string::npos) << error;
}

// The shipped mesh list: every model of config/models gets its mesh, anchored at its cloud.
TEST(ObjectMeshList, ShippedListGivesEveryModelItsMesh) {
    namespace fs = std::filesystem;
    const fs::path models = fs::path(QUADROBOT_SOURCE_DIR) / "config" / "models";
    if (!fs::exists(fs::path(QUADROBOT_SHARED_DATA_DIR) / "object-models"))
        GTEST_SKIP() << "no object meshes in " << QUADROBOT_SHARED_DATA_DIR;
    MeshLibrary meshes;
    std::vector<std::string> warnings;
    std::string error;
    // The shipped list points at ../shared next to the checkout; this build's shared data
    // may be elsewhere, so the test reads a copy with this build's path.
    const fs::path list =
        fs::temp_directory_path() / ("quadrobot_meshes_" + std::to_string(::getpid()) + ".txt");
    {
        std::ifstream in(models / "meshes.txt");
        std::ofstream out(list);
        std::string line;
        const std::string shipped = "../../../shared/data/";
        while (std::getline(in, line)) {
            const size_t at = line.find(shipped);
            if (at != std::string::npos)
                line.replace(at, shipped.size(), std::string(QUADROBOT_SHARED_DATA_DIR) + "/");
            out << line << "\n";
        }
    }
    ASSERT_TRUE(loadMeshList(list.string(), models.string(), &meshes, &warnings, &error)) << error;
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    for (const char *name : {"soup_can", "coffee_can", "mustard_bottle", "cracker_box", "mug"}) {
        ASSERT_EQ(meshes.count(name), 1u) << name;
        EXPECT_GT(meshes.at(name)->triangles.size(), 1000u) << name;
    }
    // The mug (cm mesh scaled by 0.01) is mug-sized: 12.3 cm across with its handle.
    Eigen::Vector3f lo = meshes.at("mug")->vertices.front(), hi = lo;
    for (const Eigen::Vector3f &v : meshes.at("mug")->vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    EXPECT_NEAR((hi - lo).maxCoeff(), 0.123, 0.005);

    // A missing mesh costs its model only; a malformed line names file:line:column.
    std::ofstream(list) << "# comment\nmug " << (models / "no_such_mesh.obj").string() << "\n";
    ASSERT_TRUE(loadMeshList(list.string(), models.string(), &meshes, &warnings, &error));
    EXPECT_TRUE(meshes.empty());
    EXPECT_NE(warnings.back().find("no_such_mesh.obj: no such file"), std::string::npos);
    std::ofstream(list) << "\n  mug\n";
    EXPECT_FALSE(loadMeshList(list.string(), models.string(), &meshes, &warnings, &error));
    EXPECT_EQ(error, list.string() + ":2:3: expected \"name mesh.obj [scale]\"");
    fs::remove(list);
}
