// SPDX-License-Identifier: GPL-3.0-or-later
#include "thresholdtuner.h"

namespace quadrobot::speech {

std::vector<double> defaultThresholdGrid() {
    std::vector<double> g;
    for (int e = -60; e <= -5; e += 5)
        g.push_back(e);
    for (int e = -4; e <= 0; ++e)
        g.push_back(e);
    return g;
}

std::optional<ThresholdChoice> chooseThresholds(const KeywordSpotter::Config &config,
                                                const corpus::Stream &keywordSamples,
                                                const corpus::Stream &background,
                                                const std::vector<double> &grid, QString *error) {
    ThresholdChoice choice;
    for (double e : grid) {
        KeywordSpotter::Config c = config;
        for (const auto &k : config.keywords.keywords())
            c.keywords.setThreshold(k.phrase, e);
        KeywordSpotter a;
        KeywordSpotter b;
        if (!a.open(c, error) || !b.open(c, error))
            return std::nullopt;
        const SpotterScore kw = scoreRun(keywordSamples, runSpotter(a, keywordSamples.samples));
        const SpotterScore bg = scoreRun(background, runSpotter(b, background.samples));
        ThresholdChoice::Trial t;
        t.exponent = e;
        for (const auto &k : config.keywords.keywords()) {
            t.hits[k.phrase] = kw.hitsPerKeyword.value(k.phrase);
            t.falseCommands[k.phrase] =
                kw.falsePerKeyword.value(k.phrase) + bg.falsePerKeyword.value(k.phrase);
        }
        choice.trials.push_back(t);
    }
    choice.chosen = config.keywords;
    for (const auto &k : config.keywords.keywords()) {
        const ThresholdChoice::Trial *best = nullptr;
        for (const auto &t : choice.trials) {
            if (t.falseCommands.value(k.phrase) != 0)
                continue;
            // More hits wins; on a tie the stricter (higher) exponent, which keeps a margin
            // against speech the samples did not cover.
            if (!best || t.hits.value(k.phrase) > best->hits.value(k.phrase) ||
                (t.hits.value(k.phrase) == best->hits.value(k.phrase) && t.exponent > best->exponent))
                best = &t;
        }
        if (!best) {
            choice.unsafe << k.phrase;
            choice.chosen.setThreshold(k.phrase, grid.empty() ? 0.0 : grid.back());
        } else {
            choice.chosen.setThreshold(k.phrase, best->exponent);
        }
    }
    KeywordSpotter::Config c = config;
    c.keywords = choice.chosen;
    KeywordSpotter a;
    KeywordSpotter b;
    if (!a.open(c, error) || !b.open(c, error))
        return std::nullopt;
    choice.verifyKeywords = scoreRun(keywordSamples, runSpotter(a, keywordSamples.samples));
    choice.verifyBackground = scoreRun(background, runSpotter(b, background.samples));
    return choice;
}

} // namespace quadrobot::speech
