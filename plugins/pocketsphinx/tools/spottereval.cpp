// SPDX-License-Identifier: GPL-3.0-or-later
#include "spottereval.h"

#include "audiofile.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace quadrobot::speech {

namespace {
double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}
} // namespace

SpotterRun runSpotter(KeywordSpotter &spotter, const std::vector<std::int16_t> &stream,
                      int blockMs) {
    SpotterRun run;
    const auto block = static_cast<std::size_t>(blockMs) * kSampleRate / 1000;
    const double cpu0 = threadCpuSeconds();
    for (std::size_t i = 0; i < stream.size(); i += block) {
        const std::size_t n = std::min(block, stream.size() - i);
        const auto t0 = std::chrono::steady_clock::now();
        const auto found = spotter.process(stream.data() + i, n);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        for (const auto &d : found)
            run.fired.push_back(
                {d.keyword->phrase, d.reportedSample, d.keywordEndSample, ms, d.confidence,
                                  d.distance, d.secondDistance, d.frames});
    }
    for (const auto &d : spotter.finish())
        run.fired.push_back(
            {d.keyword->phrase, d.reportedSample, d.keywordEndSample, 0.0, d.confidence,
                                  d.distance, d.secondDistance, d.frames});
    run.cpuSeconds = threadCpuSeconds() - cpu0;
    run.audioSeconds = static_cast<double>(stream.size()) / kSampleRate;
    return run;
}

SpotterScore scoreRun(const corpus::Stream &stream, const SpotterRun &run, double toleranceMs) {
    SpotterScore s;
    const auto tolerance = static_cast<std::int64_t>(toleranceMs * kSampleRate / 1000);
    std::vector<bool> used(run.fired.size(), false);
    for (const auto &m : stream.marks) {
        if (m.phrase.isEmpty())
            continue;
        ++s.keywords;
        ++s.keywordsPerKeyword[m.phrase];
        s.hitsPerKeyword[m.phrase] += 0;
        for (std::size_t i = 0; i < run.fired.size(); ++i) {
            const auto &f = run.fired[i];
            if (used[i] || f.phrase != m.phrase || f.reportedSample < m.begin ||
                f.reportedSample > m.end + tolerance)
                continue;
            used[i] = true;
            ++s.hits;
            ++s.hitsPerKeyword[m.phrase];
            s.latenciesMs.push_back(samplesToMs(f.reportedSample - m.end) + f.computeMs);
            break;
        }
    }
    s.matched = used;
    for (std::size_t i = 0; i < run.fired.size(); ++i) {
        if (!used[i]) {
            ++s.falseCommands;
            ++s.falsePerKeyword[run.fired[i].phrase];
        }
    }
    return s;
}

SpotterRun filterRun(const SpotterRun &run, const QMap<QString, double> &minimum) {
    SpotterRun out = run;
    out.fired.clear();
    for (const auto &f : run.fired) {
        if (!minimum.contains(f.phrase) || f.confidence >= minimum.value(f.phrase))
            out.fired.push_back(f);
    }
    return out;
}

double percentile(std::vector<double> values, double p) {
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const double pos = p / 100.0 * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (pos - static_cast<double>(lo));
}

} // namespace quadrobot::speech
