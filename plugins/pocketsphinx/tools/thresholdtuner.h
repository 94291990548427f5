// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "spottereval.h"

namespace quadrobot::speech {

/// The speech-model tool's choice (thesis 3.5.5 "training tool"): for every keyword the
/// threshold that gives the most hits on this user's keyword samples with zero false
/// commands on this user's non-keyword speech.
struct ThresholdChoice {
    struct Trial {
        double exponent = 0;
        QMap<QString, int> hits;
        QMap<QString, int> falseCommands; ///< on the background and on other keywords' samples
    };
    std::vector<Trial> trials;
    KeywordTable chosen;         ///< the keyword table with the chosen thresholds
    QStringList unsafe;          ///< keywords that gave false commands at every threshold
    SpotterScore verifyKeywords; ///< the chosen table on the keyword samples
    SpotterScore verifyBackground;
};

/// Tries every exponent of \a grid for all keywords at once (a keyword's detections barely
/// depend on the others' thresholds), picks per keyword, then decodes both streams again
/// with the chosen table to verify.
std::optional<ThresholdChoice> chooseThresholds(const KeywordSpotter::Config &config,
                                                const corpus::Stream &keywordSamples,
                                                const corpus::Stream &background,
                                                const std::vector<double> &grid, QString *error);

/// The speech-model tool's choice for Method::Verify: every utterance of both streams is
/// scored once; per keyword the minimum confidence lies halfway between the best-scoring false
/// command of that keyword (on the non-keyword speech and on the other keywords' samples) and
/// the next keyword sample above it: the most hits with zero false commands, with the widest
/// margin on both sides.
struct ConfidenceChoice {
    struct PerKeyword {
        int samples = 0;
        int hits = 0;            ///< samples at or above the chosen minimum
        double worstFalse = -10; ///< highest confidence of a false command (-10: none)
        int heardAtAll = 0;      ///< samples the grammar recognised as this keyword
    };
    QMap<QString, PerKeyword> perKeyword;
    QMap<QString, double> chosen;
    SpotterScore verifyKeywords; ///< the chosen minimums on the keyword samples
    SpotterScore verifyBackground;
};
std::optional<ConfidenceChoice> chooseConfidence(const KeywordSpotter::Config &config,
                                                 const corpus::Stream &keywordSamples,
                                                 const corpus::Stream &background, QString *error);

/// The default grid: 1e-60 .. 1e-5 in steps of 5 decades, then 1e-4 .. 1e0 by decades
/// (single short words need the strict end, long phrases the permissive one).
std::vector<double> defaultThresholdGrid();

} // namespace quadrobot::speech
