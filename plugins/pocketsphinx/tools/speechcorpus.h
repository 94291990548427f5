// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::speech {

/// Test and benchmark speech, synthesised at run time with espeak-ng and mixed with sox,
/// so that no recording of a keyword has to be stored (design.md: "WAV audio, espeak-ng can
/// synthesise it, into PocketSphinx").
namespace corpus {

/// Whether espeak-ng and sox are on PATH (tests skip, naming the missing one, if not).
bool toolsAvailable(QString *missing);

/// One synthetic speaker: espeak-ng voice and rate (words per minute).
struct Voice {
    QString name;  ///< espeak-ng voice ("en-us", "en-gb", "en-us+f3")
    int wpm = 160; ///< espeak-ng -s
    int pitch = 50; ///< espeak-ng -p (0..99; 50 is espeak-ng's default)
};
/// The speakers the tests and the benchmark use: American, British, Scottish and Caribbean
/// English, male and female variants, slow to brisk.
QList<Voice> standardVoices();
/// Voices that never take part in tuning: Received Pronunciation, New York, Lancashire, West
/// Midlands, and the Klatt-synthesiser variants (a different kind of synthetic voice).
QList<Voice> heldOutVoices();
/// Voices of the fresh validation set (docs/speech.md, session 5): base voice + variant
/// combinations used by neither standardVoices() nor heldOutVoices(), chosen after the enrolled
/// method's rules were fixed and never used to design or tune anything.
QList<Voice> freshVoices();
/// Voices of the second fresh set (docs/speech.md, session 5): base + variant combinations in
/// no other set, chosen before the set was first run; judged once, nothing tuned on it.
QList<Voice> fresh2Voices();
/// Voices of the third fresh set (docs/speech.md, session 6), written before any change of
/// that session was tried; judged once at its end.
QList<Voice> fresh3Voices();
/// Voices of the fourth fresh set (session 6), written after fresh3 was judged and before any
/// change made on what fresh3 showed; judged once at the session's end.
QList<Voice> fresh4Voices();

/// Speaks \a text as 16 kHz mono samples (espeak-ng, resampled with sox).
std::optional<std::vector<std::int16_t>> synthesize(const QString &text, const Voice &voice,
                                                    QString *error);

/// Adds pink noise at \a snrDb below the speech level (RMS of the frames above -50 dBFS),
/// generated and mixed by sox. Same length as the input.
std::optional<std::vector<std::int16_t>>
addNoise(const std::vector<std::int16_t> &speech, double snrDb, QString *error,
         const QString &colour = QStringLiteral("pinknoise"));

/// Noise of \a colour (sox synth: whitenoise, pinknoise, brownnoise), \a seconds long, the same
/// samples on every run (sox -R): material built from it is reproducible.
std::optional<std::vector<std::int16_t>> repeatableNoise(const QString &colour, double seconds,
                                                         QString *error);
/// \a speech plus \a noise[offset...] scaled to \a snrDb below the speech level (as addNoise;
/// the noise wraps around).
std::vector<std::int16_t> mixNoise(const std::vector<std::int16_t> &speech,
                                   const std::vector<std::int16_t> &noise, std::size_t offset,
                                   double snrDb);

/// Index one past the last sample louder than -40 dBFS in 10 ms frames: where the spoken
/// word ends inside a synthesised clip (espeak-ng pads with silence).
std::int64_t speechEnd(const std::vector<std::int16_t> &clip);

/// A stream of clips separated by silence, with where each keyword ends.
struct Stream {
    struct Mark {
        QString phrase;         ///< keyword, or empty for non-keyword material
        std::int64_t begin = 0; ///< first sample of the clip
        std::int64_t end = 0;   ///< end of its speech (speechEnd)
    };
    std::vector<std::int16_t> samples;
    std::vector<Mark> marks;
    /// \a speechEndInClip: where the speech ends inside \a clip (default: speechEnd(clip);
    /// give the clean clip's value for a noisy copy, whose noise never falls silent).
    void append(const std::vector<std::int16_t> &clip, const QString &phrase, int gapMs,
                std::int64_t speechEndInClip = -1);
    double minutes() const;
};

/// Conversation between a patient and a caregiver that contains none of "next", "ok",
/// "okay": the material on which no command may fire.
QStringList conversationSentences();
/// Other conversation for held-out material: sentences never used in tuning, with near
/// misses ("text", "neck", "oak", "hockey") and the keywords inside running speech ("next
/// week", "is it okay if"): a keyword in a sentence is conversation, not a command.
QStringList heldOutSentences();
/// Conversation of the fresh validation set: sentences in no other set, with near misses
/// ("nest", "soaking", "croquet") and "next"/"okay" inside running speech.
QStringList freshSentences();
/// Conversation of the second fresh set: sentences in no other set, with "okay", "next" and
/// "text" at the start, inside and at the end of running speech.
QStringList fresh2Sentences();
/// Conversation of the third fresh set (session 6): "next", "okay" and near misses ("neck")
/// at the start, inside and at the end of sentences, none of them in another set.
QStringList fresh3Sentences();
/// Conversation of the fourth fresh set (session 6), in no other set.
QStringList fresh4Sentences();

/// The real recordings in shared/data/speech that contain no keyword (PocketSphinx's
/// test audio: "go forward ten meters", digits, the cards and "forever" sentences).
QStringList realNonKeywordRecordings(const QString &sharedDataDir);

} // namespace corpus
} // namespace quadrobot::speech
