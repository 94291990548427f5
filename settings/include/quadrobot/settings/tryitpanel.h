// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/settings/configmodel.h"

#include <QElapsedTimer>
#include <QWidget>

#include <memory>

class QLabel;
class QPushButton;
class QTableWidget;

namespace quadrobot {
class HandlerManager;
class PluginCatalog;
} // namespace quadrobot

namespace quadrobot::settings {

/// "Try it": loads the configured (possibly unsaved) handlers and the fuser exactly as the
/// app does, without any screen, and lists every command as it arrives — which device,
/// which command, after how many milliseconds — and every device health change, so a
/// therapist can test a switch or a threshold before saving (issue 7). Same wiring as
/// quadrobot-probe: HandlerManager + EventLog::addObserver().
class TryItPanel : public QWidget {
    Q_OBJECT
public:
    TryItPanel(ConfigModel *model, PluginCatalog *catalog, QWidget *parent = nullptr);
    ~TryItPanel() override;

    bool isRunning() const { return m_manager != nullptr; }
    /// Starts with the model's current configuration; false (with the reason shown) if it
    /// is not valid or no device could be created.
    bool start();
    void stop();
    /// Rows shown: time (ms since start), device, plugin, event.
    QTableWidget *table() const { return m_table; }

private:
    void onEvent(const QJsonObject &event);

    ConfigModel *m_model;
    PluginCatalog *m_catalog;
    std::unique_ptr<HandlerManager> m_manager;
    int m_observer = -1;
    QElapsedTimer m_clock;
    QPushButton *m_start = nullptr;
    QPushButton *m_stop = nullptr;
    QPushButton *m_clear = nullptr;
    QLabel *m_status = nullptr;
    QTableWidget *m_table = nullptr;
};

} // namespace quadrobot::settings
