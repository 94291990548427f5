// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "learningstore.h"
#include "ngrammodel.h"
#include "ngrampredictor.h"
#include "presagepredictor.h"
#include "sphinxmodel.h"
#include "wordlist.h"

#include "quadrobot/plugin/itexthandler.h"

#include <QString>
#include <QVariantMap>

#include <memory>
#include <optional>

namespace quadrobot::textpred {

/// Configuration of a TextHandler (the plugin parameters of texthandler.json).
struct TextHandlerConfig {
    QString engine = QStringLiteral("quadrobot"); ///< "quadrobot" or "presage"
    QString modelDir;                             ///< folder with <topic>.db models
    QString topic = QStringLiteral("medical");    ///< which topic model is active
    /// General English model for words and contexts the topic lacks: CMU Sphinx's US English
    /// trigram model (docs/text-prediction.md: held-out TPOC 26.4% against 30.2% with
    /// Presage's); "" or unreadable: standardModel is used instead.
    QString generalModel = QStringLiteral(QUADROBOT_GENERAL_MODEL);
    QString standardModel = QStringLiteral("/usr/share/presage/database_en.db");
    QString wordList = QStringLiteral("/usr/share/dict/words"); ///< "" for none
    int predictions = 3;                                        ///< words offered at a time
    int cardinality = 3;                                        ///< n-gram order used
    bool learning = true; ///< learn() stores what the user typed
    QString learningDir;  ///< per-user folder; the store is <learningDir>/<topic>.db

    /// From the resolved plugin parameters; unknown keys are ignored.
    static TextHandlerConfig fromParameters(const QVariantMap &params);
    QString modelPath() const;
    QString learningPath() const;
};

/// The TextHandler of thesis 3.5.10: predictions for the TextInput screen after every change
/// of the typed text; the most likely first words when nothing is typed; online learning into
/// the user's own store; topic models switched at run time.
class TextHandler : public ITextHandler {
    Q_OBJECT
public:
    explicit TextHandler(TextHandlerConfig config, QObject *parent = nullptr);
    ~TextHandler() override;

    bool isAvailable() const { return m_available; }
    QString unavailableReason() const { return m_reason; }
    const TextHandlerConfig &config() const { return m_config; }

    /// Keeps the capitalisation of what was typed ("Pa" + "pain" -> "Pain ").
    QString completion(const QString &text, const QString &prediction) const override;
    void learn(const QString &text) override;

    /// The words the current text gives, without emitting (tests, benchmark).
    QStringList predictionsFor(const QString &text);

public slots:
    void onTextChanged(const QString &text) override;
    /// Switches to another topic model ("medical", "daily"); false if it cannot be loaded,
    /// in which case the handler becomes unavailable and says why.
    bool setTopic(const QString &topic);

private:
    bool loadTopic();
    void becomeUnavailable(const QString &reason);

    TextHandlerConfig m_config;
    std::optional<NgramModel> m_domain;
    std::unique_ptr<SphinxModel> m_sphinx; ///< the general model when generalModel loads
    std::optional<NgramModel> m_general;   ///< Presage's standard model otherwise
    std::optional<NgramModel> m_learned;
    std::optional<WordList> m_words;
    LearningStore m_store;
    std::unique_ptr<NgramPredictor> m_ngram;
    std::unique_ptr<PresagePredictor> m_presage;
    bool m_available = false;
    QString m_reason;
};

} // namespace quadrobot::textpred
