// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/command.h"

#include <QString>

#include <spdlog/spdlog.h>

#include <memory>

namespace quadrobot::devicekit {

/// Writes a device health change to the event stream (type "device_health", fields
/// device, instance, health, message) and to the plugin's log: Connected at info, the
/// others at warning so a caregiver reading the session log finds them.
void reportHealth(const std::shared_ptr<spdlog::logger> &logger, const QString &device,
                  const QString &instanceId, DeviceHealth health, const QString &message);

} // namespace quadrobot::devicekit
