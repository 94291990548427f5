// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/tryitpanel.h"

#include "quadrobot/core/handlermanager.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/plugin/eventlog.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonObject>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace quadrobot::settings {
namespace {

// The panel is for a session of a few minutes; older rows scroll away so a device that
// floods commands (a noisy EEG threshold) cannot grow memory without bound.
constexpr int kMaxRows = 2000;

} // namespace

TryItPanel::TryItPanel(ConfigModel *model, PluginCatalog *catalog, QWidget *parent)
    : QWidget(parent), m_model(model), m_catalog(catalog) {
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("Start the configured devices without saving and watch what "
                                "each one sends. Use the switch, look, blow or speak as the "
                                "patient would. Key switches react to keys pressed in this "
                                "window."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *buttons = new QHBoxLayout;
    m_start = new QPushButton(tr("&Start devices"), this);
    m_start->setObjectName(QStringLiteral("tryStart"));
    m_stop = new QPushButton(tr("S&top"), this);
    m_stop->setObjectName(QStringLiteral("tryStop"));
    m_stop->setEnabled(false);
    m_clear = new QPushButton(tr("C&lear"), this);
    buttons->addWidget(m_start);
    buttons->addWidget(m_stop);
    buttons->addWidget(m_clear);
    buttons->addStretch();
    layout->addLayout(buttons);
    m_status = new QLabel(tr("Stopped."), this);
    m_status->setObjectName(QStringLiteral("tryStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    m_table = new QTableWidget(0, 4, this);
    m_table->setObjectName(QStringLiteral("tryEvents"));
    m_table->setHorizontalHeaderLabels({tr("Time (ms)"), tr("Device"), tr("Plugin"), tr("What")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setAccessibleName(tr("Commands received"));
    layout->addWidget(m_table, 1);
    connect(m_start, &QPushButton::clicked, this, &TryItPanel::start);
    connect(m_stop, &QPushButton::clicked, this, &TryItPanel::stop);
    connect(m_clear, &QPushButton::clicked, this, [this] { m_table->setRowCount(0); });
}

TryItPanel::~TryItPanel() { stop(); }

bool TryItPanel::start() {
    stop();
    const auto config = m_model->appConfig();
    if (!config) {
        m_status->setText(tr("The configuration has problems; fix the fields marked in red "
                             "first."));
        return false;
    }
    // Events can be recorded from a device thread; rows are added on the GUI thread.
    QPointer<TryItPanel> self(this);
    m_observer = EventLog::addObserver([self](const QJsonObject &event) {
        QMetaObject::invokeMethod(
            qApp, [self, event] {
                if (self)
                    self->onEvent(event);
            },
            Qt::QueuedConnection);
    });
    m_clock.start();
    m_manager = std::make_unique<HandlerManager>(m_catalog);
    const auto report = m_manager->loadHandlers(*config);
    QStringList problems;
    for (const auto &e : report.errors)
        problems.append(e.toString());
    for (const auto &w : report.warnings)
        problems.append(w);
    if (m_manager->handlers().isEmpty()) {
        m_status->setText(tr("No device could be started. %1").arg(problems.join(QLatin1Char(' '))));
        stop();
        return false;
    }
    m_manager->startAll();
    QStringList names;
    for (const auto *h : m_manager->handlers())
        names.append(h->instanceId());
    m_status->setText(tr("Running: %1.%2")
                          .arg(names.join(QStringLiteral(", ")),
                               problems.isEmpty() ? QString()
                                                  : QLatin1Char(' ') + problems.join(QLatin1Char(' '))));
    // Stop gets the focus before Start is disabled, so the keyboard focus is never lost.
    m_stop->setEnabled(true);
    if (m_start->hasFocus())
        m_stop->setFocus();
    m_start->setEnabled(false);
    return true;
}

void TryItPanel::stop() {
    if (m_observer >= 0) {
        EventLog::removeObserver(m_observer);
        m_observer = -1;
    }
    const bool wasRunning = m_manager != nullptr;
    m_manager.reset();
    if (m_start) {
        m_start->setEnabled(true);
        if (m_stop->hasFocus())
            m_start->setFocus();
        m_stop->setEnabled(false);
        if (wasRunning)
            m_status->setText(tr("Stopped."));
    }
}

void TryItPanel::onEvent(const QJsonObject &event) {
    const QString type = event.value(QLatin1String("type")).toString();
    QString what;
    if (type == QLatin1String("command_received")) {
        what = event.value(QLatin1String("command")).toString();
        if (event.contains(QLatin1String("x")))
            what += QStringLiteral(" (%1, %2)")
                        .arg(event.value(QLatin1String("x")).toDouble(), 0, 'f', 0)
                        .arg(event.value(QLatin1String("y")).toDouble(), 0, 'f', 0);
    } else if (type == QLatin1String("command_suppressed")) {
        what = tr("%1 suppressed by the fuser: %2")
                   .arg(event.value(QLatin1String("command")).toString(),
                        event.value(QLatin1String("reason")).toString());
    } else if (type == QLatin1String("device_health")) {
        what = tr("device %1 %2")
                   .arg(event.value(QLatin1String("health")).toString(),
                        event.value(QLatin1String("message")).toString());
    } else if (type == QLatin1String("plugin_failed")) {
        what = tr("could not start: %1").arg(event.value(QLatin1String("message")).toString());
    } else {
        return;
    }
    if (m_table->rowCount() >= kMaxRows)
        m_table->removeRow(0);
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    const QStringList cells{QString::number(m_clock.elapsed()),
                            event.value(QLatin1String("device")).toString(),
                            event.value(QLatin1String("plugin")).toString(), what};
    for (int c = 0; c < cells.size(); ++c)
        m_table->setItem(row, c, new QTableWidgetItem(cells[c]));
    m_table->scrollToBottom();
}

} // namespace quadrobot::settings
