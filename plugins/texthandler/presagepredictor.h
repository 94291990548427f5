// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "wordpredictor.h"

#include <QString>
#include <QTemporaryDir>

#include <memory>
#include <string>

class Presage;

namespace quadrobot::textpred {

/// Plain Presage (thesis 3.5.10, 5.6): one SmoothedNgramPredictor on one Presage-format
/// model, configured the way the thesis used it. It is the baseline our tables compare
/// against and the TextHandler's `engine=presage`.
class PresagePredictor : public WordPredictor {
public:
    /// Creates Presage on \a modelPath with n-gram order \a cardinality. Check ok() and
    /// error(): a missing model or a Presage exception leaves the object unusable.
    /// With \a learn, Presage itself learns typed sentences into \a modelPath (so give it
    /// a copy, never the shipped model).
    PresagePredictor(const QString &modelPath, int cardinality, bool learn = false);
    ~PresagePredictor() override;

    bool ok() const { return m_presage != nullptr; }
    QString error() const { return m_error; }

    std::vector<std::string> predict(const Sentence &context, const std::string &prefix,
                                     std::size_t count) override;
    void learnSentence(const Sentence &sentence) override;
    std::string name() const override { return "presage"; }

    /// Presage's interpolation weights for \a cardinality: its shipped "0.01 0.1 0.89" for
    /// 3, and the same tenfold-per-order progression for other orders.
    static std::string deltas(int cardinality);

private:
    class Callback;
    std::unique_ptr<Callback> m_callback;
    std::unique_ptr<Presage> m_presage;
    QTemporaryDir m_configDir;
    QString m_error;
    std::size_t m_suggestions = 0;
    bool m_learn = false;
};

} // namespace quadrobot::textpred
