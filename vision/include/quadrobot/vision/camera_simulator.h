// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/exposure_controller.h"

#include <opencv2/core.hpp>

#include <cstdint>

namespace quadrobot::vision {

/// A camera whose H_ct behaves like thesis figs. 5.8-5.10: proportional to scene luminance x
/// aperture area x gain x shutter time until pixels clip at 0 and 255, with photon shot noise
/// and read noise that grow with gain (fig. 4.12). Deterministic for a given seed.
class CameraSimulator {
public:
    struct Params {
        double fNumber = 4.0;              ///< aperture N; thesis 5.4.2 used f/4
        double calibrationConstant = 0.65; ///< q of ISO 2720 (lens transmission, vignetting)
        /// Sensor exposure (lux·s) that fills the well at 0 dB. 0.78 lux·s is ISO 100 by the
        /// saturation-based rating of ISO 12232 (78 / ISO).
        double saturationExposure = 0.78;
        double fullWell = 10000.0; ///< electrons at saturation; sets shot noise
        double readNoise = 10.0;   ///< electrons rms; amplified by the gain
        int width = 160;           ///< synthetic scene size, pixels (19 200 px: the
        int height = 120;          ///< mean of H_ct is then stable to ~0.05 levels)
        /// Brightest / darkest patch luminance of the synthetic scene: 8 (3 EV), a low-contrast
        /// indoor scene; H_ct stays linear in shutter up to ~100 levels, as in fig. 5.8.
        double sceneDynamicRange = 8.0;
        /// Shutter resolution, s; 1 µs like the Flea3. 0 = continuous.
        double shutterStep = 1e-6;
        /// false: noise-free rendering. Noise models the linear sensor only; it is not applied
        /// with a tabulated inverse response (whose data already carries its own grain).
        bool noise = true;
        std::uint64_t seed = 1; ///< RNG seed; equal seeds give equal frames
    };

    CameraSimulator();
    explicit CameraSimulator(const Params &params);

    /// Drives the simulator by a luminance value: a chart of 48 patches (log-uniform over
    /// sceneDynamicRange, mean `cdPerM2`, cd/m²). 0 = lens cap on.
    void setLuminance(double cdPerM2);
    double luminance() const { return m_luminance; }

    /// Drives the simulator by a radiance map (CV_32FC1, any units) instead. Pixel exposure is
    /// radiance x shutter x linear gain x `scale`. `inverseResponse` (256x1 CV_32FC1,
    /// increasing: the exposure, in the same units, that produces each grey level, as
    /// cv::CalibrateDebevec returns) models a non-linear camera; empty = linear sensor
    /// reaching 255 at exposure 1.
    void setRadianceMap(const cv::Mat &radiance, double scale, const cv::Mat &inverseResponse = {});

    /// The settings the sensor really applies (shutter quantised to shutterStep).
    ExposureSettings quantise(const ExposureSettings &settings) const;

    /// Renders one CV_8UC1 frame exposed with `settings` (quantised; see quantise()).
    cv::Mat capture(const ExposureSettings &settings);

    const Params &params() const { return m_params; }

private:
    Params m_params;
    cv::RNG m_rng;
    double m_luminance = 0.0;
    cv::Mat m_radiance;        // CV_32FC1
    double m_scale = 1.0;      // radiance x s x gain -> response units
    cv::Mat m_inverseResponse; // empty = linear
    cv::Mat m_chart;           // relative luminance of the synthetic chart, mean 1
};

} // namespace quadrobot::vision
