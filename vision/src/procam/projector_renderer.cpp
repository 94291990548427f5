// SPDX-License-Identifier: GPL-3.0-or-later
// Object highlights for the projector (thesis 4.1.3). The thesis inserted object meshes into a
// PCL 3-D viewer whose virtual camera had the projector's intrinsics. Here the shapes are
// tessellated on the CPU and every vertex goes through the full projector model (R_cp, T_cp,
// K_p and the distortion D_p of eq. 4.5), so the drawn outline is where the calibrated
// projector really lights the object - a GL perspective matrix could not apply D_p. GL then
// only fills the triangles (orthographic, projector pixels) with a depth test.
// All GLFW / OpenGL use of the project is in this translation unit.
#include "quadrobot/vision/projector_renderer.h"

#include <opencv2/calib3d.hpp>

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GL/glext.h>
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace quadrobot::vision {

namespace {

// Tessellation: 64 segments around a circle keep the chord within r (1 - cos(pi/64)) =
// 0.12 % of the radius (0.1 px for a 4 cm can at 1 m under f = 1800 px); 8 subdivisions per
// box edge keep lens distortion (applied per vertex) smooth along the faces.
constexpr int kSegments = 64;
constexpr int kBoxSubdiv = 8;
constexpr int kSphereRings = 32;
// Near plane of the projector, mm: anything closer is behind or inside the lens.
constexpr double kNearMm = 50.0;
// Orthographic depth range, mm: a tabletop is 0.3-3 m away.
constexpr double kFarMm = 20000.0;

using Vec3 = Eigen::Vector3f;
using Tri = std::array<Vec3, 3>;

void addQuad(std::vector<Tri> &tris, const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &d) {
    tris.push_back({a, b, c});
    tris.push_back({a, c, d});
}

// A box face from corner o spanned by u and v, subdivided.
void addFace(std::vector<Tri> &tris, const Vec3 &o, const Vec3 &u, const Vec3 &v) {
    for (int i = 0; i < kBoxSubdiv; ++i) {
        for (int j = 0; j < kBoxSubdiv; ++j) {
            const float a = float(i) / kBoxSubdiv, b = float(i + 1) / kBoxSubdiv;
            const float c = float(j) / kBoxSubdiv, d = float(j + 1) / kBoxSubdiv;
            addQuad(tris, o + a * u + c * v, o + b * u + c * v, o + b * u + d * v,
                    o + a * u + d * v);
        }
    }
}

std::vector<Tri> meshOf(const DetectedObject &o, const MeshLibrary *meshes) {
    std::vector<Tri> tris;
    const Eigen::Matrix3f r = o.orientation.normalized().toRotationMatrix();
    if (o.shape == ObjectShape::Model && meshes) {
        const auto it = meshes->find(o.className);
        if (it != meshes->end() && it->second) {
            // The classifier's pose: model frame -> camera frame, anchored at the centre of
            // the model's box (DetectedObject::position).
            const ObjectMesh &m = *it->second;
            std::vector<Vec3> placed;
            placed.reserve(m.vertices.size());
            for (const Vec3 &v : m.vertices)
                placed.push_back(r * (v - m.boxCentre) + o.position);
            tris.reserve(m.triangles.size());
            for (const auto &t : m.triangles)
                tris.push_back({placed[size_t(t[0])], placed[size_t(t[1])], placed[size_t(t[2])]});
            return tris;
        }
    }
    const Vec3 ex = r.col(0), ey = r.col(1), ez = r.col(2);
    const Vec3 &c = o.position;
    switch (o.shape) {
    case ObjectShape::Sphere: {
        const float rad = o.radius > 0 ? o.radius : o.size.x() / 2;
        auto at = [&](int ring, int seg) {
            const double th = CV_PI * ring / kSphereRings, ph = 2 * CV_PI * seg / kSegments;
            return Vec3(c + rad * Vec3(float(std::sin(th) * std::cos(ph)),
                                       float(std::sin(th) * std::sin(ph)), float(std::cos(th))));
        };
        for (int i = 0; i < kSphereRings; ++i)
            for (int j = 0; j < kSegments; ++j)
                addQuad(tris, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        break;
    }
    case ObjectShape::Cylinder: {
        const float rad = o.radius > 0 ? o.radius : o.size.x() / 2;
        const Vec3 axis = o.axis.norm() > 0 ? Vec3(o.axis.normalized()) : ez;
        // Any two directions across the axis.
        const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
        const Vec3 bottom = c - axis * (o.size.z() / 2), top = c + axis * (o.size.z() / 2);
        for (int j = 0; j < kSegments; ++j) {
            const double a0 = 2 * CV_PI * j / kSegments, a1 = 2 * CV_PI * (j + 1) / kSegments;
            const Vec3 d0 = rad * (float(std::cos(a0)) * u + float(std::sin(a0)) * v);
            const Vec3 d1 = rad * (float(std::cos(a1)) * u + float(std::sin(a1)) * v);
            addQuad(tris, bottom + d0, bottom + d1, top + d1, top + d0);
            tris.push_back({top, top + d0, top + d1});
            tris.push_back({bottom, bottom + d1, bottom + d0});
        }
        break;
    }
    default: { // Box, and Model without a mesh: its box
        const Vec3 hx = ex * (o.size.x() / 2), hy = ey * (o.size.y() / 2),
                   hz = ez * (o.size.z() / 2);
        const Vec3 o0 = c - hx - hy - hz;
        const Vec3 X = 2 * hx, Y = 2 * hy, Z = 2 * hz;
        addFace(tris, o0, X, Y);
        addFace(tris, o0 + Z, X, Y);
        addFace(tris, o0, X, Z);
        addFace(tris, o0 + Y, X, Z);
        addFace(tris, o0, Y, Z);
        addFace(tris, o0 + X, Y, Z);
        break;
    }
    }
    return tris;
}

// FBO entry points (GL 3.0 / ARB_framebuffer_object), fetched through GLFW so that the code
// does not depend on which of them libGL exports directly.
struct FboApi {
    PFNGLGENFRAMEBUFFERSPROC genFramebuffers = nullptr;
    PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
    PFNGLGENRENDERBUFFERSPROC genRenderbuffers = nullptr;
    PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = nullptr;
    PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage = nullptr;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer = nullptr;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus = nullptr;
    PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers = nullptr;
    PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers = nullptr;
    bool load() {
        genFramebuffers = (PFNGLGENFRAMEBUFFERSPROC)glfwGetProcAddress("glGenFramebuffers");
        bindFramebuffer = (PFNGLBINDFRAMEBUFFERPROC)glfwGetProcAddress("glBindFramebuffer");
        genRenderbuffers = (PFNGLGENRENDERBUFFERSPROC)glfwGetProcAddress("glGenRenderbuffers");
        bindRenderbuffer = (PFNGLBINDRENDERBUFFERPROC)glfwGetProcAddress("glBindRenderbuffer");
        renderbufferStorage =
            (PFNGLRENDERBUFFERSTORAGEPROC)glfwGetProcAddress("glRenderbufferStorage");
        framebufferRenderbuffer =
            (PFNGLFRAMEBUFFERRENDERBUFFERPROC)glfwGetProcAddress("glFramebufferRenderbuffer");
        checkFramebufferStatus =
            (PFNGLCHECKFRAMEBUFFERSTATUSPROC)glfwGetProcAddress("glCheckFramebufferStatus");
        deleteFramebuffers =
            (PFNGLDELETEFRAMEBUFFERSPROC)glfwGetProcAddress("glDeleteFramebuffers");
        deleteRenderbuffers =
            (PFNGLDELETERENDERBUFFERSPROC)glfwGetProcAddress("glDeleteRenderbuffers");
        return genFramebuffers && bindFramebuffer && genRenderbuffers && bindRenderbuffer &&
               renderbufferStorage && framebufferRenderbuffer && checkFramebufferStatus &&
               deleteFramebuffers && deleteRenderbuffers;
    }
};

// GLFW is process-global (one glfwInit / glfwTerminate): one projector window at a time.
std::mutex g_glfwMutex;

} // namespace

bool loadObjectMesh(const std::string &objPath, double scale, const std::string &modelCloud,
                    ObjectMesh *mesh, std::string *error) {
    auto fail = [&](const std::string &what) {
        if (error)
            *error = what;
        return false;
    };
    std::ifstream in(objPath);
    if (!in)
        return fail(objPath + ": no such file");
    ObjectMesh m;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.rfind("v ", 0) == 0) {
            std::istringstream s(line.substr(2));
            double x = 0, y = 0, z = 0;
            if (!(s >> x >> y >> z))
                return fail(objPath + ":" + std::to_string(lineNo) + ":1: bad vertex");
            m.vertices.emplace_back(float(x * scale), float(y * scale), float(z * scale));
        } else if (line.rfind("f ", 0) == 0) {
            std::istringstream s(line.substr(2));
            std::vector<int> idx;
            std::string tok;
            while (s >> tok) {
                // "v", "v/vt", "v//vn" or "v/vt/vn"; negative indices count from the end.
                const int v = std::atoi(tok.c_str());
                const int n = static_cast<int>(m.vertices.size());
                const int i = v > 0 ? v - 1 : n + v;
                if (v == 0 || i < 0 || i >= n)
                    return fail(objPath + ":" + std::to_string(lineNo) + ":" +
                                std::to_string(line.find(tok) + 1) + ": vertex index '" + tok +
                                "' out of range");
                idx.push_back(i);
            }
            if (idx.size() < 3)
                return fail(objPath + ":" + std::to_string(lineNo) +
                            ":1: face with fewer than 3 "
                            "vertices");
            for (size_t k = 1; k + 1 < idx.size(); ++k)
                m.triangles.push_back({idx[0], idx[k], idx[k + 1]});
        }
    }
    if (m.triangles.empty())
        return fail(objPath + ": no faces");
    auto boxCentre = [](const std::vector<Vec3> &pts) {
        Vec3 lo = pts.front(), hi = pts.front();
        for (const Vec3 &p : pts) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        return Vec3(0.5F * (lo + hi));
    };
    m.boxCentre = boxCentre(m.vertices);
    if (!modelCloud.empty()) {
        // The classifier reports the centre of its model cloud's box: anchor the mesh there.
        std::string why;
        const std::optional<ObjectModel> model = loadObjectModel(modelCloud, &why);
        if (!model)
            return fail(why);
        m.boxCentre = boxCentre(model->points);
    }
    *mesh = std::move(m);
    return true;
}

bool loadMeshList(const std::string &listPath, const std::string &modelFolder, MeshLibrary *meshes,
                  std::vector<std::string> *warnings, std::string *error) {
    namespace fs = std::filesystem;
    std::ifstream in(listPath);
    if (!in) {
        if (error)
            *error = listPath + ": no such file";
        return false;
    }
    MeshLibrary out;
    const fs::path base = fs::path(listPath).parent_path();
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const size_t start = line.find_first_not_of(" \t");
        if (start == std::string::npos || line[start] == '#')
            continue;
        std::istringstream s(line);
        std::string name, file;
        double scale = 1.0;
        if (!(s >> name >> file)) {
            if (error)
                *error = listPath + ":" + std::to_string(lineNo) + ":" + std::to_string(start + 1) +
                         ": expected \"name mesh.obj [scale]\"";
            return false;
        }
        if (!(s >> scale)) {
            scale = 1.0;
        } else if (scale <= 0) {
            if (error)
                *error = listPath + ":" + std::to_string(lineNo) + ":" +
                         std::to_string(line.rfind(' ') + 2) + ": scale must be > 0";
            return false;
        }
        const fs::path mesh = fs::path(file).is_absolute() ? fs::path(file) : base / file;
        std::string cloud;
        for (const char *ext : {".pcd", ".obj"}) {
            const fs::path c = fs::path(modelFolder) / (name + ext);
            if (!modelFolder.empty() && fs::exists(c)) {
                cloud = c.string();
                break;
            }
        }
        auto m = std::make_shared<ObjectMesh>();
        std::string why;
        if (!loadObjectMesh(mesh.string(), scale, cloud, m.get(), &why)) {
            if (warnings)
                warnings->push_back(why + " (model '" + name + "' drawn as its box)");
            continue;
        }
        if (cloud.empty() && warnings)
            warnings->push_back("no model cloud for '" + name + "' in '" + modelFolder +
                                "': mesh anchored at its own box");
        out[name] = std::move(m);
    }
    *meshes = std::move(out);
    return true;
}

std::vector<ProjectedTriangle> projectObject(const DetectedObject &object,
                                             const ProcamCalibration &calibration,
                                             const MeshLibrary *meshes) {
    const std::vector<Tri> tris = meshOf(object, meshes);
    std::vector<cv::Point3f> pts;
    pts.reserve(tris.size() * 3);
    for (const Tri &t : tris)
        for (const Vec3 &v : t) // camera frame m -> projector frame mm (thesis 4.1.3)
            pts.push_back(cv::Point3f(calibration.toProjector(
                {double(v.x()) * 1000.0, double(v.y()) * 1000.0, double(v.z()) * 1000.0})));
    std::vector<ProjectedTriangle> out;
    const std::vector<cv::Point2f> px = calibration.projector.project(pts);
    for (size_t i = 0; i + 2 < pts.size(); i += 3) {
        if (double(pts[i].z) < kNearMm || double(pts[i + 1].z) < kNearMm ||
            double(pts[i + 2].z) < kNearMm)
            continue;
        ProjectedTriangle t;
        for (size_t k = 0; k < 3; ++k)
            t.vertex[k] = {px[i + k].x, px[i + k].y, pts[i + k].z};
        out.push_back(t);
    }
    return out;
}

ProjectorRenderer::ProjectorRenderer(ProcamCalibration calibration, HighlightStyle style,
                                     MeshLibrary meshes)
    : m_calibration(std::move(calibration))
    , m_style(style)
    , m_meshes(std::move(meshes)) {}

void ProjectorRenderer::render(const ProjectorScene &scene, double seconds,
                               cv::Size viewport) const {
    const cv::Size proj = m_calibration.projector.size;
    glViewport(0, 0, viewport.width, viewport.height);
    glClearColor(0, 0, 0, 1); // black: the projector adds no light outside the objects
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // Pixel centres: projector pixel (u, v) covers [u - 0.5, u + 0.5] (OpenCV convention),
    // image row 0 at the top. Depth in mm along the projector axis (eye z = -depth).
    glOrtho(-0.5, proj.width - 0.5, proj.height - 0.5, -0.5, 0.0, kFarMm);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (const DetectedObject &o : scene.objects) {
        const bool current = o.id == scene.currentId;
        const auto &rgb = current ? m_style.currentColour : m_style.otherColour;
        double gain = 1.0;
        if (current && m_style.animate) {
            const double s = 0.5 + 0.5 * std::cos(2 * CV_PI * m_style.pulseHz * seconds);
            gain = m_style.pulseFloor + (1.0 - m_style.pulseFloor) * s;
        }
        glColor3d(rgb[0] / 255.0 * gain, rgb[1] / 255.0 * gain, rgb[2] / 255.0 * gain);
        const std::vector<ProjectedTriangle> tris = projectObject(o, m_calibration, &m_meshes);
        std::vector<float> xyz;
        xyz.reserve(tris.size() * 9);
        for (const ProjectedTriangle &t : tris)
            for (const cv::Point3f &v : t.vertex) {
                xyz.push_back(v.x);
                xyz.push_back(v.y);
                xyz.push_back(-v.z);
            }
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, xyz.data());
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xyz.size() / 3));
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    glFlush();
}

ProjectorWindow::ProjectorWindow(ProcamCalibration calibration, Options options)
    : m_calibration(std::move(calibration))
    , m_options(options) {}

ProjectorWindow::~ProjectorWindow() {
    stop();
}

bool ProjectorWindow::start(std::string *error) {
    if (m_thread.joinable())
        return true;
    m_thread = std::thread([this] { run(); });
    std::unique_lock lock(m_mutex);
    m_started.wait(lock, [this] { return m_ready || !m_error.empty(); });
    if (!m_error.empty()) {
        if (error)
            *error = m_error;
        lock.unlock();
        m_thread.join();
        return false;
    }
    return true;
}

void ProjectorWindow::stop() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
}

void ProjectorWindow::setScene(ProjectorScene scene) {
    {
        std::lock_guard lock(m_mutex);
        m_scene = std::move(scene);
        ++m_sceneSerial;
    }
    m_wake.notify_all();
}

bool ProjectorWindow::waitForFrame(int timeoutMs) {
    std::unique_lock lock(m_mutex);
    return m_drawn.wait_for(lock, std::chrono::milliseconds(timeoutMs),
                            [this] { return m_drawnSerial == m_sceneSerial && m_frames > 0; });
}

cv::Mat ProjectorWindow::lastFrame() const {
    std::lock_guard lock(m_mutex);
    return m_lastFrame.clone();
}

std::string ProjectorWindow::description() const {
    std::lock_guard lock(m_mutex);
    return m_description;
}

void ProjectorWindow::run() {
    std::lock_guard glfwLock(g_glfwMutex);
    auto fail = [this](const std::string &why) {
        std::lock_guard lock(m_mutex);
        m_error = why;
        m_started.notify_all();
    };
    // GLFW wants its calls on one thread; all of them are on this one (X11 allows a thread
    // other than the process's main thread, which Qt owns).
    if (!glfwInit()) {
        const char *text = nullptr;
        glfwGetError(&text);
        fail(std::string("no display for the projector window: ") + (text ? text : "glfwInit"));
        return;
    }
    const cv::Size proj = m_calibration.projector.size;
    GLFWmonitor *monitor = nullptr;
    std::string where;
    if (m_options.visible) {
        int count = 0;
        GLFWmonitor **monitors = glfwGetMonitors(&count);
        if (m_options.monitor < 0 || m_options.monitor >= count) {
            glfwTerminate();
            fail("projector monitor " + std::to_string(m_options.monitor) + " not connected (" +
                 std::to_string(count) + " monitor(s))");
            return;
        }
        monitor = monitors[m_options.monitor];
        const GLFWvidmode *mode = glfwGetVideoMode(monitor);
        const char *name = glfwGetMonitorName(monitor);
        where = "monitor " + std::to_string(m_options.monitor) + " '" + (name ? name : "?") + "' " +
                std::to_string(mode->width) + "x" + std::to_string(mode->height) + " fullscreen";
        glfwWindowHint(GLFW_RED_BITS, mode->redBits);
        glfwWindowHint(GLFW_GREEN_BITS, mode->greenBits);
        glfwWindowHint(GLFW_BLUE_BITS, mode->blueBits);
        glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
        glfwWindowHint(GLFW_AUTO_ICONIFY, GLFW_FALSE); // stay up when the patient's UI has focus
        glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
    } else {
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        where = "offscreen " + std::to_string(proj.width) + "x" + std::to_string(proj.height);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    GLFWwindow *window = glfwCreateWindow(monitor ? glfwGetVideoMode(monitor)->width : proj.width,
                                          monitor ? glfwGetVideoMode(monitor)->height : proj.height,
                                          "Quadrobot projector", monitor, nullptr);
    if (!window) {
        const char *text = nullptr;
        glfwGetError(&text);
        glfwTerminate();
        fail(std::string("cannot open the projector window: ") + (text ? text : "?"));
        return;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    FboApi fbo;
    GLuint fb = 0, colour = 0, depth = 0;
    const bool offscreen = !m_options.visible;
    if (offscreen) {
        if (!fbo.load()) {
            glfwDestroyWindow(window);
            glfwTerminate();
            fail("OpenGL has no framebuffer objects");
            return;
        }
        fbo.genFramebuffers(1, &fb);
        fbo.bindFramebuffer(GL_FRAMEBUFFER, fb);
        fbo.genRenderbuffers(1, &colour);
        fbo.bindRenderbuffer(GL_RENDERBUFFER, colour);
        fbo.renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, proj.width, proj.height);
        fbo.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        fbo.genRenderbuffers(1, &depth);
        fbo.bindRenderbuffer(GL_RENDERBUFFER, depth);
        fbo.renderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, proj.width, proj.height);
        fbo.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        if (fbo.checkFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            glfwDestroyWindow(window);
            glfwTerminate();
            fail("offscreen framebuffer incomplete");
            return;
        }
    }
    {
        std::lock_guard lock(m_mutex);
        m_description = where;
        m_ready = true;
    }
    m_started.notify_all();

    const ProjectorRenderer renderer(m_calibration, m_options.style, m_options.meshes);
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
        ProjectorScene scene;
        unsigned serial = 0;
        {
            std::unique_lock lock(m_mutex);
            const bool animating = m_options.style.animate && m_scene.currentId >= 0;
            // Idle until a new scene; while a highlight pulses, redraw at ~60 Hz.
            m_wake.wait_for(lock, std::chrono::milliseconds(animating ? 16 : 200),
                            [&] { return m_stop || m_sceneSerial != m_drawnSerial; });
            if (m_stop)
                break;
            scene = m_scene;
            serial = m_sceneSerial;
        }
        int w = proj.width, h = proj.height;
        if (!offscreen)
            glfwGetFramebufferSize(window, &w, &h);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        renderer.render(scene, seconds, {w, h});
        cv::Mat frame;
        if (m_options.keepLastFrame) {
            cv::Mat rgb(h, w, CV_8UC3);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, w, h, GL_BGR, GL_UNSIGNED_BYTE, rgb.data);
            cv::flip(rgb, frame, 0); // GL rows run bottom-up
        }
        if (!offscreen)
            glfwSwapBuffers(window);
        glfwPollEvents();
        {
            std::lock_guard lock(m_mutex);
            if (!frame.empty())
                m_lastFrame = frame;
            m_drawnSerial = serial;
            ++m_frames;
        }
        m_drawn.notify_all();
    }
    if (offscreen) {
        fbo.deleteRenderbuffers(1, &colour);
        fbo.deleteRenderbuffers(1, &depth);
        fbo.deleteFramebuffers(1, &fb);
    }
    glfwDestroyWindow(window);
    glfwTerminate();
}

} // namespace quadrobot::vision
