// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <sqlite3.h>

#include <string>

namespace quadrobot::textpred::sql {

/// Owns an sqlite3 connection.
class Database {
public:
    Database() = default;
    ~Database();
    Database(const Database &) = delete;
    Database &operator=(const Database &) = delete;

    /// Opens \a path; with \a create false a missing file is an error, not a new database.
    bool open(const QString &path, bool create, bool readOnly, QString *error);
    void close();
    sqlite3 *handle() const { return m_db; }
    /// Runs statements without results; sets *error with SQLite's message on failure.
    bool exec(const char *sql, QString *error);
    QString lastError() const;

private:
    sqlite3 *m_db = nullptr;
};

/// Owns a prepared statement.
class Statement {
public:
    Statement(const Database &db, const std::string &sql);
    ~Statement();
    Statement(const Statement &) = delete;
    Statement &operator=(const Statement &) = delete;

    bool ok() const { return m_stmt != nullptr; }
    sqlite3_stmt *get() const { return m_stmt; }
    void bindText(int index, const std::string &text);
    void bindInt(int index, sqlite3_int64 value);
    /// SQLITE_ROW, SQLITE_DONE or an error code.
    int step();
    void reset();
    std::string text(int column) const;
    sqlite3_int64 integer(int column) const;

private:
    sqlite3_stmt *m_stmt = nullptr;
};

/// The table of order \a n: "_3_gram".
std::string tableName(int n);
/// Column names of order \a n, oldest word first: word_2, word_1, word.
std::string columnList(int n);
/// Creates the Presage tables of orders 1..cardinality if they do not exist.
bool createTables(Database &db, int cardinality, QString *error);

} // namespace quadrobot::textpred::sql
