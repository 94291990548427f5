// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_stack.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace quadrobot::vision {

std::vector<BracketedFrame> loadBracketedStack(const std::string &folder) {
    const std::string listPath = folder + "/image_list.txt";
    std::ifstream list(listPath);
    if (!list)
        throw std::runtime_error("cannot open " + listPath);
    std::vector<BracketedFrame> stack;
    std::string line;
    int lineNo = 0;
    while (std::getline(list, line)) {
        ++lineNo;
        if (const auto hash = line.find('#'); hash != std::string::npos)
            line.erase(hash);
        std::istringstream fields(line);
        BracketedFrame frame;
        if (!(fields >> frame.file))
            continue;
        if (!(fields >> frame.shutter) || frame.shutter <= 0.0)
            throw std::runtime_error(listPath + ":" + std::to_string(lineNo) +
                                     ": expected '<file> <exposure seconds>'");
        frame.image = cv::imread(folder + "/" + frame.file, cv::IMREAD_COLOR);
        if (frame.image.empty())
            throw std::runtime_error("cannot read " + folder + "/" + frame.file);
        stack.push_back(std::move(frame));
    }
    if (stack.empty())
        throw std::runtime_error(listPath + ": no frames");
    return stack;
}

cv::Mat stackValidMask(const std::vector<BracketedFrame> &stack) {
    CV_Assert(!stack.empty());
    cv::Mat valid(stack.front().image.size(), CV_8UC1, cv::Scalar(255));
    for (const auto &frame : stack) {
        cv::Mat blue;
        cv::inRange(frame.image, cv::Scalar(255, 0, 0), cv::Scalar(255, 0, 0), blue);
        valid.setTo(0, blue);
    }
    return valid;
}

RadianceEstimate estimateRadiance(const std::vector<BracketedFrame> &stack, int excludeIndex) {
    std::vector<cv::Mat> images;
    std::vector<float> times;
    for (int i = 0; i < static_cast<int>(stack.size()); ++i) {
        if (i == excludeIndex)
            continue;
        cv::Mat grey;
        cv::cvtColor(stack[static_cast<size_t>(i)].image, grey, cv::COLOR_BGR2GRAY);
        images.push_back(grey);
        times.push_back(static_cast<float>(stack[static_cast<size_t>(i)].shutter));
    }
    CV_Assert(images.size() >= 2);
    // Defaults of cv::createCalibrateDebevec (70 grid samples, lambda 10) are the paper's
    // values; the grid (random = false) keeps the estimate deterministic.
    cv::Mat response;
    cv::createCalibrateDebevec(70, 10.0f, false)->process(images, response, times);
    cv::Mat radiance;
    cv::createMergeDebevec()->process(images, radiance, times, response);
    RadianceEstimate estimate;
    radiance.convertTo(estimate.radiance, CV_32FC1);
    response.reshape(1, 256).convertTo(estimate.inverseResponse, CV_32FC1);
    return estimate;
}

} // namespace quadrobot::vision
