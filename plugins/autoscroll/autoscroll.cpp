// SPDX-License-Identifier: GPL-3.0-or-later
#include "autoscroll.h"

#include "quadrobot/plugin/log.h"

namespace quadrobot::plugins {

AutoScroll::AutoScroll(Params params, QObject *parent) : IControlHandler(parent), m_params(params) {
    m_timer.setSingleShot(true);
    // PreciseTimer: the scan rate is what the patient times their switch press against.
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &AutoScroll::step);
}

void AutoScroll::start() {
    setHealth(DeviceHealth::Connected, {});
    if (m_params.enabled)
        restart(true);
}

void AutoScroll::restart(bool firstItem) {
    m_timer.start(m_params.intervalMs + (firstItem ? m_params.firstItemExtraMs : 0));
}

void AutoScroll::step() {
    ++m_steps;
    m_emitting = true;
    emit moveForward();
    m_emitting = false;
    if (m_params.stepsBeforePause > 0 && m_steps >= m_params.stepsBeforePause) {
        m_paused = true;
        log::get("plugins.autoscroll")
            ->info("{}: paused after {} steps without a selection", instanceId().toStdString(),
                   m_steps);
        return;
    }
    restart(false);
}

void AutoScroll::onCommandForwarded(const Command &command) {
    if (m_emitting || !m_params.enabled)
        return; // our own moveForward coming back through the fuser
    if (command.type == CommandType::SelectCurrent) {
        m_steps = 0;
        m_paused = false;
        restart(true);
    } else if (m_paused) {
        // Any deliberate command from another device wakes the scanner up.
        m_steps = 0;
        m_paused = false;
        restart(true);
    }
}

} // namespace quadrobot::plugins
