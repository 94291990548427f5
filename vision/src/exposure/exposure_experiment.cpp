// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_experiment.h"

#include "quadrobot/vision/exposure_measure.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace quadrobot::vision {

ExposureScenario ExposureScenario::lensCap(double luminance) {
    ExposureScenario scenario;
    scenario.name = "lens-cap";
    scenario.luminanceBefore = 0.0;
    scenario.luminanceAfter = luminance;
    return scenario;
}

std::vector<ExposureSample> runScenario(ExposureController &controller, CameraSimulator &camera,
                                        const ExposureScenario &scenario, double fps,
                                        const ExposureLimits &limits) {
    const double period = 1.0 / fps;
    // Start mid-range; the pre-roll takes every controller from there to its own steady
    // state (or its limits under the lens cap) before recording begins.
    ExposureSettings settings{std::sqrt(limits.minShutter * limits.maxShutter),
                              0.5 * (limits.minGainDb + limits.maxGainDb)};
    controller.configure(limits, settings);
    std::vector<ExposureSample> samples;
    // Requests in flight: front() exposes the next frame.
    std::deque<ExposureSettings> pipeline(static_cast<size_t>(std::max(scenario.sensorLatency, 1)),
                                          settings);
    const long first = -static_cast<long>(std::ceil(scenario.preroll / period));
    const long last = static_cast<long>(std::floor(scenario.duration / period + 1e-9));
    for (long k = first; k <= last; ++k) {
        const double t = static_cast<double>(k) * period;
        // Frame times are multiples of the period, so "t >= stepTime" with a tolerance of a
        // micro-period puts the step on the frame the thesis puts it on (0.75 s at 6.66 Hz).
        const bool after = t >= scenario.stepTime - 1e-6 * period;
        camera.setLuminance(after ? scenario.luminanceAfter : scenario.luminanceBefore);
        const ExposureSettings applied = camera.quantise(pipeline.front());
        pipeline.pop_front();
        const ExposureStats stats = measureExposure(camera.capture(applied));
        if (k >= 0)
            samples.push_back({t, camera.luminance(), stats.hct, applied.shutter, applied.gainDb});
        FrameStats frame;
        frame.timestamp = t;
        frame.hct = stats.hct;
        frame.clippedHigh = stats.clippedHigh;
        frame.clippedLow = stats.clippedLow;
        frame.applied = applied;
        pipeline.push_back(controller.process(frame));
    }
    return samples;
}

StepMetrics analyseStep(const std::vector<ExposureSample> &samples, double stepTime, double target,
                        double band, double steadyWindow) {
    StepMetrics metrics;
    std::vector<const ExposureSample *> after;
    for (const auto &s : samples) {
        if (s.time >= stepTime - 1e-9)
            after.push_back(&s);
    }
    if (after.empty())
        return metrics;

    // Settle time: the first sample from which every later sample is inside the band.
    size_t settleIndex = after.size();
    for (size_t i = after.size(); i-- > 0;) {
        if (std::abs(after[i]->hct - target) > band)
            break;
        settleIndex = i;
    }
    metrics.settled = settleIndex < after.size();
    metrics.settleTime = metrics.settled ? after[settleIndex]->time - stepTime
                                         : std::numeric_limits<double>::infinity();

    // Overshoot: excursion past the target on the side opposite to where the step started.
    const double direction = after.front()->hct >= target ? 1.0 : -1.0;
    for (const auto *s : after)
        metrics.overshoot = std::max(metrics.overshoot, direction * (target - s->hct));

    const double end = samples.back().time;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double sum = 0.0;
    int count = 0;
    for (const auto *s : after) {
        if (s->time < end - steadyWindow + 1e-9)
            continue;
        lo = std::min(lo, s->hct);
        hi = std::max(hi, s->hct);
        sum += s->hct;
        ++count;
    }
    metrics.peakToPeak = count > 0 ? hi - lo : 0.0;
    metrics.finalHct = count > 0 ? sum / count : 0.0;
    return metrics;
}

} // namespace quadrobot::vision
