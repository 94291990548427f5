// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "facemeasures.h"

#include <QPointF>
#include <QRectF>

#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::facegesture {

/// The One Euro filter (Casiez, Roussel & Vogel, CHI 2012): a low-pass whose cut-off rises
/// with the speed of the signal — steady at rest, little lag when moving. Times in ms.
/// \a speedFloor (units per second): only the speed above it opens the filter, so that the
/// apparent speed of frame-to-frame landmark noise does not (the plain filter is floor 0).
class OneEuroFilter {
public:
    OneEuroFilter(double minCutoffHz, double beta, double derivativeCutoffHz = 1.0,
                  double speedFloor = 0);
    double filter(double value, std::int64_t timeMs);
    void reset() { m_started = false; }
    void setSpeedFloor(double speedFloor) { m_speedFloor = speedFloor < 0 ? 0 : speedFloor; }

private:
    double m_minCutoff;
    double m_beta;
    double m_dCutoff;
    double m_speedFloor;
    bool m_started = false;
    double m_value = 0;
    double m_derivative = 0;
    std::int64_t m_time = 0;
};

/// What moves the pointer (parameter pointerSource).
enum class PointerSource {
    /// The mean of the nose points' image position, against its neutral, in eye distances:
    /// turning and leaning both move it.
    Nose,
    /// The head's rotation from cv::solvePnP (FaceMeasures::facingX/Y, HeadPoseEstimator):
    /// turning moves it, leaning sideways does not; the direction's change is scaled by
    /// kPoseDepth into "eye distances of nose travel", so the ranges mean the same.
    Pose,
};

/// The pose source's turn in nose-travel units: a head turns about the neck, well behind the
/// face, so the nose points (the nose source) travel about this many eye distances times
/// sin(turn) — fitted on face_eval's development clips with head turns (least squares of the
/// nose's travel on the pose's facing: clm_cap12_edit 2.4, lp_d9 2.6, ef_headshake 3.4).
/// With it pointerRangeX/Y cross the window with the same turn whichever the source.
inline constexpr double kPoseDepth = 2.5;

/// Turns the head's position into a pointer on the screen (absolute, like Camera Mouse: the
/// head at its neutral position puts the pointer in the middle of the window; moving the nose
/// by `range` eye distances crosses the window). The nose's displacement from the neutral is
/// mapped to window pixels, smoothed with a One Euro filter and held inside a dead zone, so
/// the pointer stands still while the head does (target ≤ 2 px RMS at rest on 1920×1080).
class HeadPointer {
public:
    struct Params {
        /// Nose travel, in eye distances, that crosses the window edge to edge. 0.5 eye
        /// distances is about ±15° of head turn from the middle (kNoseDepth), a comfortable
        /// range for someone sitting in front of a screen; smaller is faster.
        double rangeX = 0.5;
        /// Vertical range: nodding is stiffer than turning, and a 16:9 screen is lower.
        double rangeY = 0.3;
        /// One Euro filter (screen px). The landmark noise of a still face is large on the
        /// screen (1 px of nose is 30-60 px at these ranges), and its apparent speed (1-2
        /// thousand px/s) used to open the filter at rest; with `speedFloorPx` only a faster,
        /// real movement opens it, so the cut-off at rest can be low (0.15 Hz) and a deliberate
        /// move still gets through with about 120 ms of lag. The dead zone then holds the
        /// pointer still. Chosen on face_eval's development clips and the still photos (dev
        /// clips 10.1 -> 2.7 px RMS, photos 9.7 -> 1.8 px RMS, lag 94 -> 123 ms;
        /// docs/devices.md "Benchmark").
        double minCutoffHz = 0.15;
        double beta = 0.001;
        double speedFloorPx = 2000;
        /// The pointer moves only once the filtered target is this far from it (px): 24 px
        /// is about a seventh of the smallest key on the keyboard screens.
        double deadZonePx = 24;
        /// A face smaller than this in the picture (px between the eye centres; 0: off) gets a
        /// dead zone and a speed floor larger in proportion: the landmarks' noise is about the
        /// same number of image pixels whatever the face's size, so a small face (far away, a
        /// low-resolution camera) turns it into more screen pixels. Such a face points less
        /// finely but the pointer holds still.
        /// 80 px: chosen on face_eval's development clips at their size and at half of it
        /// (docs/devices.md "Pointer jitter at rest").
        double steadyEyesPx = 80;
        PointerSource source = PointerSource::Nose;
        /// The camera picture is a mirror image (a "selfie" camera, most video calls).
        bool mirrored = false;
    };

    explicit HeadPointer(Params params);

    void setParams(const Params &params);
    const Params &params() const { return m_params; }
    void setWindow(const QRectF &window);
    QRectF window() const { return m_window; }

    /// One frame with a face: the new pointer position, or nothing when it does not move
    /// (dead zone, frozen, paused). \a frozen: a gesture is on its way (the pointer waits).
    std::optional<QPointF> update(const FaceMeasures &m, std::int64_t timeMs, bool frozen);
    /// The head's position over the next few frames becomes the middle of the window.
    void recentre();
    /// The face was lost: the filters start afresh, the neutral and the pointer stay.
    void faceLost();
    bool paused() const { return m_paused; }
    void setPaused(bool paused) { m_paused = paused; }
    /// Where the pointer is (window pixels); the window's centre before the first frame.
    QPointF position() const { return m_output; }
    bool centred() const { return m_haveNeutral; }
    /// The last frame drove the pointer: its neutral was known and it was neither frozen nor
    /// paused (face_eval measures jitter at rest only on such frames).
    bool active() const { return m_active; }
    /// A frame the pointer did not see (the face is unusable): not active.
    void skipFrame() { m_active = false; }

private:
    Params m_params;
    QRectF m_window{0, 0, 1920, 1080};
    OneEuroFilter m_fx;
    OneEuroFilter m_fy;
    /// The neutral is the median nose position over kNeutralFrames frames after (re)centring:
    /// a single frame's landmark noise would offset the whole mapping by tens of pixels. The
    /// first kSettleFrames are skipped: right after a face is found the landmark search box
    /// is still settling, and the nose can read tens of pixels off for a few frames (a still
    /// photo in face_eval --photos: 50 px on frames 0-4, which pinned the pointer to an edge).
    static constexpr int kSettleFrames = 5;
    static constexpr int kNeutralFrames = 10;
    bool m_haveNeutral = false;
    int m_neutralCount = 0;
    std::vector<double> m_neutralXs;
    std::vector<double> m_neutralYs;
    double m_neutralX = 0; ///< source position (nose: image px; pose: facing) at the centre
    double m_neutralY = 0;
    QPointF m_output{960, 540};
    bool m_paused = false;
    bool m_active = false;
    double m_eyes = 0; ///< the face's eye distance (image px), slowly averaged
};

} // namespace quadrobot::facegesture
