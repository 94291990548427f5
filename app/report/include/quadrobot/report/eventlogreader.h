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
