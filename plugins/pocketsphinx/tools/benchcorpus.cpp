// SPDX-License-Identifier: GPL-3.0-or-later
#include "benchcorpus.h"

#include "audiofile.h"

namespace quadrobot::speech::corpus {

namespace {
// Two noise levels: 15 dB is a quiet room with a fan, 10 dB a television in the room.
constexpr double kNoiseSnrDb[] = {15.0, 10.0};
// Gaps long enough that the decoder's 1 s match window never spans two keywords.
constexpr int kKeywordGapMs = 1500;
constexpr int kSentenceGapMs = 500;
} // namespace

std::optional<BenchCorpus> buildBenchCorpus(const QStringList &phrases,
                                            const QString &sharedDataDir, int backgroundVoices,
                                            QString *error) {
    BenchCorpus c;
    const auto voices = standardVoices();
    for (const Voice &v : voices) {
        for (const QString &phrase : phrases) {
            auto clip = synthesize(phrase, v, error);
            if (!clip)
                return std::nullopt;
            c.keywords.append(*clip, phrase, kKeywordGapMs);
            // The noise goes on through the pause before the word, as a fan or a television
            // in the room does: the detector must find the word in noise, not at the moment
            // the noise starts.
            auto padded = std::vector<std::int16_t>(kKeywordGapMs * kSampleRate / 1000, 0);
            padded.insert(padded.end(), clip->begin(), clip->end());
            for (double snr : kNoiseSnrDb) {
                auto noisy = addNoise(padded, snr, error);
                if (!noisy)
                    return std::nullopt;
                c.keywords.append(*noisy, phrase, 0, speechEnd(padded));
            }
        }
    }
    c.keywords.append(std::vector<std::int16_t>(kSampleRate, 0), {}, 0);
    const int nv = std::min<int>(backgroundVoices, static_cast<int>(voices.size()));
    for (int i = 0; i < nv; ++i) {
        for (const QString &s : conversationSentences()) {
            auto clip = synthesize(s, voices[i], error);
            if (!clip)
                return std::nullopt;
            c.background.append(*clip, {}, kSentenceGapMs);
            auto padded = std::vector<std::int16_t>(kSentenceGapMs * kSampleRate / 1000, 0);
            padded.insert(padded.end(), clip->begin(), clip->end());
            auto noisy = addNoise(padded, kNoiseSnrDb[0], error);
            if (!noisy)
                return std::nullopt;
            c.background.append(*noisy, {}, 0, speechEnd(padded));
        }
    }
    for (const QString &path : realNonKeywordRecordings(sharedDataDir)) {
        auto clip = readAudioFile(path, error);
        if (!clip)
            return std::nullopt;
        c.background.append(*clip, {}, kSentenceGapMs);
    }
    return c;
}

} // namespace quadrobot::speech::corpus
