// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keywordtable.h"

#include <QMap>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

struct ps_decoder_s;

namespace quadrobot::speech {

/// Adds the words missing from the decoder's dictionary ("labas" -> "L AA B AH S"); a word
/// already there keeps its dictionary phones. False (with *error naming the word) when the
/// phones are not phones of the model.
bool addPronunciations(ps_decoder_s *ps, const QMap<QString, QString> &pronunciations,
                       QString *error);

/// Keyword verification by likelihood ratio (the standard confidence measure of keyword
/// verification): one short utterance is decoded twice, with a grammar that holds only the
/// keywords ("next | ok", silence and noise fillers around them) and with a free phone loop
/// (PocketSphinx allphone search with the en-us phone bigram). The keyword's path score minus
/// the phone loop's, per 10 ms frame of speech, says how much better the best keyword explains
/// the sound than any phone sequence does: near 0 for the keyword, strongly negative for other
/// words ("text", "you", "then"), whatever the overall loudness or voice.
/// Not thread-safe; one instance per stream.
class KeywordVerifier {
public:
    struct Score {
        const Keyword *keyword = nullptr; ///< the grammar's best keyword (points into the table)
        /// (keyword path score − phone-loop score) / speech frames, in natural-log units per
        /// 10 ms frame; 0 = as good as the best phone sequence, more negative = worse.
        double confidence = 0;
        /// Segment sample where the keyword ends (the grammar's alignment).
        std::int64_t keywordEndSample = 0;
    };

    KeywordVerifier();
    ~KeywordVerifier();
    KeywordVerifier(const KeywordVerifier &) = delete;
    KeywordVerifier &operator=(const KeywordVerifier &) = delete;

    /// Loads the acoustic model twice (keyword grammar, phone loop). \a phoneModel: the
    /// phonetic language model (Debian's en-us-phone.lm.bin). Fails naming the file or the
    /// word at fault.
    bool open(const QString &acousticModel, const QString &dictionary, const QString &phoneModel,
              const QMap<QString, QString> &pronunciations, const KeywordTable &keywords,
              QString *error);

    /// Scores one utterance (16 kHz samples, some silence before and after the speech);
    /// \a speechFrames: its 10 ms frames of speech, the normaliser. Nothing when the grammar
    /// finds no keyword at all.
    std::optional<Score> score(const std::int16_t *samples, std::size_t count, int speechFrames);

private:
    ps_decoder_s *m_keywordDecoder = nullptr;
    ps_decoder_s *m_phoneDecoder = nullptr;
    const KeywordTable *m_table = nullptr;
    double m_lnPerUnit = 0; ///< natural log per PocketSphinx log-score unit
};

} // namespace quadrobot::speech
