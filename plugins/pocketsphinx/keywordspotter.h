// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keywordtable.h"

#include <QMap>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

struct ps_decoder_s;

namespace quadrobot::speech {

/// Keyword spotting with PocketSphinx (thesis 3.5.5) over a 16 kHz sample stream: the
/// decoder's keyphrase search runs continuously and reports a keyword as soon as it has
/// been spoken, without waiting for the speaker to fall silent. Not thread-safe; one
/// instance per stream, fed from one thread.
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
    };
    struct Detection {
        const Keyword *keyword = nullptr; ///< points into Config::keywords
        std::int64_t keywordEndSample = 0; ///< where the decoder aligned the keyword's end
        std::int64_t reportedSample = 0;   ///< stream position when it was reported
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

private:
    std::vector<Detection> collect();
    void trackEnergy(const std::int16_t *samples, std::size_t count);
    bool silentBefore(std::int64_t startFrame) const;
    void restartUtterance();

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
