// SPDX-License-Identifier: GPL-3.0-or-later
#include "thresholdtuner.h"

#include <algorithm>
#include <cmath>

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
                (t.hits.value(k.phrase) == best->hits.value(k.phrase) &&
                 t.exponent > best->exponent))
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

std::optional<ConfidenceChoice> chooseConfidence(const KeywordSpotter::Config &config,
                                                 const corpus::Stream &keywordSamples,
                                                 const corpus::Stream &background, QString *error) {
    KeywordSpotter::Config all = config;
    all.method = KeywordSpotter::Method::Verify;
    all.confidence.clear();
    all.defaultConfidence = -10; // every utterance the grammar can read as a keyword
    KeywordSpotter a;
    KeywordSpotter b;
    if (!a.open(all, error) || !b.open(all, error))
        return std::nullopt;
    const SpotterRun kwRun = runSpotter(a, keywordSamples.samples);
    const SpotterRun bgRun = runSpotter(b, background.samples);
    const SpotterScore kw = scoreRun(keywordSamples, kwRun);
    const SpotterScore bg = scoreRun(background, bgRun);
    ConfidenceChoice choice;
    for (const auto &k : config.keywords.keywords()) {
        ConfidenceChoice::PerKeyword pk;
        pk.samples = kw.keywordsPerKeyword.value(k.phrase);
        std::vector<double> hitScores;
        for (std::size_t i = 0; i < kwRun.fired.size(); ++i) {
            if (kwRun.fired[i].phrase != k.phrase)
                continue;
            if (kw.matched[i])
                hitScores.push_back(kwRun.fired[i].confidence);
            else
                pk.worstFalse = std::max(pk.worstFalse, kwRun.fired[i].confidence);
        }
        for (std::size_t i = 0; i < bgRun.fired.size(); ++i) {
            if (bgRun.fired[i].phrase == k.phrase)
                pk.worstFalse = std::max(pk.worstFalse, bgRun.fired[i].confidence);
        }
        pk.heardAtAll = static_cast<int>(hitScores.size());
        std::sort(hitScores.begin(), hitScores.end());
        const auto above = std::upper_bound(hitScores.begin(), hitScores.end(), pk.worstFalse);
        // Halfway to the weakest sample above every false command; with no sample above, just
        // above the worst false command (no hits, but no false command either).
        const double midpoint =
            above != hitScores.end() ? (pk.worstFalse + *above) / 2.0 : pk.worstFalse + 0.05;
        // Rounded up to the 0.01 the configuration keeps (confidenceText): rounding down
        // could let the worst false command back in.
        const double minimum = std::ceil(midpoint * 100.0 - 1e-9) / 100.0;
        pk.hits = static_cast<int>(hitScores.end() -
                                   std::lower_bound(hitScores.begin(), hitScores.end(), minimum));
        choice.chosen[k.phrase] = minimum;
        choice.perKeyword[k.phrase] = pk;
    }
    choice.verifyKeywords = scoreRun(keywordSamples, filterRun(kwRun, choice.chosen));
    choice.verifyBackground = scoreRun(background, filterRun(bgRun, choice.chosen));
    return choice;
}

} // namespace quadrobot::speech
