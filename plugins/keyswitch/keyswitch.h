// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/icontrolhandler.h"

#include <QElapsedTimer>
#include <QHash>
#include <QList>
#include <QSet>

class QKeyEvent;

namespace quadrobot::plugins {

/// Keys and mouse buttons mapped to commands. It watches every input event of the
/// application (an event filter on qApp), so it works whichever screen has focus; key
/// auto-repeat and presses within the debounce time are ignored.
///
/// It also knows when a select switch is let go, for hold-to-run items (a wheelchair
/// "forward" that must stop when the patient releases the switch). Any control handler can
/// offer this by declaring the two signals below with these exact signatures; ActionService
/// connects them by name, like HandlerManager connects screens, so the plugin API stays as
/// it is.
class KeySwitch : public IControlHandler {
    Q_OBJECT
signals:
    /// A select key/button is down: with the press (after its selectCurrent) and again with
    /// every auto-repeat of the key while it stays down (the system's repeat, typically
    /// every 25-40 ms after a 500-660 ms delay). Keeps a hold-to-run action alive.
    void switchHeld();
    /// The last select key/button that was down has been let go (or the window lost the
    /// keyboard, so its release would never be seen).
    void switchReleased();

public:
    struct Params {
        QList<int> forwardKeys;
        QList<int> backwardKeys;
        QList<int> selectKeys;
        Qt::MouseButton forwardButton = Qt::NoButton;
        Qt::MouseButton selectButton = Qt::NoButton;
        int debounceMs = 150;
    };
    /// "Right,Space" -> Qt keys; *error names the first unknown key.
    static QList<int> parseKeys(const QString &names, QString *error);
    static Qt::MouseButton parseButton(const QString &name);

    explicit KeySwitch(Params params, QObject *parent = nullptr);
    ~KeySwitch() override;

    void start() override;
    /// Handles one key press as if it came from the window (tests, probe).
    bool handleKey(int key, bool autoRepeat);
    bool handleButton(Qt::MouseButton button);
    /// A key / button went up (auto-repeat releases are ignored). Emits switchReleased()
    /// when it was a select switch that was down.
    void handleKeyRelease(int key, bool autoRepeat);
    void handleButtonRelease(Qt::MouseButton button);
    /// The window lost the keyboard and mouse: nothing that is down will report its release.
    void releaseAll();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool fire(int switchId, CommandType type);
    void selectDown(int switchId);
    void selectUp(int switchId);

    Params m_params;
    QHash<int, QElapsedTimer> m_lastPress; ///< per key/button, for the debounce
    QSet<int> m_selectsDown; ///< select keys/buttons pressed and not yet released
    bool m_filtering = false;
};

} // namespace quadrobot::plugins
