// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <deque>
#include <optional>

namespace quadrobot::vision {

/// Camera settings an exposure controller asks for.
struct ExposureSettings {
    double shutter = 0.0; ///< exposure (shutter) time, seconds
    double gainDb = 0.0;  ///< sensor gain, dB (linear gain = 10^(dB/20))
};

/// What the camera can do; the controller never leaves these bounds.
struct ExposureLimits {
    double minShutter = 10e-6; ///< s; 10 µs, the Flea3's shortest practical exposure
    double maxShutter = 0.1;   ///< s; 100 ms, below the 150 ms frame period at 6.66 Hz
    double minGainDb = 0.0;    ///< dB
    double maxGainDb = 24.0;   ///< dB; the Flea3's analogue gain range (thesis 5.4.1, fig. 5.10)
};

/// Per-frame input of a controller: the measurement and the settings the frame was taken with
/// (libcamera-style metadata, so the controller never guesses what the sensor applied).
struct FrameStats {
    double timestamp = 0.0;   ///< capture time, seconds (any epoch, increasing)
    double hct = 0.0;         ///< histogram mass centre, eq. 4.6, grey levels
    double clippedHigh = 0.0; ///< fraction of measured pixels at 255
    double clippedLow = 0.0;  ///< fraction of measured pixels at 0
    ExposureSettings applied; ///< shutter and gain this frame was exposed with
};

double dbToLinear(double gainDb);
double linearToDb(double gain);

/// Exposure controller interface (libcamera AGC shape): no camera I/O, one call per frame.
class ExposureController {
public:
    virtual ~ExposureController() = default;
    /// Sets the limits and the settings the camera currently uses; resets all loop state.
    virtual void configure(const ExposureLimits &limits, const ExposureSettings &current) = 0;
    /// Consumes one frame's statistics, returns the settings for the next frame.
    virtual ExposureSettings process(const FrameStats &stats) = 0;
    /// H_target in grey levels (thesis eq. 4.7).
    virtual void setTarget(double hctTarget) = 0;
    virtual double target() const = 0;
};

/// Coefficients of one PID loop, continuous-time units so the loop is frame-rate independent.
struct PidGains {
    double kp = 0.0; ///< proportional, output units per error unit
    double ki = 0.0; ///< integral, output units per error unit per second
    double kd = 0.0; ///< derivative (on measurement), output units * s per measurement unit
};

/// How the shutter loop's coefficients are scheduled (thesis eq. 4.11).
enum class ShutterScheduling {
    /// Eq. 4.11 as printed: K_p^ss = K_gs / u_g with a constant K_gs.
    Gain,
    /// Eq. 4.11 with K_gs = (u_ss * u_g) / H_ct estimated every frame: the inverse slope of the
    /// linear H_ct(shutter) curve of figs. 5.8-5.10, which folds in scene luminance and
    /// aperture as well as gain, so one tuning holds across scene brightnesses.
    Slope,
};

/// The cascade controller of thesis fig. 4.13: outer shutter loop (eqs. 4.7-4.8), inner gain
/// loop (eqs. 4.9-4.10), gain scheduling (eq. 4.11).
class CascadeExposureController final : public ExposureController {
public:
    struct Params {
        /// H_target, grey levels. 128 is the thesis default (4.2.2); lens-cap runs use 66.7.
        double target = 128.0;
        /// Shutter loop on e_ss = H_ct - H_target, dimensionless after scheduling (the
        /// Slope schedule makes the loop gain exactly k_i T on the linear part of the H_ct
        /// curve). ki = 6.66 /s: k_i T = 1 at the thesis's 6.66 Hz, i.e. deadbeat, and a
        /// 0.15 s closed-loop time constant at higher frame rates. The discrete loop stays
        /// stable for k_i T < 2, so a slope estimate may be off by 2x before it oscillates.
        /// kp = 0 and kd = 0: the sensor is a static plant with one frame of delay, where a
        /// proportional kick and a derivative only pass sensor noise (which grows with gain,
        /// thesis fig. 4.12) to the shutter. Both are implemented and tested.
        PidGains shutter{0.0, 6.66, 0.0};
        ShutterScheduling scheduling = ShutterScheduling::Slope;
        /// K_gs for ShutterScheduling::Gain, seconds of shutter per grey level at unit gain.
        /// 2.5e-5 is tuned like the thesis's: fast in sunlight (the 4000 cd/m² scene's
        /// inverse slope at 0 dB is 1.9e-5 s/level, loop gain 1.3, a small overshoot as in
        /// fig. 5.11); the 250 cd/m² scene's slope is 16x lower, so there it is 16x too slow.
        double kgs = 2.5e-5;
        /// T_ss of eq. 4.9, seconds. 20 ms: a hand moving at 0.5 m/s travels 1 cm during the
        /// exposure (little blur for tabletop vision), and indoor scenes (~250 cd/m²) still
        /// expose at 0 dB, so gain (noise) is only added in dim rooms.
        double shutterTarget = 0.020;
        /// Gain loop on e_g = log2(u_ss / T_ss) (EV), output in EV of gain. ki = 2 /s: a 0.5 s
        /// hand-over, 3x slower than the shutter loop so the loops do not fight (thesis
        /// 4.2.3: "this loop is tuned to be slower"); kp = 0, kd = 0 as for the shutter.
        PidGains gain{0.0, 2.0, 0.0};
        /// Frame period used for the first frame (no previous timestamp), seconds.
        double nominalFramePeriod = 0.15;
        /// A frame is treated as censored (its H_ct only bounds the true exposure) when more
        /// than this fraction of pixels is clipped at 0 or 255. 0.5: beyond half the pixels
        /// the mass centre is dominated by the clip level.
        double censoredFraction = 0.5;
        /// Largest exposure increase per frame, EV. 3 EV (x8): a frame darker than
        /// H_target / 8 is mostly quantisation and read noise and says little more.
        double maxStepUpEv = 3.0;
    };

    CascadeExposureController();
    explicit CascadeExposureController(const Params &params);

    void configure(const ExposureLimits &limits, const ExposureSettings &current) override;
    ExposureSettings process(const FrameStats &stats) override;
    void setTarget(double hctTarget) override { m_params.target = hctTarget; }
    double target() const override { return m_params.target; }

    const Params &params() const { return m_params; }

    /// The scheduled shutter-loop factor K_gs / u_g (eq. 4.11), seconds of shutter per grey
    /// level, at measurement `hct` taken with `shutter` [s] and linear `gain`.
    double scheduledShutterGain(double hct, double shutter, double gain) const;

private:
    Params m_params;
    ExposureLimits m_limits;
    double m_shutter = 0.0; // u_ss, s (last commanded, clamped)
    double m_gainEv = 0.0;  // u_g in EV (log2 of linear gain)
    std::optional<double> m_lastTimestamp;
    std::optional<double> m_lastError;     // e_ss(k-1)
    std::deque<double> m_lastHct;          // H_ct(k-1), H_ct(k-2) for derivative on measurement
    std::optional<double> m_lastGainError; // e_g(k-1)
    std::optional<double> m_lastDemandEv;  // log2 u_ss*(k-1), for the gain derivative
    std::optional<double> m_prevDemandEv;  // log2 u_ss*(k-2)
};

/// Single-loop baseline: one PID from e = H_ct - H_target to total exposure shutter x gain,
/// constant coefficients (no scheduling), split shutter-first then gain. This is what the
/// cascade and eq. 4.11 are measured against.
class SingleLoopExposureController final : public ExposureController {
public:
    struct Params {
        double target = 128.0; ///< H_target, grey levels
        /// Exposure (s x linear gain) per grey level per second. 1.27e-4: k_i T at 6.66 Hz
        /// equals the sunlit (4000 cd/m²) scene's inverse slope, 1.9e-5 s/level, so the loop
        /// is deadbeat there; any faster goes unstable in sunlight, and in the 25 cd/m² scene
        /// (157x lower slope) it is then 157x too slow. That dilemma is what eq. 4.11 removes.
        PidGains loop{0.0, 1.27e-4, 0.0};
        double nominalFramePeriod = 0.15; ///< s, used for the first frame
    };

    SingleLoopExposureController();
    explicit SingleLoopExposureController(const Params &params);

    void configure(const ExposureLimits &limits, const ExposureSettings &current) override;
    ExposureSettings process(const FrameStats &stats) override;
    void setTarget(double hctTarget) override { m_params.target = hctTarget; }
    double target() const override { return m_params.target; }

private:
    ExposureSettings split(double exposure) const;

    Params m_params;
    ExposureLimits m_limits;
    double m_exposure = 0.0; // s x linear gain
    std::optional<double> m_lastTimestamp;
    std::optional<double> m_lastError;
    std::deque<double> m_lastHct;
};

/// A model of a camera's built-in auto exposure (the manufacturer's mode of thesis 5.4.3): a
/// log-domain step limited per frame, acting through a firmware pipeline it does not account
/// for, split shutter-first. Its constants are calibrated so that the simulated lens-cap run
/// settles in about the thesis's measured 3.45 s with overshoot; it is a model, not the
/// closed-source PointGrey algorithm.
class CameraAutoModeModel final : public ExposureController {
public:
    struct Params {
        double target = 128.0;   ///< grey levels (66.7 is where the PointGrey mode settled)
        double maxStepEv = 0.52; ///< EV per frame: calibrated to the 3.45 s of fig. 5.11
        double smoothing = 0.6;  ///< fraction of the log error corrected per frame
        int pipelineFrames = 1;  ///< extra frames before a command reaches the sensor
    };

    CameraAutoModeModel();
    explicit CameraAutoModeModel(const Params &params);

    void configure(const ExposureLimits &limits, const ExposureSettings &current) override;
    ExposureSettings process(const FrameStats &stats) override;
    void setTarget(double hctTarget) override { m_params.target = hctTarget; }
    double target() const override { return m_params.target; }

private:
    Params m_params;
    ExposureLimits m_limits;
    double m_commandEv = 0.0; // log2(shutter x gain) last commanded
    std::deque<ExposureSettings> m_pipeline;
};

} // namespace quadrobot::vision
