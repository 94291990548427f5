// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/pluginapi_export.h"

#include <QJsonObject>
#include <QString>

#include <functional>

namespace quadrobot {

/// The machine-readable event stream (docs/events.md): one JSON object per line,
///   {"v":1,"t":"2026-12-13T10:20:00.123+00:00","ms":1234,"seq":7,"type":"item_selected",...}
/// "ms" is monotonic milliseconds since the session started, "seq" increases by one per
/// event. The analyst's report is computed from this stream, so fields are only ever added.
class QUADROBOT_PLUGINAPI_EXPORT EventLog {
public:
    static constexpr int kFormatVersion = 1;

    /// Starts writing to \a path (appending). Returns false and sets *error if the file
    /// cannot be opened; events are then still delivered to observers.
    static bool open(const QString &path, QString *error);
    static void close();
    static QString path();

    /// Records one event of \a type with \a fields, stamped with time and sequence number.
    /// Thread-safe. Each line is flushed at once so a crash loses at most that line.
    static void record(const QString &type, QJsonObject fields = {});

    /// Called with every stamped event (tests, the probe, Settings' live panel).
    using Observer = std::function<void(const QJsonObject &event)>;
    static int addObserver(Observer observer);
    static void removeObserver(int id);
};

} // namespace quadrobot
