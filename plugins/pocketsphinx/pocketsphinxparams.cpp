// SPDX-License-Identifier: GPL-3.0-or-later
#include "pocketsphinxparams.h"

#include <QRegularExpression>

namespace quadrobot::plugins {

std::optional<QMap<QString, QString>> parsePronunciations(const QString &text, QString *error) {
    QMap<QString, QString> out;
    static const QRegularExpression kSeparators(QStringLiteral("[;\\n]"));
    static const QRegularExpression kPhones(QStringLiteral("^[A-Za-z]+( [A-Za-z]+)*$"));
    for (const QString &raw : text.split(kSeparators)) {
        const QString entry = raw.trimmed();
        if (entry.isEmpty())
            continue;
        const qsizetype eq = entry.indexOf(QLatin1Char('='));
        const QString word = entry.left(eq).trimmed().toLower();
        const QString phones = entry.mid(eq + 1).simplified();
        if (eq <= 0 || word.isEmpty() || word.contains(QLatin1Char(' ')) ||
            !kPhones.match(phones).hasMatch()) {
            *error = QStringLiteral("pronunciations: \"%1\" is not WORD=PHONES (e.g. "
                                    "labas=L AA B AH S)")
                         .arg(entry);
            return std::nullopt;
        }
        out.insert(word, phones.toUpper());
    }
    return out;
}

std::optional<PocketSphinxHandler::Params> pocketSphinxParams(const QVariantMap &params,
                                                              QString *error) {
    PocketSphinxHandler::Params p;
    auto table = speech::KeywordTable::parse(params.value(QStringLiteral("keywords")).toString(),
                                             params.value(QStringLiteral("thresholds")).toString(),
                                             kDefaultThresholdExponent, error);
    if (!table)
        return std::nullopt;
    auto pron = parsePronunciations(params.value(QStringLiteral("pronunciations")).toString(), error);
    if (!pron)
        return std::nullopt;
    p.spotter.keywords = *table;
    p.spotter.pronunciations = *pron;
    p.spotter.acousticModel = params.value(QStringLiteral("acousticModel")).toString();
    p.spotter.dictionary = params.value(QStringLiteral("dictionary")).toString();
    // Parameters are in ms for the therapist; the decoder counts 10 ms frames.
    p.spotter.reportDelayFrames = params.value(QStringLiteral("reportDelay"), 100).toInt() / 10;
    p.spotter.isolationMs = params.value(QStringLiteral("isolation"), 250).toInt();
    p.spotter.verify = params.value(QStringLiteral("verify"), false).toBool();
    p.spotter.endSilenceMs = params.value(QStringLiteral("endSilence"), 150).toInt();
    p.spotter.languageModel = params.value(QStringLiteral("languageModel")).toString();
    p.audioFile = params.value(QStringLiteral("audioFile")).toString();
    p.realtime = params.value(QStringLiteral("realtime"), true).toBool();
    p.device = params.value(QStringLiteral("device")).toString();
    return p;
}

} // namespace quadrobot::plugins
