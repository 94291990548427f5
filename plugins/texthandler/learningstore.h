// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "corpus.h"
#include "ngrammodel.h"
#include "sqlite_util.h"

#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace quadrobot::textpred {

/// What one user taught the predictor (thesis 2.3.2 "learning while operating"): an n-gram
/// count store in Presage's format, in the user's own file, never in the shipped model.
/// Every learn() is one SQLite transaction, so a crash or power cut in the middle leaves
/// the previous state intact.
class LearningStore {
public:
    LearningStore() = default;

    /// Opens (creating the folder, the file and the tables if needed) the store at \a path.
    bool open(const QString &path, int cardinality, QString *error);
    bool isOpen() const { return m_db.handle() != nullptr; }
    QString path() const { return m_path; }

    /// All counts learned so far.
    std::optional<NgramModel> load(QString *error) const;
    /// Adds the n-grams of \a sentences, all or nothing.
    bool learn(const std::vector<Sentence> &sentences, QString *error);

    /// Test seam: called inside the transaction right before COMMIT (a test kills the
    /// process here to show that the store survives).
    std::function<void()> beforeCommit;

private:
    sql::Database m_db;
    QString m_path;
    int m_cardinality = 3;
};

} // namespace quadrobot::textpred
