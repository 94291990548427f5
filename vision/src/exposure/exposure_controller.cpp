// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_controller.h"

#include <algorithm>
#include <cmath>

namespace quadrobot::vision {

double dbToLinear(double gainDb) {
    return std::pow(10.0, gainDb / 20.0);
}
double linearToDb(double gain) {
    return 20.0 * std::log10(gain);
}

namespace {

// Frame periods outside [1 ms, 1 s] are dropped frames or clock jumps, not a frame rate;
// clamping keeps k_i * T of the velocity-form PID bounded whatever the timestamps say.
constexpr double kMinPeriod = 1e-3;
constexpr double kMaxPeriod = 1.0;

double framePeriod(std::optional<double> &last, double now, double nominal) {
    double period = nominal;
    if (last)
        period = std::clamp(now - *last, kMinPeriod, kMaxPeriod);
    last = now;
    return period;
}

// Second difference y(k) - 2 y(k-1) + y(k-2) for the velocity form of a derivative on the
// measurement; zero until two past samples exist so the first frames get no kick.
double secondDifference(const std::deque<double> &history, double y) {
    if (history.size() < 2)
        return 0.0;
    return y - 2.0 * history[0] + history[1];
}

void remember(std::deque<double> &history, double y) {
    history.push_front(y);
    if (history.size() > 2)
        history.pop_back();
}

} // namespace

// ---------------------------------------------------------------------------------------------
// CascadeExposureController

CascadeExposureController::CascadeExposureController()
    : CascadeExposureController(Params{}) {}

CascadeExposureController::CascadeExposureController(const Params &params)
    : m_params(params) {}

void CascadeExposureController::configure(const ExposureLimits &limits,
                                          const ExposureSettings &current) {
    m_limits = limits;
    m_shutter = std::clamp(current.shutter, limits.minShutter, limits.maxShutter);
    m_gainEv =
        std::log2(dbToLinear(std::clamp(current.gainDb, limits.minGainDb, limits.maxGainDb)));
    m_lastTimestamp.reset();
    m_lastError.reset();
    m_lastHct.clear();
    m_lastGainError.reset();
    m_lastDemandEv.reset();
    m_prevDemandEv.reset();
}

double CascadeExposureController::scheduledShutterGain(double hct, double shutter,
                                                       double gain) const {
    if (m_params.scheduling == ShutterScheduling::Gain)
        return m_params.kgs / gain; // thesis eq. 4.11 as printed: Kp shrinks as gain grows
    // Thesis 5.4.1: H_ct ~ luminance x aperture x gain x shutter, so the inverse slope
    // dshutter/dH_ct = shutter / H_ct = K_gs / u_g with K_gs = shutter x gain / H_ct. The floor
    // on H_ct keeps a black frame (lens cap on) from asking for an infinite step; it equals
    // the maxStepUpEv bound on the exposure increase.
    const double floor = m_params.target / std::exp2(m_params.maxStepUpEv);
    const double kgs = shutter * gain / std::max(hct, floor);
    return kgs / gain;
}

ExposureSettings CascadeExposureController::process(const FrameStats &stats) {
    const double period =
        framePeriod(m_lastTimestamp, stats.timestamp, m_params.nominalFramePeriod);

    // Work from what the sensor actually used (metadata), not from what we asked for: the
    // camera may have quantised the shutter (V4L2: 100 µs units) or clamped the gain.
    const double shutter =
        std::clamp(stats.applied.shutter, m_limits.minShutter, m_limits.maxShutter);
    const double gain = dbToLinear(stats.applied.gainDb);
    const double gainMinEv = std::log2(dbToLinear(m_limits.minGainDb));
    const double gainMaxEv = std::log2(dbToLinear(m_limits.maxGainDb));

    // Outer loop, thesis eqs. 4.7-4.8 in velocity (incremental) form:
    //   u(k) = u(k-1) - s(k) [kp (e(k) - e(k-1)) + ki T e(k) + kd/T (y(k) - 2y(k-1) + y(k-2))]
    // where s(k) is the eq. 4.11 schedule. The velocity form needs no integrator state beyond
    // the actuator itself, so clamping u is the anti-windup: after a long stay at a limit
    // the very next frame with the opposite error moves away from it. The derivative acts on
    // H_ct, not on the error, so changing H_target does not kick the shutter.
    const double error = stats.hct - m_params.target; // eq. 4.7
    double increment = m_params.shutter.ki * period * error;
    if (m_lastError)
        increment += m_params.shutter.kp * (error - *m_lastError);
    increment += m_params.shutter.kd / period * secondDifference(m_lastHct, stats.hct);

    // A censored frame (mostly clipped) only bounds the true exposure: with half the pixels at
    // 255 the unclipped H_ct is at least the measured one, so the full step to H_target/H_ct
    // is the largest step it proves safe, and filtering it (k_i T < 1) would only slow the
    // lens-cap recovery. Taken in full, whatever the frame rate.
    const bool censored = stats.clippedHigh > m_params.censoredFraction ||
                          stats.clippedLow > m_params.censoredFraction;
    if (censored)
        increment = error;

    const double schedule = scheduledShutterGain(stats.hct, shutter, gain);
    double shutterDemand = shutter - schedule * increment;
    // The velocity form can overshoot through zero on a huge error (k_i T > 1 in Gain
    // scheduling); bound the step to [-8, +maxStepUp] EV so the demand stays positive.
    shutterDemand =
        std::clamp(shutterDemand, shutter / 256.0, shutter * std::exp2(m_params.maxStepUpEv));
    m_lastError = error;
    remember(m_lastHct, stats.hct);

    // Inner loop, thesis eqs. 4.9-4.10, on the shutter the outer loop wants (before its own
    // clamp, so a shutter pinned at its maximum still drives the gain up). The error is
    // log2(u_ss / T_ss) in EV rather than u_ss - T_ss in seconds: same sign and zero as
    // eq. 4.9, but scale-free, so one k_i serves 0.1 ms and 100 ms shutters alike.
    const double demandEv = std::log2(shutterDemand);
    const double gainError = demandEv - std::log2(m_params.shutterTarget);
    double gainIncrement = m_params.gain.ki * period * gainError;
    if (m_lastGainError)
        gainIncrement += m_params.gain.kp * (gainError - *m_lastGainError);
    if (m_lastDemandEv && m_prevDemandEv)
        gainIncrement +=
            m_params.gain.kd / period * (demandEv - 2.0 * *m_lastDemandEv + *m_prevDemandEv);
    m_prevDemandEv = m_lastDemandEv;
    m_lastDemandEv = demandEv;
    m_lastGainError = gainError;

    const double currentGainEv = std::log2(gain);
    double gainEv = std::clamp(currentGainEv + gainIncrement, gainMinEv, gainMaxEv);

    // Thesis 5.4.1: shutter and gain act on H_ct only through their product, so the exposure
    // the outer loop asked for is kept while the inner loop moves the gain (feed-forward
    // decoupling: a gain step is cancelled by the shutter in the same frame and H_ct never
    // sees the hand-over). When the shutter cannot deliver the product within its limits,
    // the gain takes the remainder at once instead of waiting for the slow loop.
    const double exposureDemand = shutterDemand * gain;
    double newShutter = exposureDemand / std::exp2(gainEv);
    if (newShutter > m_limits.maxShutter)
        gainEv = std::clamp(std::log2(exposureDemand / m_limits.maxShutter), gainEv, gainMaxEv);
    else if (newShutter < m_limits.minShutter)
        gainEv = std::clamp(std::log2(exposureDemand / m_limits.minShutter), gainMinEv, gainEv);
    newShutter =
        std::clamp(exposureDemand / std::exp2(gainEv), m_limits.minShutter, m_limits.maxShutter);

    m_shutter = newShutter;
    m_gainEv = gainEv;
    return {m_shutter,
            std::clamp(linearToDb(std::exp2(m_gainEv)), m_limits.minGainDb, m_limits.maxGainDb)};
}

// ---------------------------------------------------------------------------------------------
// SingleLoopExposureController

SingleLoopExposureController::SingleLoopExposureController()
    : SingleLoopExposureController(Params{}) {}

SingleLoopExposureController::SingleLoopExposureController(const Params &params)
    : m_params(params) {}

void SingleLoopExposureController::configure(const ExposureLimits &limits,
                                             const ExposureSettings &current) {
    m_limits = limits;
    m_exposure = current.shutter * dbToLinear(current.gainDb);
    m_lastTimestamp.reset();
    m_lastError.reset();
    m_lastHct.clear();
}

ExposureSettings SingleLoopExposureController::split(double exposure) const {
    // Shutter first, then gain: the usual fixed "exposure program" of camera firmware.
    const double gainMin = dbToLinear(m_limits.minGainDb);
    const double gainMax = dbToLinear(m_limits.maxGainDb);
    const double shutter = std::clamp(exposure / gainMin, m_limits.minShutter, m_limits.maxShutter);
    const double gain = std::clamp(exposure / shutter, gainMin, gainMax);
    return {shutter, std::clamp(linearToDb(gain), m_limits.minGainDb, m_limits.maxGainDb)};
}

ExposureSettings SingleLoopExposureController::process(const FrameStats &stats) {
    const double period =
        framePeriod(m_lastTimestamp, stats.timestamp, m_params.nominalFramePeriod);
    // One velocity-form PID with constant coefficients: the textbook loop, no scheduling.
    const double error = stats.hct - m_params.target;
    double increment = m_params.loop.ki * period * error;
    if (m_lastError)
        increment += m_params.loop.kp * (error - *m_lastError);
    increment += m_params.loop.kd / period * secondDifference(m_lastHct, stats.hct);
    m_lastError = error;
    remember(m_lastHct, stats.hct);

    const double exposure = stats.applied.shutter * dbToLinear(stats.applied.gainDb);
    const double lo = m_limits.minShutter * dbToLinear(m_limits.minGainDb);
    const double hi = m_limits.maxShutter * dbToLinear(m_limits.maxGainDb);
    m_exposure = std::clamp(exposure - increment, lo, hi);
    return split(m_exposure);
}

// ---------------------------------------------------------------------------------------------
// CameraAutoModeModel

CameraAutoModeModel::CameraAutoModeModel()
    : CameraAutoModeModel(Params{}) {}

CameraAutoModeModel::CameraAutoModeModel(const Params &params)
    : m_params(params) {}

void CameraAutoModeModel::configure(const ExposureLimits &limits, const ExposureSettings &current) {
    m_limits = limits;
    m_commandEv = std::log2(current.shutter * dbToLinear(current.gainDb));
    m_pipeline.clear();
}

ExposureSettings CameraAutoModeModel::process(const FrameStats &stats) {
    // Firmware-style AE: a damped log-domain correction limited per frame, integrated on its
    // own commands (it does not know the pipeline delay, hence the overshoot of fig. 5.11).
    const double measured = std::max(stats.hct, 0.5);
    const double step = std::clamp(m_params.smoothing * std::log2(m_params.target / measured),
                                   -m_params.maxStepEv, m_params.maxStepEv);
    const double lo = std::log2(m_limits.minShutter * dbToLinear(m_limits.minGainDb));
    const double hi = std::log2(m_limits.maxShutter * dbToLinear(m_limits.maxGainDb));
    m_commandEv = std::clamp(m_commandEv + step, lo, hi);

    const double exposure = std::exp2(m_commandEv);
    const double gainMin = dbToLinear(m_limits.minGainDb);
    const double gainMax = dbToLinear(m_limits.maxGainDb);
    const double shutter = std::clamp(exposure / gainMin, m_limits.minShutter, m_limits.maxShutter);
    const double gain = std::clamp(exposure / shutter, gainMin, gainMax);
    m_pipeline.push_back(
        {shutter, std::clamp(linearToDb(gain), m_limits.minGainDb, m_limits.maxGainDb)});
    if (static_cast<int>(m_pipeline.size()) <= m_params.pipelineFrames)
        return stats.applied; // the sensor keeps what it has until the command arrives
    const ExposureSettings out = m_pipeline.front();
    m_pipeline.pop_front();
    return out;
}

} // namespace quadrobot::vision
