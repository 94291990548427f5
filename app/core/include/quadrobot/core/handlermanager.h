// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/config.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/plugin/icontrolhandler.h"
#include "quadrobot/plugin/ifuser.h"

#include <QList>
#include <QMetaObject>
#include <QObject>
#include <QPointer>

#include <memory>

namespace quadrobot {

/// Creates and owns every ControlHandler instance and the one Fuser (thesis 3.5.8), wires
/// the handlers to the fuser, and the fuser to whichever screen is current (connectGUI()).
/// Every command received, forwarded or suppressed and every health change goes to the
/// event stream.
class HandlerManager : public QObject {
    Q_OBJECT
public:
    explicit HandlerManager(PluginCatalog *catalog, QObject *parent = nullptr);
    ~HandlerManager() override;

    struct Report {
        QList<PluginError> errors; ///< instances that could not be created (skipped)
        QStringList warnings;
    };
    /// Creates every enabled handler, then exactly one fuser, and connects them. A handler
    /// that fails is reported and skipped; a fuser that fails is replaced by a built-in
    /// forwarding fuser so that the working handlers still reach the screen.
    Report loadHandlers(const AppConfig &config);

    /// Starts every handler (opens devices, starts timers).
    void startAll();

    /// Disconnects the fuser from the previous screen and connects it to \a screen, which
    /// must have the slots moveForward(), moveBackward(), selectCurrent() and
    /// cursorCoordinates(QPointF) (any subset). Passing nullptr only disconnects.
    void connectGUI(QObject *screen);
    QObject *currentGUI() const { return m_gui; }

    /// Fallback input (thesis 3.5.4): when a device is lost, auto-scan lets the patient go on
    /// choosing with any switch that still works. True when a scanning AutoScroll runs (a
    /// configured enabled one, or the fallback).
    bool scanning() const;
    /// Adds and starts an AutoScroll instance (id kFallbackScanId) if nothing scans yet.
    /// Returns false with *error when AutoScroll is not installed.
    bool engageFallbackScan(QString *error);
    /// Removes the fallback scanner again (the device is back); configured ones stay.
    void releaseFallbackScan();
    bool fallbackScanEngaged() const;
    static constexpr const char *kFallbackScanId = "fallback-scan";
    /// The scan interval of the fallback: the safe configuration's 2 s (AppConfig::safeDefault),
    /// slower than the usual 1.5 s because the patient did not choose to scan and must first
    /// notice that the highlight moves by itself.
    static constexpr int kFallbackScanIntervalMs = 2000;

    IFuser *fuser() const { return m_fuser.get(); }
    QList<IControlHandler *> handlers() const;
    IControlHandler *handler(const QString &instanceId) const;

signals:
    void deviceHealthChanged(const QString &instanceId, quadrobot::DeviceHealth health,
                             const QString &message);

private:
    void adopt(IControlHandler *handler, const QString &plugin, bool scans);
    void setFuser(IFuser *fuser);

    PluginCatalog *m_catalog;
    std::vector<std::unique_ptr<IControlHandler>> m_handlers;
    std::unique_ptr<IFuser> m_fuser;
    QPointer<QObject> m_gui;
    QList<QMetaObject::Connection> m_guiConnections;
};

} // namespace quadrobot
