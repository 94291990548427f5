// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keywordspotter.h"
#include "speechcorpus.h"

#include <QMap>

#include <vector>

namespace quadrobot::speech {

/// Decodes a stream block by block as a microphone would deliver it and scores the
/// commands against the stream's marks (used by the tests, the benchmark and the
/// speech-model tool alike, so the three report the same numbers).
struct SpotterRun {
    struct Fired {
        QString phrase;
        std::int64_t reportedSample = 0;
        std::int64_t keywordEndSample = 0; ///< the spotter's keyword end (keyword_end_ms)
        double computeMs = 0;              ///< decoder time spent on the block that fired it
        double confidence = 0;             ///< verify: the utterance's confidence
        double distance = 0;               ///< enrolled: DTW distance to the keyword
        double secondDistance = 0;         ///< enrolled: to the next-nearest keyword
        int frames = 0;                    ///< enrolled: the word's feature frames (10 ms)
    };
    std::vector<Fired> fired;
    double audioSeconds = 0;
    double cpuSeconds = 0; ///< thread CPU time spent in the decoder
};

/// Feeds \a stream in \a blockMs blocks (20 ms: a typical capture period).
SpotterRun runSpotter(KeywordSpotter &spotter, const std::vector<std::int16_t> &stream,
                      int blockMs = 20);

struct SpotterScore {
    int keywords = 0;      ///< keyword marks in the stream
    int hits = 0;          ///< of them, recognised as that keyword in time
    int falseCommands = 0; ///< commands with no matching keyword (wrong word, duplicate, none)
    std::vector<double> latenciesMs; ///< end of keyword -> command, per hit
    QMap<QString, int> hitsPerKeyword;
    QMap<QString, int> keywordsPerKeyword;
    QMap<QString, int> falsePerKeyword; ///< false commands by the keyword that fired
    std::vector<bool> matched;          ///< per command of the run: it was a hit
    double hitRate() const { return keywords ? double(hits) / keywords : 0.0; }
};

/// A command matches a keyword mark of the same phrase when it is reported between the
/// start of the clip and \a toleranceMs after the end of its speech.
SpotterScore scoreRun(const corpus::Stream &stream, const SpotterRun &run,
                      double toleranceMs = 1000);

/// \a run without the commands whose confidence is below their keyword's minimum in
/// \a minimum (keywords missing there keep every command): scores a run made with every
/// minimum at -10 for any set of minimums without decoding again.
SpotterRun filterRun(const SpotterRun &run, const QMap<QString, double> &minimum);

double percentile(std::vector<double> values, double p);

} // namespace quadrobot::speech
