// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/pluginapi_export.h"

#include <QString>

#define QUADROBOT_ILOGGER_IID "org.quadrobot.ILogger/1.0"

namespace quadrobot {

/// Log entry types of thesis 3.5.11, lowest first. The LogViewer shows the configured ones.
enum class LogType { Trace, Debug, Info, Warning, Error, Critical };

QUADROBOT_PLUGINAPI_EXPORT QString logTypeName(LogType type);
QUADROBOT_PLUGINAPI_EXPORT bool parseLogType(const QString &name, LogType *type);

/// The one logger of a run (thesis 3.5.11): every component hands it typed messages; it
/// timestamps them, writes them to the session log and shows the configured types to the
/// patient. `subsystem` names the source ("plugins.eyetribe", "core.config").
class QUADROBOT_PLUGINAPI_EXPORT ILogger {
public:
    virtual ~ILogger();
    virtual void loggerCallback(LogType type, const QString &message,
                                const QString &subsystem = QStringLiteral("app")) = 0;
};

} // namespace quadrobot
