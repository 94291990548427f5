// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/application.h"

#include "quadrobot/plugin/eventlog.h"
#include "quadrobot/plugin/log.h"

#include <QJsonObject>

namespace quadrobot {

Application::Application(Options options, QObject *parent)
    : QObject(parent), m_options(std::move(options)) {}

Application::~Application() {
    // Screens disconnect from the fuser before handlers and fuser go away.
    m_navigator.reset();
    m_handlers.reset();
    m_catalog.reset();
    m_log.reset();
}

void Application::addProblem(const QString &message) {
    m_problems.append(message);
    emit alertChanged();
}

bool Application::start(QString *fatal) {
    QList<ConfigError> configErrors;
    QList<ConfigError> configWarnings;
    auto loaded = loadAppConfig(m_options.configPath);
    if (loaded.config) {
        m_config = *loaded.config;
        configWarnings = loaded.warnings;
    } else {
        configErrors = loaded.errors;
        m_config = AppConfig::safeDefault();
        m_safe = true;
    }
    if (!m_options.startScreen.isEmpty())
        m_config.startScreen = m_options.startScreen;

    m_log = std::make_unique<SessionLog>();
    QString logError;
    if (!m_log->open(m_config.logging, m_options.logDir, &logError))
        addProblem(logError);
    auto log = log::get("core.app");
    log->info("Quadrobot starting with {}", m_options.configPath.toStdString());
    for (const auto &e : configErrors) {
        log->error("configuration: {}", e.toString().toStdString());
        addProblem(e.toString());
    }
    if (m_safe) {
        const QString msg = QStringLiteral("The configuration %1 cannot be used; running the "
                                           "built-in safe setup (Space/arrow keys and auto-scan). "
                                           "Your file was not changed.")
                                .arg(m_options.configPath);
        log->error("{}", msg.toStdString());
        m_problems.prepend(msg);
        EventLog::record(QStringLiteral("config_fallback"),
                         {{QStringLiteral("config"), m_options.configPath},
                          {QStringLiteral("errors"), static_cast<int>(configErrors.size())}});
    }
    for (const auto &w : configWarnings)
        log->warn("configuration: {}", w.toString().toStdString());

    m_catalog = std::make_unique<PluginCatalog>(
        m_options.pluginDirs.isEmpty() ? PluginCatalog::defaultDirectories() : m_options.pluginDirs);
    m_catalog->scan();
    for (const auto &p : m_catalog->scanProblems())
        log->warn("plugin file: {}", p.toString().toStdString());

    m_handlers = std::make_unique<HandlerManager>(m_catalog.get());
    connect(m_handlers.get(), &HandlerManager::deviceHealthChanged, this,
            &Application::onDeviceHealth);
    const auto report = m_handlers->loadHandlers(m_config);
    for (const auto &e : report.errors)
        addProblem(QStringLiteral("Input %1 is not available: %2").arg(e.instanceId, e.message));
    for (const auto &w : report.warnings)
        log->warn("{}", w.toStdString());
    if (m_handlers->handlers().isEmpty())
        addProblem(QStringLiteral("No input device could be started."));

    m_navigator = std::make_unique<Navigator>(m_handlers.get());
    connect(m_navigator.get(), &Navigator::navigationFailed, this, [this](const QString &msg) {
        log::get("core.screens")->error("{}", msg.toStdString());
        addProblem(msg);
    });
    for (const QString &p : m_navigator->createScreens(m_config))
        addProblem(p);

    QString error;
    if (!m_navigator->show(m_config.startScreen, &error)) {
        addProblem(error);
        // Any screen is better than none.
        const QStringList ids = m_navigator->screenIds();
        if (ids.isEmpty() || !m_navigator->show(ids.first(), &error)) {
            *fatal = QStringLiteral("no screen can be shown: %1").arg(error);
            log->critical("{}", fatal->toStdString());
            return false;
        }
    }
    m_handlers->startAll();
    return true;
}

QVariantMap Application::style() const {
    const bool hc = m_config.style.theme == QLatin1String("high-contrast");
    // High contrast: white on black with a yellow highlight (WCAG AAA, 19:1); the default
    // theme keeps dark text on light cells (>= 7:1) with the configured highlight colour.
    return {{QStringLiteral("theme"), m_config.style.theme},
            {QStringLiteral("fontSize"), m_config.style.fontSize},
            {QStringLiteral("highlightColor"),
             hc ? QStringLiteral("#ffff00") : m_config.style.highlightColor},
            {QStringLiteral("highlightWidth"), m_config.style.highlightWidth},
            {QStringLiteral("background"), hc ? QStringLiteral("#000000") : QStringLiteral("#1d2733")},
            {QStringLiteral("cell"), hc ? QStringLiteral("#000000") : QStringLiteral("#f4f1e8")},
            {QStringLiteral("cellText"), hc ? QStringLiteral("#ffffff") : QStringLiteral("#101418")},
            {QStringLiteral("currentCell"), hc ? QStringLiteral("#303000") : QStringLiteral("#fff3b0")},
            {QStringLiteral("text"), hc ? QStringLiteral("#ffffff") : QStringLiteral("#f4f1e8")},
            {QStringLiteral("fullScreen"), m_config.style.fullScreen}};
}

QString Application::alert() const {
    QStringList lines;
    for (const QString &m : m_deviceAlerts)
        lines.append(m);
    if (!m_problems.isEmpty())
        lines.append(m_problems.first());
    return lines.join(QLatin1Char('\n'));
}

void Application::onDeviceHealth(const QString &id, DeviceHealth health, const QString &message) {
    if (health == DeviceHealth::Lost || health == DeviceHealth::Unavailable ||
        health == DeviceHealth::PoorSignal) {
        m_deviceAlerts.insert(id, message.isEmpty()
                                      ? QStringLiteral("%1: %2").arg(id, healthName(health))
                                      : message);
    } else {
        m_deviceAlerts.remove(id);
    }
    emit alertChanged();
}

} // namespace quadrobot
