// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDateTime>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

namespace quadrobot::report {

/// One line of an event stream (docs/events.md, format version 1).
struct Event {
    qint64 ms = 0;   ///< monotonic ms since the session started
    qint64 seq = 0;
    QDateTime time;  ///< wall clock
    QString type;
    QJsonObject fields;
    QString str(const char *key) const { return fields.value(QLatin1String(key)).toString(); }
    int integer(const char *key, int fallback = -1) const {
        return fields.value(QLatin1String(key)).toInt(fallback);
    }
};

/// One session = one events-*.jsonl file.
struct Session {
    QString file;
    QString profile;      ///< the folder the file is in (one folder per patient profile)
    QDateTime start;
    qint64 durationMs = 0;
    QList<Event> events;
    int corruptLines = 0; ///< truncated or unparsable lines, skipped
    QString rejected;     ///< non-empty: the whole file was not used, and why
};

struct ReadOptions {
    QDateTime from; ///< invalid: no lower bound
    QDateTime to;   ///< invalid: no upper bound
};

/// Reads one event stream. A crash mid-write leaves a partial last line: it is counted in
/// corruptLines and skipped, never aborts the read. A file written by a newer format version
/// is rejected with a message (rejected), as is a file that is not an event stream.
Session readSession(const QString &path, const ReadOptions &options = {});

/// Every events-*.jsonl under the folders (recursively), oldest first.
QList<Session> readLogs(const QStringList &folders, const ReadOptions &options = {});

} // namespace quadrobot::report
