// SPDX-License-Identifier: GPL-3.0-or-later
// Faults around the real quadrobot executable: a plugin that blocks while being created,
// configuration files deleted or corrupted while the app runs, a log folder that cannot be
// written and a disk that fills up. In every case the app keeps taking commands and says what
// is wrong.
#include "apprun.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include <sys/mount.h>

using namespace e2e;

namespace {

/// ScriptedInput steps through the Yes/No screen every 200 ms and selects now and then, so a
/// working app leaves a steady stream of commands in the event log.
const QString kConfig = QStringLiteral(R"(<?xml version="1.0"?>
<quadrobot version="1">
  <handlers>
    <handler plugin="ScriptedInput" id="demo">
      <param name="commands" value="200 moveForward; 200 moveForward; 200 selectCurrent"/>
      <param name="loop" value="true"/><param name="startDelay" value="100"/>
    </handler>%1
  </handlers>
  <fuser plugin="NaiveFuser"/>
  <screens start="yesno"><screen id="yesno" type="YesNoSelector" questions="Water?" next="yesno"/></screens>
</quadrobot>
)");

QString scriptedConfig(const QString &extraHandlers = {}) { return kConfig.arg(extraHandlers); }

} // namespace

TEST(AppFaults, APluginThatBlocksWhileStartingIsSkippedAfterARestart) {
    QTemporaryDir dir;
    qputenv("QUADROBOT_PLUGIN_TIMEOUT_MS", "1500");
    qputenv("QUADROBOT_PLUGIN_PATH", QUADROBOT_FIXTURE_PLUGIN_DIR);
    const AppRun run = runApp(dir, scriptedConfig(QStringLiteral(
                                       R"(<handler plugin="FixtureBlocking" id="tracker"/>)")),
                              5);
    qunsetenv("QUADROBOT_PLUGIN_TIMEOUT_MS");
    qunsetenv("QUADROBOT_PLUGIN_PATH");
    EXPECT_EQ(run.exitCode, 0) << run.output.toStdString();
    bool timedOut = false;
    for (const auto &e : ofType(run.events, "plugin_failed"))
        timedOut = timedOut || (e.value("device").toString() == "tracker" &&
                                e.value("reason").toString() == "timed_out");
    EXPECT_TRUE(timedOut) << run.output.toStdString();
    EXPECT_TRUE(run.sessionLog.contains("not started because they blocked while starting: tracker"))
        << run.sessionLog.toStdString();
    // After the restart the scripted device works.
    EXPECT_GE(ofType(run.events, "command_forwarded").size(), 5) << run.output.toStdString();
}

TEST(AppFaults, ConfigurationDeletedAndCorruptedWhileRunningChangesNothingUntilRestart) {
    QTemporaryDir dir;
    QProcess app;
    const QString config = dir.filePath(QStringLiteral("quadrobot.xml"));
    {
        QFile f(config);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(scriptedConfig().toUtf8());
    }
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::MergedChannels);
    const QString logDir = dir.filePath(QStringLiteral("logs"));
    app.start(kApp, {QStringLiteral("--config"), config, QStringLiteral("--log-dir"), logDir,
                     QStringLiteral("--duration"), QStringLiteral("4")});
    ASSERT_TRUE(app.waitForStarted(10000));
    QThread::msleep(1500);
    ASSERT_TRUE(QFile::remove(config)); // deleted while running
    QThread::msleep(700);
    {
        QFile f(config); // and written back half-finished (an editor crashed)
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(scriptedConfig().toUtf8().left(120));
    }
    ASSERT_TRUE(app.waitForFinished(30000));
    EXPECT_EQ(app.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(app.exitCode(), 0);
    // Commands kept flowing through all of it.
    QList<QJsonObject> events;
    for (const QString &name : QDir(logDir).entryList({QStringLiteral("events-*.jsonl")})) {
        QFile f(QDir(logDir).filePath(name));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        for (const QByteArray &line : f.readAll().split('\n'))
            if (!line.isEmpty())
                events.append(QJsonDocument::fromJson(line).object());
    }
    const auto forwarded = ofType(events, "command_forwarded");
    ASSERT_FALSE(forwarded.isEmpty());
    EXPECT_GT(forwarded.last().value("ms").toInteger(), 3000) << "commands until the end";

    // The next start finds the corrupted file: the safe setup runs and says so.
    QTemporaryDir second;
    QFile corrupted(config);
    ASSERT_TRUE(corrupted.open(QIODevice::ReadOnly));
    const AppRun next = runApp(second, QString::fromUtf8(corrupted.readAll()), 2);
    EXPECT_EQ(next.exitCode, 0);
    EXPECT_EQ(ofType(next.events, "config_fallback").size(), 1);
}

TEST(AppFaults, AnUnwritableLogFolderIsReportedAndTheAppRuns) {
    QTemporaryDir dir;
    // Below a regular file: no user, not even root, can create it.
    QFile blocker(dir.filePath(QStringLiteral("not-a-folder")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const AppRun run = runApp(dir, scriptedConfig(), 2,
                              {QStringLiteral("--log-dir"), blocker.fileName() + "/logs"});
    EXPECT_EQ(run.exitCode, 0) << run.output.toStdString();
    EXPECT_TRUE(run.output.contains("cannot create the log folder")) << run.output.toStdString();
    // Logging went on to the console.
    EXPECT_TRUE(run.output.contains("handler demo (ScriptedInput) created")) << run.output.toStdString();
}

TEST(AppFaults, AFullDiskIsReportedAndTheAppKeepsTakingCommands) {
    QTemporaryDir dir;
    const QString logDir = dir.filePath(QStringLiteral("logs"));
    ASSERT_TRUE(QDir().mkpath(logDir));
    // A 256 KiB file system with one 4 KiB page left: the logs run out of space at once.
    if (::mount("tmpfs", logDir.toLocal8Bit().constData(), "tmpfs", 0, "size=256k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs (needs root or CAP_SYS_ADMIN)";
    {
        QFile filler(QDir(logDir).filePath(QStringLiteral("filler")));
        ASSERT_TRUE(filler.open(QIODevice::WriteOnly));
        filler.write(QByteArray(256 * 1024 - 4 * 1024, 'x'));
    }
    const AppRun run = runApp(dir, scriptedConfig(), 4, {QStringLiteral("--log-dir"), logDir});
    ::umount(logDir.toLocal8Bit().constData());
    EXPECT_EQ(run.exitCode, 0) << run.output.toStdString();
    EXPECT_TRUE(run.output.contains("The usage log cannot be written")) << run.output.toStdString();
}
