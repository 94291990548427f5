// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keywordtable.h"
#include "keywordtemplates.h"
#include "keywordverifier.h"

#include <QMap>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

struct ps_decoder_s;

namespace quadrobot::speech {

/// Keyword recognition with PocketSphinx (thesis 3.5.5) over a 16 kHz sample stream. Two
/// methods:
///  - Verify (default): the patient says a command on its own, so the stream is cut into
///    utterances by frame energy (speech after at least `isolationMs` of silence, ended by
///    `endSilenceMs` of silence, between `minSpeechMs` and `maxUtteranceMs` long); each
///    utterance is scored by KeywordVerifier (best keyword of a keywords-only grammar against a
///    free phone loop, per frame) and fires its keyword when that confidence reaches the
///    keyword's minimum. Speech inside a conversation is either too long, not preceded by a
///    pause, or explained much better by other phones than by the keyword.
///  - Enrolled: the same utterances, matched by dynamic time warping against this user's own
///    recordings of each keyword (KeywordTemplates, written by quadrobot-speech-train): fires
///    the nearest keyword when its distance is under the keyword's maximum and the next
///    keyword is at least `minMargin` farther away (speaker-dependent; docs/speech.md).
///  - Keyphrase: PocketSphinx's continuous keyphrase search with a threshold per keyword
///    (the first implementation; fires before the speaker pauses, but cannot tell "next"
///    from conversation with the stock en-us model, docs/speech.md).
/// Not thread-safe; one instance per stream, fed from one thread.
class KeywordSpotter {
public:
    enum class Method { Verify, Keyphrase, Enrolled };
    struct Config {
        QString acousticModel; ///< folder of the acoustic model; empty: Debian's en-us
        QString dictionary;    ///< pronunciation dictionary; empty: Debian's cmudict-en-us
        KeywordTable keywords;
        /// Extra words and their phones ("labas" -> "L AA B AH S"), e.g. Lithuanian
        /// keywords or object names missing from the dictionary.
        QMap<QString, QString> pronunciations;
        Method method = Method::Verify;
        /// Verify: minimum confidence per keyword (KeywordVerifier::Score::confidence, natural
        /// log per 10 ms frame); keywords missing here get defaultConfidence.
        QMap<QString, double> confidence;
        double defaultConfidence = -1.0;
        /// Keyphrase: frames (10 ms) the decoder waits for a better-scoring end of the keyword
        /// before reporting it. PocketSphinx's default is 10.
        int reportDelayFrames = 10;
        /// A keyword counts only if the speaker was silent for this long (ms) before it:
        /// commands are said on their own (thesis 3.5.5 splits speech into utterances at
        /// silence), so a keyword-like sound inside a sentence is not a command; longer than
        /// a comma pause ("Yes, okay.": 120..240 ms in espeak-ng). 0: off.
        int isolationMs = 300;
        /// Verify: silence (ms) that ends an utterance. Long enough to bridge the closure of
        /// a stop consonant inside the word ("ne-k-s-t", "o-K-ay": up to ~100 ms), short
        /// enough for the command to follow the word quickly (it is most of the latency).
        int endSilenceMs = 150;
        /// Verify: utterances with less speech than this (ms) are clicks or breaths.
        int minSpeechMs = 120;
        /// Verify: an utterance longer than this (ms) is a sentence, not a command: "next"
        /// and "ok" last 0.3..0.7 s even spoken slowly.
        int maxUtteranceMs = 1200;
        QString phoneModel; ///< verify: phonetic LM; empty: Debian's en-us-phone.lm.bin
        /// Enrolled: the template file; ignored when \a templates is set.
        QString templatesFile;
        /// Enrolled: templates already in memory (the benchmark, the speech-model tool).
        std::shared_ptr<const KeywordTemplates> templates;
        /// Enrolled: maximum DTW distance per keyword (TemplateMatcher units: mean Euclidean
        /// feature distance per aligned frame); keywords missing here get defaultMaxDistance.
        QMap<QString, double> maxDistance;
        double defaultMaxDistance = 0;
        /// Enrolled: the second-nearest keyword must be at least this much farther away.
        double minMargin = 0;
        /// Enrolled: a keyword fires only after this much silence (ms) after its last speech
        /// frame, and is dropped if speech starts again before (up to 20 ms of noise peaks
        /// allowed, as before the word): a command is said on its own, with a pause after it
        /// as before it. At most endSilenceMs: the utterance ends there and fires at once.
        int quietAfterMs = 250;
        /// Enrolled: do not match; keep each candidate utterance's features (takeCollected()),
        /// so that enrolment recordings are cut exactly as the live stream will be.
        bool collectOnly = false;
    };
    struct Detection {
        const Keyword *keyword = nullptr; ///< points into Config::keywords
        /// Stream sample where the keyword's speech ended (the decoder's alignment).
        std::int64_t keywordEndSample = 0;
        std::int64_t reportedSample = 0;     ///< stream position when it was reported
        std::int64_t keywordStartSample = 0; ///< start of the utterance / aligned keyword
        /// Verify: the utterance's confidence (see KeywordVerifier); keyphrase: 0.
        double confidence = 0;
        /// Enrolled: DTW distance to the keyword, and to the next-nearest keyword.
        double distance = 0;
        double secondDistance = 0;
        /// Enrolled: the word's length (10 ms feature frames, after the word trim).
        int frames = 0;
    };
    /// Enrolled, collectOnly: one candidate utterance.
    struct Collected {
        Features features;
        UtteranceAudio audio;         ///< what the features were computed from
        std::int64_t onsetSample = 0; ///< stream sample of its energy onset
        std::int64_t endSample = 0;   ///< end of its last speech frame
    };
    /// Enrolled, collectOnly: an utterance the segmenter heard but did not cut as a candidate,
    /// and why (the speech-model tool's recorder tells the therapist to repeat the take).
    struct Refused {
        enum class Reason { TooShort, TooLong, NotIsolated };
        Reason reason = Reason::TooShort;
        std::int64_t onsetSample = 0; ///< stream sample of its energy onset
        std::int64_t endSample = 0;   ///< end of its last speech frame
    };

    KeywordSpotter();
    ~KeywordSpotter();
    KeywordSpotter(const KeywordSpotter &) = delete;
    KeywordSpotter &operator=(const KeywordSpotter &) = delete;

    /// Loads the model and the keywords. Fails (with a message naming the model file or the
    /// keyword) when the model is missing or a keyword word has no pronunciation.
    bool open(const Config &config, QString *error);
    const Config &config() const { return m_config; }

    /// Decodes the next samples of the stream; returns the keywords recognised in them.
    std::vector<Detection> process(const std::int16_t *samples, std::size_t count);
    /// Ends the stream (end of file): reports a keyword still waiting for its delay / pause.
    std::vector<Detection> finish();

    /// Minimum confidence of \a phrase (Config::confidence or defaultConfidence).
    double minConfidence(const QString &phrase) const;
    /// Enrolled: maximum distance of \a phrase (Config::maxDistance or defaultMaxDistance).
    double maxDistance(const QString &phrase) const;
    /// Enrolled, collectOnly: the candidates cut so far (and forgets them).
    std::vector<Collected> takeCollected();
    /// Enrolled, collectOnly: the utterances refused so far (and forgets them).
    std::vector<Refused> takeRefused();
    /// Verify and enrolled: stream sample of the energy onset of the utterance being heard,
    /// or -1 between utterances.
    std::int64_t openOnsetSample() const;

    static QString defaultAcousticModel();
    static QString defaultDictionary();
    static QString defaultPhoneModel();

private:
    std::vector<Detection> collect();
    void trackEnergy(const std::int16_t *samples, std::size_t count);
    bool silentBefore(std::int64_t startFrame) const;
    bool quietBefore(std::int64_t onsetFrame) const;
    void restartUtterance();
    /// Verify: per frame, grows or ends the current utterance.
    void segmentFrame(bool speech);
    void endSegment();
    bool openEnrolled(QString *error);
    void resetStream();
    /// Enrolled: features of the utterance [onset, last] (10 ms frames), cut from the stream
    /// samples [from, to), matched against the templates.
    void matchSegment(std::int64_t from, std::int64_t to, std::int64_t onset, std::int64_t last);
    /// Energy onset (10 ms frame) of the speech run that contains \a frame, bridging pauses
    /// shorter than endSilenceMs.
    std::int64_t onsetOf(std::int64_t frame) const;

    Config m_config;
    ps_decoder_s *m_ps = nullptr; ///< keyphrase search (Method::Keyphrase)
    std::unique_ptr<KeywordVerifier> m_verifier;
    std::unique_ptr<MfccExtractor> m_mfcc;            ///< enrolled
    std::shared_ptr<const KeywordTemplates> m_templates; ///< enrolled
    std::vector<Collected> m_collected;
    std::vector<Refused> m_refused;
    std::int64_t m_position = 0;       ///< samples fed so far
    std::int64_t m_uttStartSample = 0; ///< stream position of the current utterance start
    // Per-10 ms-frame speech flags of the last seconds, for the isolation check.
    std::vector<std::int16_t> m_partialFrame;
    std::vector<bool> m_speechFrames; ///< ring buffer indexed by frame % size
    std::int64_t m_frames = 0;        ///< complete frames seen
    std::vector<double> m_recentDb;   ///< frame levels (dBFS) of the last second, ring buffer
    double m_floorDb = 0;
    bool m_floorInit = false;
    // Verify: the current utterance and the audio it is cut from.
    std::vector<std::int16_t> m_history; ///< the last seconds of audio
    std::int64_t m_historyStart = 0;     ///< stream position of m_history[0]
    std::int64_t m_segOnset = -1;        ///< first speech frame, -1: no utterance
    std::int64_t m_segLast = -1;         ///< last speech frame
    bool m_segIsolated = false;
    std::vector<Detection> m_ready; ///< recognised, reported at the end of the block
    /// Enrolled: recognised, waiting for quietAfterMs of silence after its last speech frame.
    std::optional<Detection> m_pending;
    std::int64_t m_pendingLast = 0; ///< its last speech frame
    int m_pendingLoud = 0;          ///< speech frames heard since
};

} // namespace quadrobot::speech
