// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/config.h"
#include "quadrobot/core/screen.h"

#include <QObject>
#include <QStringList>

#include <map>
#include <memory>

namespace quadrobot {

class HandlerManager;

/// Owns the configured screens, knows which one is current, and on every change reconnects
/// the fuser to it (HandlerManager::connectGUI) and records screen_shown.
class Navigator : public QObject {
    Q_OBJECT
    Q_PROPERTY(QObject *currentScreen READ currentScreen NOTIFY currentScreenChanged)
    Q_PROPERTY(QUrl currentView READ currentView NOTIFY currentScreenChanged)
public:
    explicit Navigator(HandlerManager *handlers, QObject *parent = nullptr);
    ~Navigator() override;

    /// Creates every configured screen; returns a message per screen that could not be
    /// created (those are skipped; the others work).
    QStringList createScreens(const AppConfig &config);

    using ScreenMap = std::map<QString, std::unique_ptr<Screen>>;
    /// Makes every screen of \a config without adopting it; *problems gets a message per
    /// screen that could not be made (a configuration reload is refused then, issue 7).
    static ScreenMap buildScreens(const AppConfig &config, QStringList *problems);
    /// Takes \a screens instead of the current ones (a reload) and returns the old ones, to be
    /// destroyed once the view has let go of them. Nothing is current until show().
    ScreenMap replaceScreens(ScreenMap screens);
    /// The devices a reload created instead of the previous ones.
    void setHandlers(HandlerManager *handlers) { m_handlers = handlers; }
    /// Shows screen \a id ("@back": the previous one). False and *error if there is none.
    bool show(const QString &id, QString *error = nullptr);

    Screen *screen(const QString &id) const;
    QStringList screenIds() const;
    Screen *current() const { return m_current; }
    QObject *currentScreen() const { return m_current; }
    QUrl currentView() const;

signals:
    void currentScreenChanged();
    /// A screen asked for a screen that does not exist (shown to the user).
    void navigationFailed(const QString &message);
    /// replaceScreens() put new screen objects in place (listeners attach to them again).
    void screensReplaced();

private:
    void wire(Screen *screen);

    HandlerManager *m_handlers;
    std::map<QString, std::unique_ptr<Screen>> m_screens;
    Screen *m_current = nullptr;
    QStringList m_history;
};

} // namespace quadrobot
