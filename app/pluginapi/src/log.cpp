// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/plugin/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <map>
#include <mutex>

namespace quadrobot::log {
namespace {

struct Registry {
    std::mutex mutex;
    std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
    std::map<std::string, std::shared_ptr<spdlog::logger>> loggers;
    spdlog::level::level_enum level = spdlog::level::info;
};

Registry &registry() {
    static Registry r;
    return r;
}

} // namespace

std::shared_ptr<spdlog::logger> get(const std::string &subsystem) {
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    auto it = r.loggers.find(subsystem);
    if (it != r.loggers.end())
        return it->second;
    auto logger = std::make_shared<spdlog::logger>(subsystem, r.sinks.begin(), r.sinks.end());
    logger->set_pattern(kPattern);
    logger->set_level(r.level);
    // Warnings and errors are what a caregiver needs after a crash: never left in a buffer.
    logger->flush_on(spdlog::level::warn);
    r.loggers.emplace(subsystem, logger);
    return logger;
}

void setSinks(std::vector<spdlog::sink_ptr> sinks) {
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    for (auto &sink : sinks)
        sink->set_pattern(kPattern);
    r.sinks = std::move(sinks);
    for (auto &[name, logger] : r.loggers) {
        logger->flush();
        logger->sinks() = r.sinks;
    }
}

std::vector<spdlog::sink_ptr> sinks() {
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    return r.sinks;
}

void setLevel(spdlog::level::level_enum level) {
    Registry &r = registry();
    std::lock_guard lock(r.mutex);
    r.level = level;
    for (auto &[name, logger] : r.loggers)
        logger->set_level(level);
}

} // namespace quadrobot::log
