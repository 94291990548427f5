// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "speechcorpus.h"

namespace quadrobot::speech::corpus {

/// Which material: parameters are picked on Tuning and judged on HeldOut, which shares no
/// voice, noise colour or sentence with it (honest tuning: docs/speech.md, session 3).
enum class CorpusSet {
    /// keywords from the standard voices, clean and in pink noise at 15 and 10 dB SNR;
    /// conversation sentences from \a backgroundVoices standard voices, clean and at 15 dB.
    Tuning,
    /// keywords from heldOutVoices(), clean, in brown noise at 12 dB and white noise at 18 dB;
    /// the held-out sentences (some with "next"/"okay" inside running speech) from
    /// \a backgroundVoices held-out voices, clean and in brown noise at 12 dB; then the real
    /// non-keyword recordings of shared/data/speech.
    HeldOut,
    /// the previous sessions' mix: Tuning plus the real recordings.
    Combined,
};

/// The benchmark / test material for a keyword set: each keyword once per voice and noise
/// condition, 1.5 s apart; non-keyword speech 0.5 s apart.
struct BenchCorpus {
    Stream keywords;
    Stream background;
};
std::optional<BenchCorpus> buildBenchCorpus(const QStringList &phrases,
                                            const QString &sharedDataDir, int backgroundVoices,
                                            QString *error, CorpusSet set = CorpusSet::Combined);

/// Builds the corpus, or reads it from \a cacheDir when an earlier run saved it there (same
/// phrases, set and voices; espeak-ng and sox take minutes on a loaded machine). Empty
/// \a cacheDir: always build.
std::optional<BenchCorpus> cachedBenchCorpus(const QStringList &phrases,
                                             const QString &sharedDataDir, int backgroundVoices,
                                             CorpusSet set, const QString &cacheDir,
                                             QString *error);

/// Writes \a s as BASE.wav + BASE.marks (the benchmark cache).
bool saveStream(const Stream &s, const QString &base, QString *error);
/// Reads what saveStream() wrote; nothing when BASE.marks is missing.
std::optional<Stream> loadStream(const QString &base, QString *error);

} // namespace quadrobot::speech::corpus
