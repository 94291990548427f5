// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/report/eventlogreader.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>

namespace quadrobot::report {
namespace {
// The newest event format this reader understands (docs/events.md).
constexpr int kFormatVersion = 1;
} // namespace

Session readSession(const QString &path, const ReadOptions &options) {
    Session s;
    s.file = path;
    s.profile = QFileInfo(path).dir().dirName();
    if (s.profile == QLatin1String("logs"))
        s.profile = QFileInfo(QFileInfo(path).dir().absolutePath()).dir().dirName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        s.rejected = QStringLiteral("cannot read: %1").arg(file.errorString());
        return s;
    }
    int good = 0;
    while (!file.atEnd()) {
        const QByteArray line = file.readLine().trimmed();
        if (line.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(line, &error);
        if (error.error != QJsonParseError::NoError || !doc.isObject()) {
            ++s.corruptLines;
            continue;
        }
        QJsonObject o = doc.object();
        const int version = o.value(QLatin1String("v")).toInt(0);
        if (version > kFormatVersion) {
            s.rejected = QStringLiteral("written by a newer Quadrobot (event format %1; this "
                                        "report reads up to %2)")
                             .arg(version)
                             .arg(kFormatVersion);
            s.events.clear();
            return s;
        }
        if (version < 1 || !o.contains(QLatin1String("type")) || !o.contains(QLatin1String("ms"))) {
            ++s.corruptLines;
            continue;
        }
        Event e;
        e.type = o.take(QLatin1String("type")).toString();
        e.ms = o.take(QLatin1String("ms")).toInteger();
        e.seq = o.take(QLatin1String("seq")).toInteger();
        e.time = QDateTime::fromString(o.take(QLatin1String("t")).toString(), Qt::ISODateWithMs);
        o.remove(QLatin1String("v"));
        e.fields = std::move(o);
        ++good;
        if (options.from.isValid() && e.time.isValid() && e.time < options.from)
            continue;
        if (options.to.isValid() && e.time.isValid() && e.time > options.to)
            continue;
        s.events.append(std::move(e));
    }
    if (good == 0 && s.corruptLines > 0)
        s.rejected = QStringLiteral("not a Quadrobot event stream (%1 unreadable lines)").arg(s.corruptLines);
    if (!s.events.isEmpty()) {
        s.start = s.events.first().time;
        s.durationMs = s.events.last().ms - s.events.first().ms;
    }
    return s;
}

QList<Session> readLogs(const QStringList &folders, const ReadOptions &options) {
    QStringList files;
    for (const QString &folder : folders) {
        if (QFileInfo(folder).isFile()) {
            files.append(folder);
            continue;
        }
        QDirIterator it(folder, {QStringLiteral("events-*.jsonl")}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext())
            files.append(it.next());
    }
    files.removeDuplicates();
    QList<Session> sessions;
    for (const QString &f : files)
        sessions.append(readSession(f, options));
    std::stable_sort(sessions.begin(), sessions.end(), [](const Session &a, const Session &b) {
        return a.start != b.start ? a.start < b.start : a.file < b.file;
    });
    return sessions;
}

} // namespace quadrobot::report
