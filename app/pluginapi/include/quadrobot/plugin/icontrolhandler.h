// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/command.h"
#include "quadrobot/plugin/pluginapi_export.h"

#include <QObject>
#include <QPointF>
#include <QRectF>
#include <QString>

#define QUADROBOT_ICONTROLHANDLER_IID "org.quadrobot.IControlHandler/1.0"

namespace quadrobot {

/// One input device instance (thesis 3.4, component ControlHandler). It turns device
/// signals into GUI commands and emits only the commands its device can produce.
class QUADROBOT_PLUGINAPI_EXPORT IControlHandler : public QObject {
    Q_OBJECT
public:
    explicit IControlHandler(QObject *parent = nullptr);
    ~IControlHandler() override;

    /// The instance id from the configuration ("keyboard", "sip1"); unique per run.
    QString instanceId() const { return m_instanceId; }
    void setInstanceId(const QString &id) { m_instanceId = id; }

    DeviceHealth health() const { return m_health; }
    QString healthMessage() const { return m_healthMessage; }

    /// Called once after the handler has been wired to the fuser: open the device, start
    /// timers. Must not block; slow work goes to a worker thread.
    virtual void start() {}

    /// Called when the window the screens are shown in changes geometry, so that devices
    /// reporting screen coordinates (eye trackers) can map them. Default: ignored.
    virtual void setScreenGeometry(const QRectF &) {}

public slots:
    /// Every command the fuser forwarded to the screen, from any device (AutoScroll resets
    /// its timer on any selectCurrent, thesis 3.5.4). Default: ignored.
    virtual void onCommandForwarded(const quadrobot::Command &) {}

signals:
    void moveForward();
    void moveBackward();
    void selectCurrent();
    void cursorCoordinates(QPointF point);
    void healthChanged(quadrobot::DeviceHealth health, const QString &message);

protected:
    /// Emits the signal matching the command.
    void emitCommand(const Command &command);
    /// Records the new health and emits healthChanged() when it differs from the old one.
    void setHealth(DeviceHealth health, const QString &message);

private:
    QString m_instanceId;
    DeviceHealth m_health = DeviceHealth::Starting;
    QString m_healthMessage;
};

} // namespace quadrobot
