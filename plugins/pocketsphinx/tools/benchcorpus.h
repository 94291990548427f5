// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "speechcorpus.h"

namespace quadrobot::speech::corpus {

/// The benchmark / test material for a keyword set:
///  - keywords: each keyword from every standard voice, clean, with pink noise at 15 dB
///    SNR and at 10 dB SNR, 1.5 s apart;
///  - background: the conversation sentences from \a backgroundVoices voices, clean and at
///    15 dB SNR, followed by the real non-keyword recordings of shared/data/speech.
struct BenchCorpus {
    Stream keywords;
    Stream background;
};
std::optional<BenchCorpus> buildBenchCorpus(const QStringList &phrases,
                                            const QString &sharedDataDir, int backgroundVoices,
                                            QString *error);

} // namespace quadrobot::speech::corpus
