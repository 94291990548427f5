// SPDX-License-Identifier: GPL-3.0-or-later
#include "corpus.h"

#include <QFile>
#include <QStringDecoder>

namespace quadrobot::textpred {
namespace {

bool isWordChar(QChar c) {
    return c.isLetterOrNumber() || c.isMark();
}

bool isApostrophe(QChar c) {
    return c == QLatin1Char('\'') || c == QChar(0x2019);
}

bool isSentenceEnd(QChar c) {
    return c == QLatin1Char('\n') || c == QLatin1Char('.') || c == QLatin1Char('!') ||
           c == QLatin1Char('?') || c == QLatin1Char('\r');
}

} // namespace

QString toQString(const std::string &utf8) {
    return QString::fromUtf8(utf8.data(), static_cast<qsizetype>(utf8.size()));
}

std::string toUtf8(const QString &text) {
    return text.toUtf8().toStdString();
}

Sentence tokenize(const QString &text) {
    Sentence words;
    // toLower() is locale-independent Unicode lowercasing: "Š" -> "š".
    const QString lower = text.toLower();
    QString current;
    for (qsizetype i = 0; i < lower.size(); ++i) {
        const QChar c = lower.at(i);
        // An apostrophe is part of a word only between two word characters ("don't"), so
        // quoted text ('pain') still yields the bare word.
        const bool innerApostrophe = isApostrophe(c) && !current.isEmpty() &&
                                     i + 1 < lower.size() && isWordChar(lower.at(i + 1));
        if (isWordChar(c) || innerApostrophe) {
            current.append(innerApostrophe ? QLatin1Char('\'') : c);
        } else if (!current.isEmpty()) {
            words.push_back(toUtf8(current));
            current.clear();
        }
    }
    if (!current.isEmpty())
        words.push_back(toUtf8(current));
    return words;
}

std::vector<Sentence> splitSentences(const QString &text) {
    std::vector<Sentence> sentences;
    qsizetype start = 0;
    for (qsizetype i = 0; i <= text.size(); ++i) {
        if (i == text.size() || isSentenceEnd(text.at(i))) {
            Sentence s = tokenize(text.mid(start, i - start));
            if (!s.empty())
                sentences.push_back(std::move(s));
            start = i + 1;
        }
    }
    return sentences;
}

std::optional<std::vector<Sentence>> readCorpus(const QString &path, QString *error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot read corpus %1: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    const QByteArray bytes = file.readAll();
    if (bytes.trimmed().isEmpty()) {
        *error = QStringLiteral("corpus %1 is empty").arg(path);
        return std::nullopt;
    }
    // A NUL byte never occurs in text; it is the cheapest reliable sign of a binary file.
    if (bytes.contains('\0')) {
        *error = QStringLiteral("corpus %1 is not text (it contains NUL bytes)").arg(path);
        return std::nullopt;
    }
    QStringDecoder decoder(QStringDecoder::Utf8);
    const QString text = decoder.decode(bytes);
    if (decoder.hasError()) {
        *error = QStringLiteral("corpus %1 is not valid UTF-8 text").arg(path);
        return std::nullopt;
    }
    auto sentences = splitSentences(text);
    if (sentences.empty()) {
        *error = QStringLiteral("corpus %1 contains no words").arg(path);
        return std::nullopt;
    }
    return sentences;
}

std::size_t wordCount(const std::vector<Sentence> &sentences) {
    std::size_t n = 0;
    for (const auto &s : sentences)
        n += s.size();
    return n;
}

} // namespace quadrobot::textpred
