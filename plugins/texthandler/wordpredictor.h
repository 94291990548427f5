// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "corpus.h"

#include <string>
#include <vector>

namespace quadrobot::textpred {

/// What the evaluation and the TextHandler ask of a prediction engine: the words to offer
/// for the word being typed, given up to cardinality-1 preceding words of the same sentence
/// (oldest first) and the letters typed of the current word (possibly none).
///
/// Calls for one word come in typing order (prefix "", "s", "su", ...), so an engine may
/// remember what it already offered for this word and the user passed over.
class WordPredictor {
public:
    virtual ~WordPredictor() = default;
    virtual std::vector<std::string> predict(const Sentence &context, const std::string &prefix,
                                             std::size_t count) = 0;
    /// The user committed \a sentence (online learning, thesis 2.3.2). Default: ignored.
    virtual void learnSentence(const Sentence &) {}
    /// A short name for tables ("quadrobot", "presage").
    virtual std::string name() const = 0;
};

/// Number of Unicode code points in a UTF-8 string (the thesis's "characters").
std::size_t utf8Length(const std::string &word);
/// The first \a chars code points of a UTF-8 string.
std::string utf8Prefix(const std::string &word, std::size_t chars);

} // namespace quadrobot::textpred
