// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/icontrolhandler.h"

#include <QElapsedTimer>
#include <QHash>
#include <QList>

class QKeyEvent;

namespace quadrobot::plugins {

/// Keys and mouse buttons mapped to commands. It watches every input event of the
/// application (an event filter on qApp), so it works whichever screen has focus; key
/// auto-repeat and presses within the debounce time are ignored.
class KeySwitch : public IControlHandler {
    Q_OBJECT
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

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool fire(int switchId, CommandType type);

    Params m_params;
    QHash<int, QElapsedTimer> m_lastPress; ///< per key/button, for the debounce
    bool m_filtering = false;
};

} // namespace quadrobot::plugins
