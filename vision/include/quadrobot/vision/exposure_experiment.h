// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/camera_simulator.h"
#include "quadrobot/vision/exposure_controller.h"

#include <string>
#include <vector>

namespace quadrobot::vision {

/// A luminance step in the style of the lens-cap experiment (thesis 5.4.2).
struct ExposureScenario {
    std::string name;
    double luminanceBefore = 0.0;   ///< cd/m² before the step (0 = lens cap on)
    double luminanceAfter = 4000.0; ///< cd/m² after (4000: sunlit outdoor scene, EV 15)
    double stepTime = 0.75;         ///< s; the thesis removed the cap at 0.75 s
    double duration = 8.0;          ///< s recorded from t = 0
    /// s run before t = 0 at luminanceBefore, unrecorded: long enough for every controller to
    /// settle, or under the cap to reach its limits (thesis 5.4.2 step 3). 240 s because the
    /// unscheduled single loop needs ~180 s to open up fully under the cap; the cascade
    /// needs about 1 s (tests shorten it).
    double preroll = 240.0;
    /// Frames between a settings request and the first frame exposed with it. 1 is the
    /// minimum (settings from frame k expose frame k+1); UVC webcams often show 2-3.
    int sensorLatency = 1;

    /// The lens-cap experiment onto a scene of `luminance` cd/m².
    static ExposureScenario lensCap(double luminance);
};

/// One recorded frame.
struct ExposureSample {
    double time = 0.0;      ///< s
    double luminance = 0.0; ///< cd/m² of the scene
    double hct = 0.0;       ///< measured H_ct, grey levels
    double shutter = 0.0;   ///< s, as applied to this frame
    double gainDb = 0.0;    ///< dB, as applied to this frame
};

/// Step-response figures (thesis 5.4.3 and issue 9's targets).
struct StepMetrics {
    bool settled = false;    ///< H_ct inside the band at the end of the run
    double settleTime = 0.0; ///< s after the step: first time after which H_ct stays in band
    double overshoot = 0.0;  ///< grey levels beyond the target on the far side of the approach
    double peakToPeak = 0.0; ///< grey levels, max - min over the steady window
    double finalHct = 0.0;   ///< mean H_ct over the steady window
};

/// Runs `controller` against `camera` at `fps` through `scenario`. The settings computed from
/// frame k expose frame k + scenario.sensorLatency; each frame's stats carry the settings it
/// was really exposed with.
std::vector<ExposureSample> runScenario(ExposureController &controller, CameraSimulator &camera,
                                        const ExposureScenario &scenario, double fps,
                                        const ExposureLimits &limits);

/// Settle time, overshoot and steady peak-to-peak of a recorded step at `stepTime`. The band
/// is +-`band` levels around `target` (default 5% of full scale, 12.75 levels); the steady
/// window is the last `steadyWindow` seconds.
StepMetrics analyseStep(const std::vector<ExposureSample> &samples, double stepTime, double target,
                        double band = 0.05 * 255.0, double steadyWindow = 2.0);

} // namespace quadrobot::vision
