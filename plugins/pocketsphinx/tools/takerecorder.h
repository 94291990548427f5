// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keywordspotter.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::speech {

/// Guided recording of a user's enrolment takes (quadrobot-speech-train --record): listens
/// to a 16 kHz stream (microphone or file), cuts it into utterances with the live plugin's own
/// segmenter (KeywordSpotter, method enrolled, collectOnly: the cut enrol() makes of every
/// recording), and writes each utterance that would be a usable take as a WAV file NN.wav in
/// the keyword's folder: the word with the room's pause before it (≥ the handler's isolation)
/// and after it. Keywords are recorded in turn, \a takes each. Every utterance heard gets an
/// Event, so that the therapist knows what to repeat. Not thread-safe; feed from one thread.
class TakeRecorder {
public:
    struct Target {
        QString phrase; ///< keyword
        QString folder; ///< its takes' folder (created with the first take)
    };
    struct Event {
        enum class Kind {
            Kept,         ///< written as \a file
            TooShort,     ///< less speech than the handler's minimum (a click, a breath)
            TooLong,      ///< longer than the handler's maxUtterance: a sentence
            NotIsolated,  ///< no pause (isolation ms) before it
            NoPauseAfter, ///< more speech within quietAfter ms after it
            UnlikeOthers  ///< much longer or shorter than the takes kept so far
        };
        Kind kind = Kind::Kept;
        QString phrase;       ///< the keyword being recorded when it was heard
        int take = 0;         ///< Kept: take number in this run (1..takes)
        QString file;         ///< Kept: the file written
        double atSeconds = 0; ///< stream time of the utterance's onset (s)
        double speechMs = 0;  ///< its speech, onset to last speech frame (ms)
        double beforeMs = 0;  ///< Kept: room before the word in the file (ms)
        double afterMs = 0;   ///< Kept: room after the word in the file (ms)
        double medianMs = 0;  ///< UnlikeOthers: median speech of the takes kept so far (ms)
    };

    /// \a handler: the PocketSphinx handler's settings (isolation, endSilence, minimum and
    /// maximum utterance, quietAfter); \a targets in recording order. Finds the number after
    /// the highest existing NN.wav of each folder (existing takes are never replaced).
    bool open(const KeywordSpotter::Config &handler, std::vector<Target> targets, int takes,
              QString *error);
    /// The keyword being recorded now, or nothing when every take is done.
    const Target *current() const;
    /// The current take number (1..takes).
    int currentTake() const { return m_kept + 1; }
    int takes() const { return m_takes; }
    bool done() const { return current() == nullptr; }
    /// The number the next take of \a folder's keyword gets (its file NN.wav).
    int nextNumber(std::size_t target) const { return m_next[target]; }
    /// Takes of \a target written in this run.
    int kept(std::size_t target) const { return m_keptOf[target]; }

    /// Feeds the next samples; returns what happened to the utterances that ended in them.
    /// Returns nothing and sets *error when a take cannot be written.
    std::optional<std::vector<Event>> process(const std::int16_t *samples, std::size_t count,
                                              QString *error);
    /// The stream ended (end of file): the utterance being heard is judged as it is.
    std::optional<std::vector<Event>> finish(QString *error);

    /// Noise peaks (at most 20 ms of speech) heard and ignored: not utterances.
    int noisePeaks() const { return m_noisePeaks; }

private:
    struct Pending {
        std::int64_t onset = 0;
        std::int64_t end = 0;
        std::int64_t from = 0;       ///< first sample of the take (onset - pause before)
        std::int64_t nextOnset = -1; ///< onset of the next utterance, -1: none yet
    };
    bool handleSegments(std::vector<Event> &out, QString *error);
    bool settle(std::vector<Event> &out, bool atEnd, QString *error);
    bool writeTake(const Pending &p, std::int64_t to, std::vector<Event> &out, QString *error);
    Event eventAt(Event::Kind kind, std::int64_t onset, std::int64_t end) const;

    KeywordSpotter m_spotter;
    KeywordSpotter::Config m_config;
    std::vector<Target> m_targets;
    std::vector<int> m_next;      ///< per target, the number of its next file
    std::vector<int> m_keptOf;    ///< per target, takes written in this run
    std::vector<double> m_keptMs; ///< speech (ms) of the current target's takes in this run
    std::size_t m_target = 0;
    int m_kept = 0; ///< takes kept of the current target
    int m_takes = 0;
    std::int64_t m_before = 0;         ///< samples of room before the word in a take
    std::int64_t m_after = 0;          ///< samples of room after the word in a take
    std::vector<std::int16_t> m_audio; ///< the last seconds of the stream
    std::int64_t m_audioStart = 0;     ///< stream position of m_audio[0]
    std::int64_t m_position = 0;
    std::int64_t m_lastSpeechEnd = 0; ///< end of the last utterance heard (not noise peaks)
    std::optional<Pending> m_pending;
    int m_noisePeaks = 0;
};

} // namespace quadrobot::speech
