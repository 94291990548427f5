// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "faceframe.h"
#include "facemeasures.h"
#include "gesturedetector.h"
#include "headpointer.h"
#include "headpose.h"

#include <QPointF>
#include <QRectF>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::facegesture {

/// Why the face cannot be used for commands right now.
enum class FaceProblem {
    None,
    NoFace,     ///< nobody in the picture (or the face is covered)
    ManyFaces,  ///< a second face about as close as the patient's
    TurnedAway, ///< the head is turned beyond FaceParams::maxTurnDeg
    TooDark,    ///< the face is too dark to measure
};

/// What a patient or caregiver reads about the problem (translated): "I can't see your face".
QString problemMessage(FaceProblem problem);

/// Every setting of the gesture logic and the head pointer (the plugin's parameters but the
/// camera and recording ones; faceparams.h reads them).
struct EngineParams {
    std::array<GestureRule, kGestureCount> rules = defaultRules();
    /// eyesClosed needs both eyes closed (true), or either of them (false: for someone who
    /// can close only one eye, e.g. after a facial palsy).
    bool bothEyes = true;
    bool mirrored = false; ///< the camera picture is a mirror image
    bool pointer = true;   ///< drive the pointer with the head
    HeadPointer::Params pointerParams;
    /// A gesture counts as on its way — and the pointer waits — once its value passes this
    /// fraction of its threshold.
    double freezeFraction = 0.5;
    /// Health gating (no commands meanwhile).
    double maxTurnDeg = 35;  ///< beyond: "turned away" (the landmarks degrade past ~40°)
    double minBrightness = 35; ///< grey level of the face below which it is "too dark"
    /// A second face at least this large (area, relative to the patient's) blocks commands:
    /// someone leaning in next to the patient. Faces in the background (a caregiver behind,
    /// a poster) are smaller and ignored.
    double otherFaceSize = 0.4;
    /// No command from any gesture within this time of the previous command: a yawn that
    /// opens the mouth and closes the eyes gives one command, not two.
    int commandGapMs = 500;

    static std::array<GestureRule, kGestureCount> defaultRules();
};

/// One frame's result for the handler and the set-up screen.
struct EngineOutput {
    struct Command {
        Gesture gesture;
        Action action;
        double value; ///< the gesture's value when it fired
    };
    std::vector<Command> commands;   ///< at most one per frame
    std::optional<QPointF> pointer;  ///< new pointer position (window px), when it moved
    FaceProblem problem = FaceProblem::NoFace;
    bool warmedUp = false; ///< the person's baselines are known (gestures can fire)
};

/// The gesture logic and the head pointer on the measured frames, free of cameras, threads and
/// clocks (time comes from the frames), so the plugin, a replayed recording and face_eval run
/// exactly the same code. Per frame: the landmarks become measures (measureFace), the measures
/// become one value per gesture relative to the person's own resting face (running
/// baselines), each value goes through its GestureDetector, and the nose
/// drives the HeadPointer while no gesture is on its way.
class GestureEngine {
public:
    explicit GestureEngine(EngineParams params = {});

    void setParams(const EngineParams &params);
    const EngineParams &params() const { return m_params; }
    void setWindow(const QRectF &window) { m_pointer.setWindow(window); }

    EngineOutput process(const FaceFrame &frame);

    /// The next frame's head position becomes the middle of the window.
    void recentre() { m_pointer.recentre(); }
    /// While off, the resting-face baselines stay as they are (a calibration asks the person
    /// to hold gestures that must not become their "rest").
    void setLearning(bool on) { m_learning = on; }
    /// The gesture values of the last frame (all gestures, enabled or not).
    const std::array<double, kGestureCount> &values() const { return m_values; }
    HeadPointer &pointer() { return m_pointer; }
    const HeadPointer &pointer() const { return m_pointer; }

    /// Live values for the set-up screen (last frame).
    double value(Gesture g) const { return m_values[static_cast<std::size_t>(g)]; }
    const GestureDetector &detector(Gesture g) const {
        return m_detectors[static_cast<std::size_t>(g)];
    }
    const FaceMeasures &measures() const { return m_measures; }
    /// How open each eye is relative to its own open level (1 = as usual, 0 = closed),
    /// the person's left and right.
    double opennessLeft() const { return m_openLeft; }
    double opennessRight() const { return m_openRight; }

    /// Frames of baseline (~0.5 s at 30 frames/s) before any gesture may fire.
    static constexpr int kWarmupFrames = 15;
    /// Baseline window: 8 s at 30 frames/s — long against a gesture (a held closure of 2-3 s
    /// does not become the new "open"), short enough to follow a change of lighting or posture.
    static constexpr int kBaselineFrames = 240;
    /// Winks count only while the head is turned less than this from its neutral (degrees).
    static constexpr double kWinkMaxTurnDeg = 8;
    /// Eye gestures (closure, winks) count only while the head's roll (tilt to a shoulder) is
    /// within this of its neutral (degrees): the eye landmarks of a tilted head read the eyes
    /// as partly closed (the development clip ef_headshake: 0.24 of the open eye "lost" at 19°
    /// of roll, eyes open), while no labelled closure in the development clips was made with
    /// more than 9° of roll.
    static constexpr double kEyeMaxRollDeg = 15;
    /// After this long without a usable face the baselines are learnt again.
    static constexpr int kForgetFaceMs = 3000;

private:
    FaceProblem problemOf(const FaceFrame &frame, const FaceMeasures &m) const;
    void computeValues(const FaceMeasures &m);
    void updateBaselines(const FaceMeasures &m);
    bool familyBusy(std::initializer_list<Gesture> gestures) const;

    EngineParams m_params;
    std::array<GestureDetector, kGestureCount> m_detectors;
    std::array<double, kGestureCount> m_values{};
    std::array<std::array<double, 3>, kGestureCount> m_history{}; ///< raw values, oldest first
    int m_historyFrames = 0;
    HeadPointer m_pointer;
    HeadPoseEstimator m_pose;
    FaceMeasures m_measures;
    // the person's resting face (image sides)
    RunningPercentile m_earOpen[2];
    RunningPercentile m_bandOpen[2];
    RunningPercentile m_mouthRest;
    RunningPercentile m_browRest;
    RunningPercentile m_yawRest;
    RunningPercentile m_pitchRest;
    RunningPercentile m_rollRest;
    double m_openLeft = 1;
    double m_openRight = 1;
    int m_goodFrames = 0;
    bool m_learning = true;
    std::optional<std::int64_t> m_lastCommand;
    std::optional<std::int64_t> m_lastGoodMs;
};

} // namespace quadrobot::facegesture
