// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/camera_simulator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace quadrobot::vision {

namespace {

// 8 x 6 patches, like a colour checker: enough distinct levels that H_ct bends smoothly
// where the brightest patches clip instead of jumping.
constexpr int kChartColumns = 8;
constexpr int kChartRows = 6;

cv::Mat makeChart(int width, int height, double dynamicRange) {
    const int patches = kChartColumns * kChartRows;
    std::vector<double> levels(static_cast<size_t>(patches));
    for (int i = 0; i < patches; ++i) {
        const double u = static_cast<double>(i) / (patches - 1); // log-uniform over the range
        levels[static_cast<size_t>(i)] = std::pow(dynamicRange, u - 0.5);
    }
    // Fixed permutation (multiplicative step coprime with 48) so bright and dark patches mix
    // over the frame and a mask over any half still sees most of the range.
    std::vector<double> placed(levels.size());
    for (size_t i = 0; i < levels.size(); ++i)
        placed[(i * 17) % levels.size()] = levels[i];
    const double mean = std::accumulate(placed.begin(), placed.end(), 0.0) / patches;
    cv::Mat chart(height, width, CV_32FC1);
    for (int y = 0; y < height; ++y) {
        const int r = std::min(y * kChartRows / height, kChartRows - 1);
        for (int x = 0; x < width; ++x) {
            const int c = std::min(x * kChartColumns / width, kChartColumns - 1);
            chart.at<float>(y, x) =
                static_cast<float>(placed[static_cast<size_t>(r * kChartColumns + c)] / mean);
        }
    }
    return chart;
}

} // namespace

CameraSimulator::CameraSimulator()
    : CameraSimulator(Params{}) {}

CameraSimulator::CameraSimulator(const Params &params)
    : m_params(params)
    , m_rng(params.seed)
    , m_chart(makeChart(params.width, params.height, params.sceneDynamicRange)) {
    setLuminance(0.0);
}

void CameraSimulator::setLuminance(double cdPerM2) {
    m_luminance = std::max(cdPerM2, 0.0);
    m_radiance = m_chart * m_luminance;
    // Reflected-light exposure equation (ISO 2720): sensor exposure [lux·s] =
    // q L t / N^2; normalised so 1.0 fills the well at 0 dB.
    m_scale = m_params.calibrationConstant /
              (m_params.fNumber * m_params.fNumber * m_params.saturationExposure);
    m_inverseResponse.release();
}

void CameraSimulator::setRadianceMap(const cv::Mat &radiance, double scale,
                                     const cv::Mat &inverseResponse) {
    CV_Assert(radiance.type() == CV_32FC1 && !radiance.empty());
    CV_Assert(inverseResponse.empty() ||
              (inverseResponse.type() == CV_32FC1 && inverseResponse.total() == 256));
    m_radiance = radiance.clone();
    m_scale = scale;
    m_inverseResponse =
        inverseResponse.empty() ? cv::Mat() : inverseResponse.reshape(1, 256).clone();
    m_luminance = cv::mean(radiance)[0];
}

ExposureSettings CameraSimulator::quantise(const ExposureSettings &settings) const {
    ExposureSettings out = settings;
    if (m_params.shutterStep > 0.0)
        out.shutter = std::max(1.0, std::round(settings.shutter / m_params.shutterStep)) *
                      m_params.shutterStep;
    return out;
}

cv::Mat CameraSimulator::capture(const ExposureSettings &requested) {
    const ExposureSettings settings = quantise(requested);
    const double gain = dbToLinear(settings.gainDb);
    // Linear sensor signal before the gain, in units of the well (1.0 = full well).
    cv::Mat signal = m_radiance * (m_scale * settings.shutter);

    cv::Mat exposure; // after analogue gain, in response units
    if (m_params.noise && m_inverseResponse.empty()) {
        // Photon shot noise (Poisson, sigma = sqrt(electrons)) and read noise, both before
        // the analogue gain, so the gain amplifies them: at a fixed output level the noise
        // grows with gain (thesis fig. 4.12).
        cv::Mat electrons = cv::min(signal, 1.0) * m_params.fullWell;
        cv::Mat sigma;
        cv::sqrt(electrons + m_params.readNoise * m_params.readNoise, sigma);
        cv::Mat gaussian(signal.size(), CV_32FC1);
        m_rng.fill(gaussian, cv::RNG::NORMAL, 0.0, 1.0);
        cv::Mat noisy = electrons + sigma.mul(gaussian);
        exposure = noisy * (gain / m_params.fullWell);
    } else {
        // A tabulated response (film, gamma-encoded video) already includes its own clip.
        exposure = (m_inverseResponse.empty() ? cv::Mat(cv::min(signal, 1.0)) : signal) * gain;
    }

    cv::Mat out(exposure.size(), CV_8UC1);
    if (m_inverseResponse.empty()) {
        exposure.convertTo(out, CV_8UC1, 255.0); // saturate_cast rounds and clips to [0, 255]
        return out;
    }
    // Non-linear camera: the grey level whose exposure interval contains the pixel's
    // exposure; interval borders are midpoints between consecutive response entries.
    std::vector<float> borders(255);
    const float *resp = m_inverseResponse.ptr<float>();
    for (int z = 0; z < 255; ++z)
        borders[static_cast<size_t>(z)] = 0.5f * (resp[z] + resp[z + 1]);
    for (int y = 0; y < exposure.rows; ++y) {
        const float *e = exposure.ptr<float>(y);
        uchar *o = out.ptr<uchar>(y);
        for (int x = 0; x < exposure.cols; ++x)
            o[x] = static_cast<uchar>(std::upper_bound(borders.begin(), borders.end(), e[x]) -
                                      borders.begin());
    }
    return out;
}

} // namespace quadrobot::vision
