// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/icontrolhandler.h"

#include <QElapsedTimer>
#include <QTimer>

namespace quadrobot::plugins {

/// Thesis 3.5.4: a virtual device that emits moveForward() every `interval` ms. Any
/// selectCurrent forwarded from any device restarts the interval (the patient gets a full
/// step on the new screen). After `loopsBeforePause` steps without a selection it pauses
/// until any other command arrives, so an unattended screen does not scan forever.
class AutoScroll : public IControlHandler {
    Q_OBJECT
public:
    struct Params {
        int intervalMs = 1500;
        int firstItemExtraMs = 0;
        int stepsBeforePause = 0; ///< 0: never pause
        bool enabled = true;
    };
    explicit AutoScroll(Params params, QObject *parent = nullptr);

    void start() override;
    bool paused() const { return m_paused; }
    int stepsSinceSelection() const { return m_steps; }

public slots:
    void onCommandForwarded(const quadrobot::Command &command) override;

private:
    void step();
    void restart(bool firstItem);

    Params m_params;
    QTimer m_timer;
    int m_steps = 0;
    bool m_paused = false;
    bool m_emitting = false;
};

} // namespace quadrobot::plugins
