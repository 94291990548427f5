// SPDX-License-Identifier: GPL-3.0-or-later
#include "learningstore.h"

#include <QDir>
#include <QFileInfo>

namespace quadrobot::textpred {

bool LearningStore::open(const QString &path, int cardinality, QString *error) {
    m_path = path;
    m_cardinality = cardinality;
    const QString dir = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(dir)) {
        *error = QStringLiteral("cannot create the learning folder %1").arg(dir);
        return false;
    }
    if (!m_db.open(path, true, false, error))
        return false;
    // FULL: the commit is on disk before learn() returns; the rollback journal (SQLite's
    // default) is what makes an interrupted transaction vanish on the next open.
    if (!m_db.exec("PRAGMA synchronous=FULL;", error) ||
        !sql::createTables(m_db, cardinality, error)) {
        *error = QStringLiteral("learning store %1: %2").arg(path, *error);
        m_db.close();
        return false;
    }
    return true;
}

std::optional<NgramModel> LearningStore::load(QString *error) const {
    return NgramModel::load(m_path, error, m_cardinality);
}

bool LearningStore::learn(const std::vector<Sentence> &sentences, QString *error) {
    if (!isOpen()) {
        *error = QStringLiteral("the learning store is not open");
        return false;
    }
    NgramModel delta(m_cardinality);
    for (const auto &s : sentences)
        delta.addSentence(s);
    if (!m_db.exec("BEGIN IMMEDIATE", error))
        return false;
    bool ok = true;
    for (int n = 1; n <= m_cardinality && ok; ++n) {
        std::string placeholders;
        for (int i = 0; i <= n; ++i)
            placeholders += i == 0 ? "?" : ", ?";
        sql::Statement upsert(m_db, "INSERT INTO " + sql::tableName(n) + " (" + sql::columnList(n) +
                                        ", count) VALUES (" + placeholders + ") ON CONFLICT(" +
                                        sql::columnList(n) +
                                        ") DO UPDATE SET count = count + excluded.count");
        if (!upsert.ok()) {
            ok = false;
            break;
        }
        delta.forEach(n, [&](const std::vector<std::string> &g, std::int64_t c) {
            if (!ok)
                return;
            for (int i = 0; i < n; ++i)
                upsert.bindText(i + 1, g[static_cast<std::size_t>(i)]);
            upsert.bindInt(n + 1, c);
            ok = upsert.step() == SQLITE_DONE;
            upsert.reset();
        });
    }
    if (!ok) {
        *error = QStringLiteral("learning store %1: %2").arg(m_path, m_db.lastError());
        QString ignored;
        m_db.exec("ROLLBACK", &ignored);
        return false;
    }
    if (beforeCommit)
        beforeCommit();
    return m_db.exec("COMMIT", error);
}

} // namespace quadrobot::textpred
