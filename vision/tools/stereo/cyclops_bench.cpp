// SPDX-License-Identifier: GPL-3.0-or-later
// cyclops_bench: per-stage time of Cyclops (thesis table 5.3) on one scene, one thread.
// Prints a Markdown table: median milliseconds of each stage over --repeat runs and its
// share of the total, per configuration, beside the thesis's percentages (Vintage, full size,
// Jetson TK1).
#include "quadrobot/vision/middlebury.h"
#include "quadrobot/vision/stereo_algorithm.h"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace quadrobot::vision;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char **argv) {
    std::string scenePath =
        std::string(QUADROBOT_DEFAULT_DATA) + "/middlebury2014/trainingQ/Vintage";
    std::vector<std::string> specs{"cyclops-thesis", "cyclops"};
    int repeat = 10;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--scene") {
            scenePath = argv[i + 1];
        } else if (arg == "--repeat") {
            repeat = std::max(1, std::stoi(argv[i + 1]));
        } else if (arg == "--algorithms") {
            specs.clear();
            std::istringstream in(argv[i + 1]);
            for (std::string s; std::getline(in, s, ',');)
                specs.push_back(s);
        } else {
            std::cerr << "usage: cyclops_bench [--scene DIR] [--repeat N] [--algorithms A,B]\n";
            return 2;
        }
    }
    if (argc % 2 == 0) {
        std::cerr << "usage: cyclops_bench [--scene DIR] [--repeat N] [--algorithms A,B]\n";
        return 2;
    }
    cv::setNumThreads(1);
    StereoScene scene;
    try {
        scene = loadStereoScene(scenePath);
    } catch (const std::exception &e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    std::cout << "scene " << scene.name << " " << scene.left.cols << "x" << scene.left.rows << ", "
              << repeat << " runs, 1 thread\n\n"
              << "| stage | thesis % (Vintage F, TK1) |";
    for (const auto &s : specs)
        std::cout << ' ' << s << " ms | % |";
    std::cout << "\n|---|---|";
    for (std::size_t i = 0; i < specs.size(); ++i)
        std::cout << "---|---|";
    std::cout << '\n';

    const char *names[] = {"MSER detection",        "Normalization", "Matching",
                           "Disparity computation", "Hole filling",  "total"};
    const double thesis[] = {50.18, 5.18, 0.81, 43.83, 0.0, 100.0};
    std::vector<std::vector<double>> columns;
    for (const auto &spec : specs) {
        std::unique_ptr<StereoAlgorithm> algorithm;
        try {
            algorithm = createStereoAlgorithm(spec, scene.numDisparities);
        } catch (const std::exception &e) {
            std::cerr << "error: " << e.what() << '\n';
            return 2;
        }
        std::vector<std::vector<double>> samples(6);
        for (int r = 0; r < repeat; ++r) {
            algorithm->compute(scene.left, scene.right);
            const CyclopsStageTimes *t = algorithm->stageTimes();
            if (!t) {
                std::cerr << "error: " << spec << " is not a Cyclops configuration\n";
                return 2;
            }
            const double v[] = {t->mser,      t->normalization, t->matching,
                                t->disparity, t->holeFilling,   t->total()};
            for (int k = 0; k < 6; ++k)
                samples[static_cast<std::size_t>(k)].push_back(v[k] * 1000.0);
        }
        std::vector<double> column;
        for (const auto &s : samples)
            column.push_back(median(s));
        columns.push_back(column);
    }
    for (int k = 0; k < 6; ++k) {
        char cell[64];
        std::snprintf(cell, sizeof cell, "%.2f", thesis[k]);
        std::cout << "| " << names[k] << " | " << cell << " |";
        for (const auto &c : columns) {
            const double total = c[5] > 0 ? c[5] : 1.0;
            std::snprintf(cell, sizeof cell, " %.2f | %.1f |", c[static_cast<std::size_t>(k)],
                          100.0 * c[static_cast<std::size_t>(k)] / total);
            std::cout << cell;
        }
        std::cout << '\n';
    }
    return 0;
}
