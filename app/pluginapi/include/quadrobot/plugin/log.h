// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/pluginapi_export.h"

#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <vector>

namespace quadrobot::log {

/// The named spdlog logger of one subsystem ("core.config", "plugins.autoscroll"). Every
/// logger writes to the sinks installed with setSinks() (the session log, the console and the
/// LogViewer ring buffer once the app has set them up; stderr before that).
QUADROBOT_PLUGINAPI_EXPORT std::shared_ptr<spdlog::logger> get(const std::string &subsystem);

/// Replaces the sinks of every existing and future subsystem logger.
QUADROBOT_PLUGINAPI_EXPORT void setSinks(std::vector<spdlog::sink_ptr> sinks);
QUADROBOT_PLUGINAPI_EXPORT std::vector<spdlog::sink_ptr> sinks();

/// The level every subsystem logger starts with and is set to by setLevel().
QUADROBOT_PLUGINAPI_EXPORT void setLevel(spdlog::level::level_enum level);

/// ISO-8601 with milliseconds and zone: 2026-12-13T10:20:00.123+00:00 [info] [core] text
inline constexpr const char *kPattern = "%Y-%m-%dT%H:%M:%S.%e%z [%l] [%n] %v";

} // namespace quadrobot::log
