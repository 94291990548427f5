// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/devicekit/devicestream.h"

#include <QDir>
#include <QFileInfo>

namespace quadrobot::devicekit {

DeviceStreamOptions DeviceStreamOptions::fromParams(const QVariantMap &params) {
    DeviceStreamOptions o;
    o.record = params.value(QStringLiteral("record"), o.record).toBool();
    const auto mib = params.value(QStringLiteral("recordLimit"));
    if (mib.isValid() && mib.toLongLong() > 0)
        o.recordLimitBytes = mib.toLongLong() * 1024 * 1024;
    o.replayFile = params.value(QStringLiteral("replay")).toString().trimmed();
    o.replayTiming =
        params.value(QStringLiteral("replayTiming")).toString() == QLatin1String("fast")
            ? ReplayTiming::Fast
            : ReplayTiming::Original;
    return o;
}

QString recordingPathFor(const QString &eventLogPath, const QString &instanceId) {
    if (eventLogPath.isEmpty())
        return {};
    const QFileInfo events(eventLogPath);
    QString stamp = events.completeBaseName();
    if (stamp.startsWith(QLatin1String("events-")))
        stamp = stamp.mid(7);
    // An instance id is the user's word from the configuration; keep the file name safe.
    QString id;
    for (const QChar c : instanceId)
        id += c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_')
                  ? c
                  : QLatin1Char('_');
    if (id.isEmpty())
        id = QStringLiteral("device");
    return events.dir().filePath(QStringLiteral("devices-%1-%2.jsonl").arg(stamp, id));
}

} // namespace quadrobot::devicekit
