// SPDX-License-Identifier: GPL-3.0-or-later
// Settings' "Apply to running app" (Ctrl+R, issue 7) against the real quadrobot executable:
// the edit is saved and the running app reloads it; a running app that refuses keeps its
// configuration and Settings says why; with no app running Settings says it applies at start.
#include "quadrobot/core/controlchannel.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/settings/mainwindow.h"
#include "quadrobot/settings/profilestore.h"
#include "settings_test_support.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocalSocket>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

const char *kConfig = R"(<?xml version="1.0"?>
<quadrobot version="1">
    <style fullScreen="false" fontSize="30"/>
    <handlers>
        <handler plugin="KeySwitch" id="keys"/>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="q">
        <screen id="q" type="YesNoSelector" questions="Are you comfortable?"/>
    </screens>
</quadrobot>
)";

QList<QJsonObject> events(const QString &logDir, const char *type) {
    QList<QJsonObject> out;
    const QDir logs(logDir);
    for (const QString &name : logs.entryList({QStringLiteral("events-*.jsonl")})) {
        QFile f(logs.filePath(name));
        if (!f.open(QIODevice::ReadOnly))
            continue;
        for (const QByteArray &line : f.readAll().split('\n')) {
            const QJsonObject e = QJsonDocument::fromJson(line).object();
            if (e.value("type").toString() == QLatin1String(type))
                out.append(e);
        }
    }
    return out;
}

/// Waits (without blocking the GUI) for the event stream to hold \a type \a count times.
bool waitForEvent(const QString &logDir, const char *type, int count, int timeoutMs = 20000) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (events(logDir, type).size() >= count)
            return true;
        QTest::qWait(50);
    }
    return false;
}

class ApplyTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureWidgetsApp();
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("quadrobot.xml"));
        m_logs = m_dir.filePath(QStringLiteral("logs"));
        QFile f(m_path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(kConfig);
        f.close();
        m_catalog = std::make_unique<PluginCatalog>(
            QStringList{QStringLiteral(QUADROBOT_PLUGIN_DIR)});
        m_catalog->scan();
        m_store = std::make_unique<ProfileStore>(m_dir.filePath(QStringLiteral("profiles")));
        m_window = std::make_unique<MainWindow>(m_catalog.get(), m_store.get(), m_dir.path());
        ASSERT_TRUE(m_window->openConfig(m_path)) << m_window->statusText().toStdString();
        m_window->show();
        QApplication::setActiveWindow(m_window.get());
        ASSERT_TRUE(QTest::qWaitForWindowActive(m_window.get()));
    }
    void TearDown() override {
        m_window.reset();
        if (m_app.state() != QProcess::NotRunning) {
            m_app.terminate();
            m_app.waitForFinished(10000);
        }
    }

    void startApp() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        m_app.setProcessEnvironment(env);
        m_app.setProcessChannelMode(QProcess::MergedChannels);
        m_app.start(QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot"),
                    {QStringLiteral("--config"), m_path, QStringLiteral("--log-dir"), m_logs,
                     QStringLiteral("--duration"), QStringLiteral("60")});
        ASSERT_TRUE(m_app.waitForStarted(10000));
        // Running once its command channel accepts a connection.
        QElapsedTimer t;
        t.start();
        bool open = false;
        while (!open && t.elapsed() < 20000) {
            QLocalSocket probe;
            probe.connectToServer(ControlServer::serverName(m_path));
            open = probe.waitForConnected(100);
            if (!open)
                QTest::qWait(50);
        }
        ASSERT_TRUE(open) << m_app.readAll().toStdString();
    }

    void press(Qt::Key key, Qt::KeyboardModifiers mods = Qt::NoModifier) {
        QWidget *target = QApplication::focusWidget();
        QTest::keyClick(target ? target : m_window.get(), key, mods);
        QApplication::processEvents();
    }

    QTemporaryDir m_dir;
    QString m_path;
    QString m_logs;
    QProcess m_app;
    std::unique_ptr<PluginCatalog> m_catalog;
    std::unique_ptr<ProfileStore> m_store;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(ApplyTest, CtrlRSavesAndTheRunningAppReloads) {
    startApp();
    m_window->model()->setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"),
                                    QStringLiteral("64"));
    press(Qt::Key_R, Qt::ControlModifier);
    EXPECT_TRUE(m_window->statusText().startsWith(QStringLiteral("The running app applied")))
        << m_window->statusText().toStdString();
    EXPECT_FALSE(m_window->model()->isModified()); // saved first
    ASSERT_TRUE(waitForEvent(m_logs, "config_reloaded", 1));
    QFile saved(m_path);
    ASSERT_TRUE(saved.open(QIODevice::ReadOnly));
    EXPECT_TRUE(saved.readAll().contains("fontSize=\"64\""));
}

TEST_F(ApplyTest, ARefusalIsShownAndTheAppKeepsItsConfiguration) {
    startApp();
    // Saved by Settings, then broken by another editor before the app is told to reload: the
    // refusal comes from the app, with the position of the problem.
    m_window->model()->setScreenAttribute(0, QStringLiteral("questions"), QStringLiteral("Tea?"));
    ASSERT_TRUE(m_window->save()) << m_window->statusText().toStdString();
    QFile f(m_path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write("<quadrobot version=\"1\">\n  <handlers>\n</quadrobot>\n"); // broken meanwhile
    f.close();
    QTest::qWait(200); // the window follows the file (no edits of its own)
    EXPECT_FALSE(m_window->applyToRunningApp());
    EXPECT_TRUE(m_window->statusText().contains(QStringLiteral("kept its previous configuration")))
        << m_window->statusText().toStdString();
    EXPECT_TRUE(m_window->statusText().contains(QStringLiteral("quadrobot.xml:3:")))
        << m_window->statusText().toStdString();
    ASSERT_TRUE(waitForEvent(m_logs, "config_reload_failed", 1));
    EXPECT_EQ(m_app.state(), QProcess::Running);
}

TEST_F(ApplyTest, WithoutARunningAppTheFileIsSavedForTheNextStart) {
    m_window->model()->setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"),
                                    QStringLiteral("50"));
    EXPECT_FALSE(m_window->applyToRunningApp());
    EXPECT_FALSE(m_window->model()->isModified());
    EXPECT_TRUE(m_window->statusText().contains(QStringLiteral("No running app")))
        << m_window->statusText().toStdString();
}

} // namespace
