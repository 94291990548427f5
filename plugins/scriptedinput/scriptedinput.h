// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/icontrolhandler.h"

#include <QList>
#include <QTimer>

namespace quadrobot::plugins {

/// Plays a script of timed commands. Script text: one step per line (or ';'-separated),
///   DELAY_MS COMMAND [X Y]
/// where DELAY_MS is the pause after the previous step, COMMAND a thesis command name
/// (moveForward, moveBackward, selectCurrent, cursorCoordinates) and X Y screen pixels for
/// cursorCoordinates. '#' starts a comment.
class ScriptedInput : public IControlHandler {
    Q_OBJECT
public:
    struct Step {
        int delayMs = 0;
        Command command;
    };
    /// Parses a script; on error returns nothing and *error says "line N: ...".
    static QList<Step> parse(const QString &text, QString *error);
    /// The command_received events of a recorded event stream (docs/events.md) as steps
    /// with their original spacing; \a device selects one instance (empty: all). Damaged
    /// lines are skipped, as the analyst's report does.
    static QList<Step> fromEventLog(const QByteArray &jsonLines, const QString &device,
                                    QString *error);

    ScriptedInput(QList<Step> steps, int startDelayMs, bool loop, QObject *parent = nullptr);

    void start() override;
    int played() const { return m_played; }
    bool finished() const { return m_next >= m_steps.size() && !m_loop; }

signals:
    void scriptFinished();

private:
    void playNext();

    QList<Step> m_steps;
    int m_startDelayMs;
    bool m_loop;
    qsizetype m_next = 0;
    int m_played = 0;
    QTimer m_timer;
};

} // namespace quadrobot::plugins
