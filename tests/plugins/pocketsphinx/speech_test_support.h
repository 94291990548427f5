// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the PocketSphinx tests: the shipped default parameters and the synthetic corpus.
#pragma once

#include "benchcorpus.h"
#include "pocketsphinxparams.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace speechtest {

/// The parameter defaults as shipped in pocketsphinx.json (what a new user gets).
inline QVariantMap shippedDefaults() {
    QFile f(QStringLiteral(QUADROBOT_SOURCE_DIR "/plugins/pocketsphinx/pocketsphinx.json"));
    f.open(QIODevice::ReadOnly);
    QVariantMap out;
    for (const auto v : QJsonDocument::fromJson(f.readAll()).object().value(QLatin1String("parameters")).toArray()) {
        const QJsonObject o = v.toObject();
        out.insert(o.value(QLatin1String("name")).toString(), o.value(QLatin1String("default")).toVariant());
    }
    return out;
}

/// The held-out material (voices, noise and sentences never used for tuning, plus the real
/// recordings), built once per test program: synthesis takes a few seconds per voice.
inline const quadrobot::speech::corpus::BenchCorpus *sharedCorpus(QString *error) {
    static std::optional<quadrobot::speech::corpus::BenchCorpus> corpus;
    static QString buildError;
    static bool built = false;
    if (!built) {
        built = true;
        QString missing;
        if (!quadrobot::speech::corpus::toolsAvailable(&missing))
            buildError = missing + QStringLiteral(" is not installed (scripts/setup.sh)");
        else
            corpus = quadrobot::speech::corpus::buildBenchCorpus(
                {QStringLiteral("next"), QStringLiteral("ok")},
                QStringLiteral(QUADROBOT_SHARED_DATA_DIR), 2, &buildError,
                quadrobot::speech::corpus::CorpusSet::HeldOut);
    }
    *error = buildError;
    return corpus ? &*corpus : nullptr;
}

} // namespace speechtest
