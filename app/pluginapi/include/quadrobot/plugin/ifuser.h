// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/command.h"
#include "quadrobot/plugin/pluginapi_export.h"

#include <QList>
#include <QObject>
#include <QPointF>
#include <QPointer>

#define QUADROBOT_IFUSER_IID "org.quadrobot.IFuser/1.0"

namespace quadrobot {

class IControlHandler;

/// Fuses the commands of every ControlHandler into one stream for the current screen
/// (thesis 3.5.7). Exactly one instance exists per run. addHandler() connects the
/// handler's signals to fuse(); an implementation decides in fuse() what to forward.
class QUADROBOT_PLUGINAPI_EXPORT IFuser : public QObject {
    Q_OBJECT
public:
    explicit IFuser(QObject *parent = nullptr);
    ~IFuser() override;

    /// Connects the handler's command and health signals to this fuser.
    void addHandler(IControlHandler *handler);
    void removeHandler(IControlHandler *handler);
    QList<IControlHandler *> handlers() const;

protected:
    /// One command from one handler. Forward it with forward(), or drop it.
    virtual void fuse(IControlHandler *source, const Command &command) = 0;
    /// A handler's health changed; fusers that gate devices use it. Default: ignored.
    virtual void healthChanged(IControlHandler *, DeviceHealth) {}
    /// Emits the command's signal and commandForwarded().
    void forward(IControlHandler *source, const Command &command);

signals:
    void moveForward();
    void moveBackward();
    void selectCurrent();
    void cursorCoordinates(QPointF point);
    /// Every command a handler emitted, before fusion (for the event stream).
    void commandReceived(quadrobot::IControlHandler *source, const quadrobot::Command &command);
    /// Every command that was forwarded to the screen.
    void commandForwarded(quadrobot::IControlHandler *source, const quadrobot::Command &command);
    /// A command the fuser decided not to forward, with the reason (for the event stream).
    void commandSuppressed(quadrobot::IControlHandler *source, const quadrobot::Command &command,
                           const QString &reason);

private:
    void receive(IControlHandler *source, const Command &command);
    QList<QPointer<IControlHandler>> m_handlers;
};

} // namespace quadrobot
