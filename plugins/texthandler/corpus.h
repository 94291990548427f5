// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <vector>

namespace quadrobot::textpred {

/// One sentence as lowercase UTF-8 words, in typing order.
using Sentence = std::vector<std::string>;

/// Splits \a text into lowercase words. A word is a run of letters, digits and inner
/// apostrophes ("don't"); everything else separates words. Unicode-aware, so Lithuanian
/// letters (ą, č, ę, ė, į, š, ų, ū, ž) survive and are lowercased correctly.
Sentence tokenize(const QString &text);

/// Splits \a text into sentences: one per line, and also at '.', '!' and '?', so that
/// n-grams never cross a statement boundary (issue 4, "sentence boundaries respected").
/// Empty sentences are dropped.
std::vector<Sentence> splitSentences(const QString &text);

/// Reads a training corpus (UTF-8 text, one statement per line). Returns nullopt and sets
/// *error when the file cannot be read, is empty, is not valid UTF-8 text (binary data, NUL
/// bytes), or contains no words at all.
std::optional<std::vector<Sentence>> readCorpus(const QString &path, QString *error);

/// Total number of words in \a sentences.
std::size_t wordCount(const std::vector<Sentence> &sentences);

QString toQString(const std::string &utf8);
std::string toUtf8(const QString &text);

} // namespace quadrobot::textpred
