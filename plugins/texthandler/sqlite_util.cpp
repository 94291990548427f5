// SPDX-License-Identifier: GPL-3.0-or-later
#include "sqlite_util.h"

#include <QFileInfo>

namespace quadrobot::textpred::sql {

Database::~Database() {
    close();
}

bool Database::open(const QString &path, bool create, bool readOnly, QString *error) {
    close();
    if (!create && !QFileInfo::exists(path)) {
        *error = QStringLiteral("model file %1 does not exist").arg(path);
        return false;
    }
    const int flags = readOnly ? SQLITE_OPEN_READONLY
                               : (SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0));
    const QByteArray p = path.toUtf8();
    if (sqlite3_open_v2(p.constData(), &m_db, flags, nullptr) != SQLITE_OK) {
        *error = QStringLiteral("cannot open %1: %2").arg(path, lastError());
        close();
        return false;
    }
    // A learning store written by another Quadrobot (Settings) must not fail at once.
    sqlite3_busy_timeout(m_db, 2000);
    return true;
}

void Database::close() {
    if (m_db)
        sqlite3_close(m_db);
    m_db = nullptr;
}

bool Database::exec(const char *sql, QString *error) {
    char *message = nullptr;
    if (sqlite3_exec(m_db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
        *error = QString::fromUtf8(message ? message : "unknown SQLite error");
        sqlite3_free(message);
        return false;
    }
    return true;
}

QString Database::lastError() const {
    return m_db ? QString::fromUtf8(sqlite3_errmsg(m_db)) : QStringLiteral("out of memory");
}

Statement::Statement(const Database &db, const std::string &sql) {
    if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &m_stmt, nullptr) != SQLITE_OK) {
        sqlite3_finalize(m_stmt);
        m_stmt = nullptr;
    }
}

Statement::~Statement() {
    sqlite3_finalize(m_stmt);
}

void Statement::bindText(int index, const std::string &text) {
    sqlite3_bind_text(m_stmt, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

void Statement::bindInt(int index, sqlite3_int64 value) {
    sqlite3_bind_int64(m_stmt, index, value);
}

int Statement::step() {
    return sqlite3_step(m_stmt);
}

void Statement::reset() {
    sqlite3_reset(m_stmt);
    sqlite3_clear_bindings(m_stmt);
}

std::string Statement::text(int column) const {
    const auto *t = reinterpret_cast<const char *>(sqlite3_column_text(m_stmt, column));
    return t ? std::string(t, static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column)))
             : std::string();
}

sqlite3_int64 Statement::integer(int column) const {
    return sqlite3_column_int64(m_stmt, column);
}

std::string tableName(int n) {
    return "_" + std::to_string(n) + "_gram";
}

std::string columnList(int n) {
    std::string columns;
    for (int i = n - 1; i >= 1; --i)
        columns += "word_" + std::to_string(i) + ", ";
    return columns + "word";
}

bool createTables(Database &db, int cardinality, QString *error) {
    for (int n = 1; n <= cardinality; ++n) {
        // Exactly Presage's own schema (text2ngram), so Presage can read and learn into it.
        std::string columnsTyped;
        for (int i = n - 1; i >= 1; --i)
            columnsTyped += "word_" + std::to_string(i) + " TEXT, ";
        const std::string sql = "CREATE TABLE IF NOT EXISTS " + tableName(n) + " (" + columnsTyped +
                                "word TEXT, count INTEGER, UNIQUE(" + columnList(n) + ") );";
        if (!db.exec(sql.c_str(), error))
            return false;
    }
    return true;
}

} // namespace quadrobot::textpred::sql
