// SPDX-License-Identifier: GPL-3.0-or-later
// exposure_sim: the lens-cap experiment of thesis 5.4.2 and the shutter sweeps of 5.4.1 in
// simulation. See docs/exposure.md for the reproducing commands.
#include "quadrobot/vision/camera_simulator.h"
#include "quadrobot/vision/exposure_controller.h"
#include "quadrobot/vision/exposure_experiment.h"
#include "quadrobot/vision/exposure_measure.h"
#include "quadrobot/vision/exposure_stack.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using namespace quadrobot::vision;

namespace {

// Scene luminances (cd/m²) of the three brightnesses: sunlit outdoor (EV 15 at ISO 100,
// the thesis's "very bright direct sunlight"), a lit office, a dim living room. With the
// default simulator and limits they need ~1 ms at 0 dB, ~16 ms at 0 dB and 20 ms at ~18 dB.
constexpr double kBright = 4000.0;
constexpr double kMedium = 250.0;
constexpr double kDark = 25.0;
// Lights switched on / off: a 2 EV (x4) step, the size of a room light going on in daylight.
constexpr double kStepRatio = 4.0;
// H_target where the PointGrey auto mode settled in the thesis (5.4.3).
constexpr double kThesisTarget = 66.7;

struct Options {
    std::string experiment = "lens-cap";
    std::string controller = "cascade";
    double fps = 6.66;
    double target = kThesisTarget;
    double luminance = kBright;
    std::string csv;
    std::string stack; // --experiment memorial: the bracketed stack folder
    std::uint64_t seed = 1;
    int latency = 1;
    int width = CameraSimulator::Params{}.width;
    int height = CameraSimulator::Params{}.height;

    CameraSimulator::Params camera() const {
        CameraSimulator::Params p;
        p.seed = seed;
        p.width = width;
        p.height = height;
        return p;
    }
};

void usage() {
    std::cerr << "usage: exposure_sim --experiment lens-cap|sweep|table|memorial [--controller "
                 "cascade|single|auto|thesis]\n"
                 "                    [--fps 6.66] [--target 66.7] [--luminance 4000] "
                 "[--seed 1] [--latency 1] [--size 160x120]\n"
                 "                    [--csv FILE] [--stack DIR (memorial)]\n";
}

std::unique_ptr<ExposureController> makeController(const std::string &name, double target) {
    if (name == "cascade") {
        CascadeExposureController::Params p;
        p.target = target;
        return std::make_unique<CascadeExposureController>(p);
    }
    if (name == "thesis") {
        // Thesis 5.4.3 as run: eq. 4.11 with a constant K_gs, no handling of clipped frames
        // beyond what the P term does (censoredFraction 1 disables it).
        CascadeExposureController::Params p;
        p.target = target;
        p.scheduling = ShutterScheduling::Gain;
        p.censoredFraction = 1.0;
        return std::make_unique<CascadeExposureController>(p);
    }
    if (name == "single") {
        SingleLoopExposureController::Params p;
        p.target = target;
        return std::make_unique<SingleLoopExposureController>(p);
    }
    if (name == "auto") {
        CameraAutoModeModel::Params p;
        p.target = target;
        return std::make_unique<CameraAutoModeModel>(p);
    }
    return nullptr;
}

void writeCsv(const std::string &path, const std::string &controller,
              const std::vector<ExposureSample> &samples) {
    std::ofstream out(path);
    out << "controller,time_s,luminance_cd_m2,hct,shutter_ms,gain_db\n";
    for (const auto &s : samples)
        out << controller << ',' << s.time << ',' << s.luminance << ',' << s.hct << ','
            << s.shutter * 1e3 << ',' << s.gainDb << '\n';
}

std::string fmtTime(const StepMetrics &m) {
    if (!m.settled)
        return "never";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", m.settleTime);
    return buf;
}

int lensCap(const Options &o) {
    auto controller = makeController(o.controller, o.target);
    if (!controller) {
        usage();
        return 2;
    }
    CameraSimulator camera(o.camera());
    ExposureScenario scenario = ExposureScenario::lensCap(o.luminance);
    scenario.sensorLatency = o.latency;
    const ExposureLimits limits;
    const auto samples = runScenario(*controller, camera, scenario, o.fps, limits);
    const StepMetrics m = analyseStep(samples, scenario.stepTime, o.target);
    if (!o.csv.empty())
        writeCsv(o.csv, o.controller, samples);
    std::printf("lens-cap: controller=%s fps=%.2f target=%.1f luminance=%.0f cd/m2 latency=%d\n",
                o.controller.c_str(), o.fps, o.target, o.luminance, o.latency);
    std::printf("settle time:        %s s after cap removal (band +-%.2f levels)\n",
                fmtTime(m).c_str(), 0.05 * 255.0);
    std::printf("overshoot:          %.2f levels (%.2f%% of full scale)\n", m.overshoot,
                100.0 * m.overshoot / 255.0);
    std::printf("steady p-p:         %.2f levels (last 2 s), mean %.2f\n", m.peakToPeak,
                m.finalHct);
    return 0;
}

int sweep(const Options &o) {
    // Thesis 5.4.1: shutter 0..25 ms in 1 ms steps, one parameter varied at a time. The wall
    // luminances are indoor white-wall levels chosen so the 0..25 ms range spans the curve.
    struct Series {
        std::string figure;
        std::string label;
        double luminance;
        double fNumber;
        double gainDb;
    };
    const std::vector<Series> series = {
        {"5.8", "bright", 300.0, 4.0, 12.0}, {"5.8", "medium", 150.0, 4.0, 12.0},
        {"5.8", "dark", 75.0, 4.0, 12.0},    {"5.9", "f/2", 150.0, 2.0, 0.0},
        {"5.9", "f/4", 150.0, 4.0, 0.0},     {"5.9", "f/8", 150.0, 8.0, 0.0},
        {"5.10", "0 dB", 150.0, 4.0, 0.0},   {"5.10", "12 dB", 150.0, 4.0, 12.0},
        {"5.10", "24 dB", 150.0, 4.0, 24.0},
    };
    std::ofstream file;
    std::ostream *out = &std::cout;
    if (!o.csv.empty()) {
        file.open(o.csv);
        out = &file;
    }
    *out << "figure,series,shutter_ms,hct\n";
    for (const auto &s : series) {
        CameraSimulator::Params cp;
        cp.fNumber = s.fNumber;
        cp.seed = o.seed;
        CameraSimulator camera(cp);
        camera.setLuminance(s.luminance);
        for (int ms = 0; ms <= 25; ++ms) {
            const double hct = measureExposure(camera.capture({ms * 1e-3, s.gainDb})).hct;
            *out << s.figure << ',' << s.label << ',' << ms << ',' << hct << '\n';
        }
    }
    if (!o.csv.empty())
        std::printf("sweep: wrote %s\n", o.csv.c_str());
    return 0;
}

int table(const Options &o) {
    struct Case {
        std::string name;
        double before;
        double after;
    };
    std::vector<Case> cases;
    const std::pair<const char *, double> scenes[] = {
        {"bright", kBright}, {"medium", kMedium}, {"dark", kDark}};
    for (const auto &[label, lum] : scenes) {
        cases.push_back({std::string("lens-cap -> ") + label, 0.0, lum});
        cases.push_back({std::string("step up x4 -> ") + label, lum / kStepRatio, lum});
        cases.push_back({std::string("step down /4 -> ") + label, lum * kStepRatio, lum});
    }
    std::printf("fps=%.2f target=%.1f latency=%d frame(s) image=%dx%d band=+-%.2f; settle s / "
                "overshoot %%FS / steady p-p levels\n\n",
                o.fps, o.target, o.latency, o.width, o.height, 0.05 * 255.0);
    std::printf("| scenario | cascade | single | auto | thesis (eq. 4.11 only) |\n");
    std::printf("|---|---|---|---|---|\n");
    for (const auto &c : cases) {
        std::printf("| %s |", c.name.c_str());
        for (const char *name : {"cascade", "single", "auto", "thesis"}) {
            auto controller = makeController(name, o.target);
            CameraSimulator camera(o.camera());
            ExposureScenario scenario = c.before == 0.0
                                            ? ExposureScenario::lensCap(c.after)
                                            : ExposureScenario{c.name, c.before, c.after};
            scenario.sensorLatency = o.latency;
            const auto samples = runScenario(*controller, camera, scenario, o.fps, {});
            const StepMetrics m = analyseStep(samples, scenario.stepTime, o.target);
            std::printf(" %s / %.1f / %.2f |", fmtTime(m).c_str(), 100.0 * m.overshoot / 255.0,
                        m.peakToPeak);
        }
        std::printf("\n");
    }
    return 0;
}

int memorial(const Options &o) {
    // Leave-one-out check of the simulator against the real stack (as the test does).
    const auto stack = loadBracketedStack(o.stack);
    const cv::Mat mask = stackValidMask(stack);
    std::printf("| frame | shutter (s) | real H_ct | simulated H_ct | difference |\n");
    std::printf("|---|---|---|---|---|\n");
    for (int k = 0; k < static_cast<int>(stack.size()); ++k) {
        const RadianceEstimate estimate = estimateRadiance(stack, k);
        CameraSimulator::Params p;
        p.shutterStep = 0.0;
        p.noise = false;
        CameraSimulator camera(p);
        camera.setRadianceMap(estimate.radiance, 1.0, estimate.inverseResponse);
        const BracketedFrame &frame = stack[static_cast<size_t>(k)];
        const double sim = measureExposure(camera.capture({frame.shutter, 0.0}), mask).hct;
        const double real = measureExposure(frame.image, mask).hct;
        std::printf("| %s | %g | %.2f | %.2f | %+.2f |\n", frame.file.c_str(), frame.shutter, real,
                    sim, sim - real);
    }
    return 0;
}

} // namespace

int main(int argc, char **argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                usage();
                std::exit(2);
            }
            return argv[++i];
        };
        if (arg == "--experiment")
            o.experiment = value();
        else if (arg == "--controller")
            o.controller = value();
        else if (arg == "--fps")
            o.fps = std::stod(value());
        else if (arg == "--target")
            o.target = std::stod(value());
        else if (arg == "--luminance")
            o.luminance = std::stod(value());
        else if (arg == "--csv")
            o.csv = value();
        else if (arg == "--size") {
            const std::string v = value();
            if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 8 ||
                o.height < 6) {
                usage();
                return 2;
            }
        } else if (arg == "--latency")
            o.latency = std::stoi(value());
        else if (arg == "--stack")
            o.stack = value();
        else if (arg == "--seed")
            o.seed = std::stoull(value());
        else {
            usage();
            return arg == "--help" ? 0 : 2;
        }
    }
    if (!(o.fps > 0.0) || o.latency < 1) {
        usage();
        return 2;
    }
    if (o.experiment == "lens-cap")
        return lensCap(o);
    if (o.experiment == "sweep")
        return sweep(o);
    if (o.experiment == "table")
        return table(o);
    if (o.experiment == "memorial" && !o.stack.empty())
        return memorial(o);
    usage();
    return 2;
}
