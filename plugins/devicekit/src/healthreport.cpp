// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/devicekit/healthreport.h"


namespace quadrobot::devicekit {

void reportHealth(const std::shared_ptr<spdlog::logger> &logger, const QString &device,
                  const QString &instanceId, DeviceHealth health, const QString &message) {
    // The device_health event and the user-facing log line come from the HandlerManager,
    // which sees every handler's healthChanged() (one record per change, device = the
    // instance id, as the analyst's report expects). This is the plugin's own detail line.
    logger->log(spdlog::level::debug, "{} [{}]: {} — {}", device.toStdString(), instanceId.toStdString(),
                healthName(health).toStdString(), message.toStdString());
}

} // namespace quadrobot::devicekit
