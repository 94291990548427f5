// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/devicekit/healthreport.h"

#include "quadrobot/plugin/eventlog.h"

#include <QJsonObject>

namespace quadrobot::devicekit {

void reportHealth(const std::shared_ptr<spdlog::logger> &logger, const QString &device,
                  const QString &instanceId, DeviceHealth health, const QString &message) {
    // The analyst's report counts connection losses per device (design.md "Logs"), so the
    // event carries the instance id, not just the plugin name.
    EventLog::record(QStringLiteral("device_health"),
                     QJsonObject{{QStringLiteral("device"), device},
                                 {QStringLiteral("instance"), instanceId},
                                 {QStringLiteral("health"), healthName(health)},
                                 {QStringLiteral("message"), message}});
    const auto level = (health == DeviceHealth::Connected || health == DeviceHealth::Starting)
                           ? spdlog::level::info
                           : spdlog::level::warn;
    logger->log(level, "{} [{}]: {} — {}", device.toStdString(), instanceId.toStdString(),
                healthName(health).toStdString(), message.toStdString());
}

} // namespace quadrobot::devicekit
