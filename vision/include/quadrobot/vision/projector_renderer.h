// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Projection-mapped object highlights (thesis 4.1.3): the detected objects' fitted shapes,
// moved into the projector's optical frame with R_cp / T_cp and imaged with the projector's
// intrinsics (and distortion) as the virtual camera, drawn in a GLFW fullscreen OpenGL window
// on the projector's monitor from a render thread of their own.
// Units: objects in metres in the camera frame (as TabletopDetector reports them); the
// calibration in millimetres; images in projector pixels.

#include "quadrobot/vision/procam_calibration.h"
#include "quadrobot/vision/tabletop_detector.h"

#include <opencv2/core.hpp>

#include <array>
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace quadrobot::vision {

/// What the projector shows: objects (camera frame, m) and which one is current.
struct ProjectorScene {
    std::vector<DetectedObject> objects; ///< DetectedObject::id identifies each
    int currentId = -1;                  ///< highlighted object; -1: none
};

/// How the highlights look.
struct HighlightStyle {
    /// The other objects: one uniform calm blue each (thesis 4.1.3: uniform colour material).
    std::array<std::uint8_t, 3> otherColour{0, 90, 255};
    /// The current object: saturated yellow, the most visible colour on a lit table.
    std::array<std::uint8_t, 3> currentColour{255, 220, 0};
    /// Thesis 5.3.2: users asked for animation. The current object pulses between full and
    /// `pulseFloor` of its colour at `pulseHz`.
    bool animate = true;
    double pulseHz = 1.0;     ///< one breath per second: noticeable, not flickering
    double pulseFloor = 0.45; ///< still clearly lit at the dimmest point
};

/// One triangle in projector pixels (u, v) with its depth (mm along the projector's axis).
struct ProjectedTriangle {
    std::array<cv::Point3f, 3> vertex; ///< x = u px, y = v px, z = depth mm
};

/// A classified object's CAD mesh (thesis 4.1.3 draws "the detected objects' meshes"), in the
/// frame of the model cloud the classifier matched (config/models/*.pcd are sampled from these
/// meshes in their own coordinates), metres.
struct ObjectMesh {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<int, 3>> triangles;
    /// Model-frame centre of the box that DetectedObject::position reports: the box of the
    /// model cloud's points (what the classifier measures), else the mesh's own box.
    Eigen::Vector3f boxCentre{0, 0, 0};
};

/// Reads a Wavefront OBJ (v and f lines, polygons fan-triangulated) scaled by \a scale to
/// metres (MuJoCo's mug is in cm: 0.01). \a modelCloud: the classifier's model (.pcd or
/// .obj) whose box centre anchors the pose; empty: the mesh's box. Errors name file:line:column.
bool loadObjectMesh(const std::string &objPath, double scale, const std::string &modelCloud,
                    ObjectMesh *mesh, std::string *error);

/// Meshes by model name (DetectedObject::className of ObjectShape::Model objects).
using MeshLibrary = std::map<std::string, std::shared_ptr<const ObjectMesh>>;

/// Reads a mesh list (config/models/meshes.txt): one "name mesh.obj [scale]" per line, '#'
/// comments, paths relative to the list's folder. Each mesh is anchored at the box of
/// \a modelFolder/name.pcd (the classifier's model) when that file exists. A mesh file that is
/// missing or broken costs that model only (drawn as its box; reason in \a warnings); a
/// malformed line refuses the list with file:line:column in \a error.
bool loadMeshList(const std::string &listPath, const std::string &modelFolder,
                  MeshLibrary *meshes, std::vector<std::string> *warnings, std::string *error);

/// Tessellates \a object's fitted shape (box, cylinder with caps, sphere) in the camera frame
/// and projects every vertex through \a calibration's projector model (eq. 4.5 with the
/// projector's K and D after X_p = R_cp X_c + T_cp). Triangles behind the projector are
/// dropped. Fine enough that chords stay within 0.2 px of the true outline at 1 m.
/// A classified object (ObjectShape::Model) with a mesh in \a meshes is drawn as that mesh,
/// posed by its orientation and position (vertex -> R (v - boxCentre) + position); without a
/// mesh, as its box.
std::vector<ProjectedTriangle> projectObject(const DetectedObject &object,
                                             const ProcamCalibration &calibration,
                                             const MeshLibrary *meshes = nullptr);

/// Draws a scene with the current OpenGL context (legacy 2.1 pipeline: Mesa and any GPU).
/// Stateless apart from the GL objects it owns; must be used on the context's thread.
class ProjectorRenderer {
public:
    explicit ProjectorRenderer(ProcamCalibration calibration, HighlightStyle style = {},
                               MeshLibrary meshes = {});
    /// Clears to black and draws \a scene at time \a seconds (animation phase) into the bound
    /// framebuffer of \a viewport pixels (projector pixels are stretched onto it).
    void render(const ProjectorScene &scene, double seconds, cv::Size viewport) const;
    const ProcamCalibration &calibration() const { return m_calibration; }

private:
    ProcamCalibration m_calibration;
    HighlightStyle m_style;
    MeshLibrary m_meshes;
};

/// The projector window: a GLFW window, fullscreen on monitor `monitor` when it exists, on
/// its own thread so that setScene() never blocks the caller (the GUI thread); it redraws on
/// every new scene and, while an animated highlight is shown, at the monitor rate.
class ProjectorWindow {
public:
    struct Options {
        int monitor = 1; ///< GLFW monitor index of the projector (0 = primary display)
        /// false: a hidden window rendering into an offscreen framebuffer (tests, no
        /// projector); lastFrame() then returns what would have been shown.
        bool visible = true;
        bool keepLastFrame = false; ///< read every frame back for lastFrame() (tests)
        HighlightStyle style;
        MeshLibrary meshes; ///< CAD meshes of the classifier's models, by name
    };

    ProjectorWindow(ProcamCalibration calibration, Options options);
    ~ProjectorWindow();
    ProjectorWindow(const ProjectorWindow &) = delete;
    ProjectorWindow &operator=(const ProjectorWindow &) = delete;

    /// Starts the render thread and waits until the window exists (or failed). False with
    /// \a error when there is no display, no OpenGL, or the monitor is missing.
    bool start(std::string *error);
    void stop();
    /// Hands a new scene to the render thread; returns at once.
    void setScene(ProjectorScene scene);
    /// Frames drawn so far.
    int framesDrawn() const { return m_frames.load(); }
    /// Waits up to \a timeoutMs for a frame drawn from the latest scene; true if there is one.
    bool waitForFrame(int timeoutMs);
    /// The last drawn frame, BGR CV_8UC3 of the projector size (keepLastFrame only).
    cv::Mat lastFrame() const;
    /// Where the window went, e.g. "monitor 1 'HDMI-1' 1024x768 fullscreen".
    std::string description() const;

private:
    void run();

    ProcamCalibration m_calibration;
    Options m_options;
    std::thread m_thread;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_started;
    std::condition_variable m_drawn;
    ProjectorScene m_scene;
    unsigned m_sceneSerial = 0;
    unsigned m_drawnSerial = 0;
    bool m_stop = false;
    bool m_ready = false;
    std::string m_error;
    std::string m_description;
    cv::Mat m_lastFrame;
    std::atomic<int> m_frames{0};
};

} // namespace quadrobot::vision
