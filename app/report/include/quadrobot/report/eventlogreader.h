// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDateTime>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

namespace quadrobot::report {

/// One field of an event: a string or a number (other JSON values are kept as their text).
struct EventField {
    QString key;
    QString text;   ///< string value, or the number's text
    double number = 0;
    bool isNumber = false;
};

/// One line of an event stream (docs/events.md, format version 1). Keys and repeated values
/// (device names, commands, screens) share one QString each, so a million events fit in a
/// few hundred MB and read in seconds.
struct Event {
    qint64 ms = 0;     ///< monotonic ms since the session started
    qint64 seq = 0;
    QString type;
    QString timeText;  ///< wall clock, ISO-8601 as written
    QList<EventField> fields;

    QDateTime time() const { return QDateTime::fromString(timeText, Qt::ISODateWithMs); }
    const EventField *find(QLatin1String key) const {
        for (const auto &f : fields) {
            if (f.key == key)
                return &f;
        }
        return nullptr;
    }
    QString str(const char *key) const {
        const EventField *f = find(QLatin1String(key));
        return f ? f->text : QString();
    }
    int integer(const char *key, int fallback = -1) const {
        const EventField *f = find(QLatin1String(key));
        return f && f->isNumber ? static_cast<int>(f->number) : fallback;
    }
};

/// One session = one event stream: events-<time>.jsonl and, if it was rotated, its older parts
/// events-<time>.<n>.jsonl (n = 1 is the newest of them; docs/events.md).
struct Session {
    QString file;         ///< the stream's current file, events-<time>.jsonl
    int parts = 0;        ///< files read: the rotated parts (oldest first) and the current one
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

/// Reads one event stream, \a path and its rotated parts beside it, oldest first (a part
/// path is read as the stream it belongs to). A crash mid-write leaves a partial last line: it is
/// counted in corruptLines and skipped, never aborts the read. A file written by a newer format
/// version is rejected with a message (rejected), as is a file that is not an event stream.
Session readSession(const QString &path, const ReadOptions &options = {});

/// Every event stream under the folders (recursively; rotated parts joined to their
/// stream), oldest first.
QList<Session> readLogs(const QStringList &folders, const ReadOptions &options = {});

/// The stream \a path belongs to: "events-X.3.jsonl" -> "events-X.jsonl"; other paths as
/// they are.
QString streamPath(const QString &path);

/// The files of the stream at \a path that exist, oldest first: the rotated parts
/// (events-X.<n>.jsonl, highest n first), then events-X.jsonl.
QStringList streamFiles(const QString &path);

} // namespace quadrobot::report
