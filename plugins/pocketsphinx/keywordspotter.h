// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keywordtable.h"

#include <QMap>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

struct ps_decoder_s;

namespace quadrobot::speech {

/// Keyword spotting with PocketSphinx (thesis 3.5.5) over a 16 kHz sample stream, in two
/// passes:
///  1. the keyphrase search runs continuously and proposes a keyword as soon as it has been
///     spoken (a permissive per-keyword threshold: it hears nearly every keyword, and many
///     keyword-like sounds in conversation);
///  2. verification: the proposed utterance (from the silence before the keyword to the
///     silence after it) is decoded with the full en-us language model, fed block by block
///     while the keyword is still ending; the command fires once `endSilenceMs` of silence
///     follow the keyword and the utterance decodes to the keyword alone. A keyword inside a
///     sentence, or a word the language model prefers ("text", "nest"), gives no command.
/// Not thread-safe; one instance per stream, fed from one thread.
class KeywordSpotter {
public:
    struct Config {
        QString acousticModel; ///< folder of the acoustic model; empty: Debian's en-us
        QString dictionary;    ///< pronunciation dictionary; empty: Debian's cmudict-en-us
        KeywordTable keywords;
        /// Extra words and their phones ("labas" -> "L AA B AH S"), e.g. Lithuanian
        /// keywords or object names missing from the dictionary.
        QMap<QString, QString> pronunciations;
        /// Frames (10 ms) the decoder waits for a better-scoring end of the keyword before
        /// reporting it. PocketSphinx's default is 10; shorter fires sooner but may cut a
        /// keyword that shares its start with a longer word.
        int reportDelayFrames = 10;
        /// A keyword counts only if the speaker was silent for this long (ms) before it:
        /// commands are said on their own (thesis 3.5.5 splits speech into utterances at
        /// silence), so a keyword-like sound inside a sentence is not a command. 0: off.
        int isolationMs = 250;
        /// Second pass with the full language model (see the class comment). Off (default):
        /// every keyphrase detection that opens an utterance is a command, at once. Measured
        /// on the benchmark, the en-us language model rarely decodes the synthetic "next" /
        /// "ok" as the keyword alone, so it loses more hits than it saves (docs/speech.md).
        bool verify = false;
        /// Silence (ms) after the keyword that ends a command utterance. Short enough to fire
        /// soon after the keyword, long enough to see that no other word follows: a stop
        /// consonant ("ne-k-s-t", "o-K-ay") has closures of up to ~100 ms.
        int endSilenceMs = 150;
        /// An utterance still going on this long (ms) after the keyword's start is a sentence,
        /// not a command: "next" is ~0.4 s, a two-word phrase ~0.8 s.
        int maxUtteranceMs = 1500;
        QString languageModel; ///< verification language model; empty: Debian's en-us
    };
    struct Detection {
        const Keyword *keyword = nullptr; ///< points into Config::keywords
        /// Stream sample where the keyword's speech ended: the verification pass's alignment
        /// (first pass only: the keyphrase search's alignment).
        std::int64_t keywordEndSample = 0;
        std::int64_t reportedSample = 0;   ///< stream position when it was reported
        std::int64_t keywordStartSample = 0; ///< the first pass's alignment of its start
    };

    KeywordSpotter();
    ~KeywordSpotter();
    KeywordSpotter(const KeywordSpotter &) = delete;
    KeywordSpotter &operator=(const KeywordSpotter &) = delete;

    /// Loads the model and the keywords. Fails (with a message naming the model file or the
    /// keyword) when the model is missing or a keyword word has no pronunciation.
    bool open(const Config &config, QString *error);
    const Config &config() const { return m_config; }

    /// Decodes the next samples of the stream; returns the keywords that ended in them.
    std::vector<Detection> process(const std::int16_t *samples, std::size_t count);
    /// Ends the stream (end of file): reports a keyword still waiting for its delay.
    std::vector<Detection> finish();

    static QString defaultAcousticModel();
    static QString defaultDictionary();
    static QString defaultLanguageModel();

private:
    std::vector<Detection> collect();
    void trackEnergy(const std::int16_t *samples, std::size_t count);
    bool silentBefore(std::int64_t startFrame) const;
    void restartUtterance();
    /// Second pass: starts decoding the candidate's utterance with the language model.
    void beginVerification(const Detection &candidate, std::int64_t startFrame);
    /// Feeds the newest block to a running verification; returns an accepted command when
    /// the utterance has ended (or nothing: still running, or rejected).
    std::vector<Detection> advanceVerification(const std::int16_t *samples, std::size_t count,
                                               bool endOfStream);
    std::optional<Detection> finishVerification();
    bool addPronunciations(ps_decoder_s *ps, QString *error);
    std::int64_t lastSpeechFrame() const;

    /// Energy onset (10 ms frame) of the speech run that contains \a frame, bridging pauses
    /// shorter than endSilenceMs.
    std::int64_t onsetOf(std::int64_t frame) const;
    void feedVerifier(std::int64_t upToSample);

    struct Pending {
        Detection detection;
        std::int64_t startSample = 0; ///< first sample given to the verifier
        std::int64_t fedUntil = 0;    ///< stream sample up to which the verifier has audio
        std::int64_t keywordStartFrame = 0;
        std::int64_t keywordEndFrame = 0;
    };
    ps_decoder_s *m_lm = nullptr; ///< verification decoder (full language model)
    std::optional<Pending> m_pending;
    std::vector<std::int16_t> m_history; ///< the last seconds of audio, for the verifier
    std::int64_t m_historyStart = 0;     ///< stream position of m_history[0]

    Config m_config;
    ps_decoder_s *m_ps = nullptr;
    std::int64_t m_position = 0;       ///< samples fed so far
    std::int64_t m_uttStartSample = 0; ///< stream position of the current utterance start
    // Per-10 ms-frame speech flags of the last seconds, for the isolation check.
    std::vector<std::int16_t> m_partialFrame;
    std::vector<bool> m_speechFrames; ///< ring buffer indexed by frame % size
    std::int64_t m_frames = 0;        ///< complete frames seen
    double m_floorDb = 0;
    bool m_floorInit = false;
};

} // namespace quadrobot::speech
