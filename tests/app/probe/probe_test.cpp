// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-probe, the administrator's device check, run as a real process.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <gtest/gtest.h>

namespace {

struct ProbeRun {
    int exitCode = -1;
    QList<QJsonObject> lines;
    QString errors;
};

ProbeRun probe(const QStringList &args) {
    QProcess p;
    p.start(QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot-probe"), args);
    EXPECT_TRUE(p.waitForFinished(30000));
    ProbeRun r;
    r.exitCode = p.exitCode();
    r.errors = QString::fromUtf8(p.readAllStandardError());
    for (const QByteArray &line : p.readAllStandardOutput().split('\n')) {
        if (!line.isEmpty())
            r.lines.append(QJsonDocument::fromJson(line).object());
    }
    return r;
}

} // namespace

TEST(Probe, PrintsEveryCommandOfOnePluginAsAJsonLine) {
    const auto r = probe({"--plugin", "AutoScroll", "--id", "scan", "--param", "interval=200",
                          "--duration", "1.1"});
    ASSERT_EQ(r.exitCode, 0) << r.errors.toStdString();
    int commands = 0;
    bool connected = false;
    for (const auto &l : r.lines) {
        if (l.value("type").toString() == "command_received") {
            ++commands;
            EXPECT_EQ(l.value("device").toString(), "scan");
            EXPECT_EQ(l.value("command").toString(), "moveForward");
            EXPECT_FALSE(l.value("t").toString().isEmpty());
        }
        if (l.value("type").toString() == "device_health" &&
            l.value("health").toString() == "connected")
            connected = true;
    }
    EXPECT_TRUE(connected);
    EXPECT_GE(commands, 4);
    EXPECT_LE(commands, 5);
}

TEST(Probe, RejectedParametersSayWhyAndExitWithOne) {
    const auto r = probe({"--plugin", "AutoScroll", "--param", "interval=50", "--duration", "0.2"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.errors.contains("interval: 50 is below the minimum 200 ms")) << r.errors.toStdString();
}

TEST(Probe, ListsInstalledPluginsWithTheirParameters) {
    const auto r = probe({"--list"});
    ASSERT_EQ(r.exitCode, 0);
    bool found = false;
    for (const auto &l : r.lines) {
        if (l.value("name").toString() == "AutoScroll") {
            found = true;
            EXPECT_EQ(l.value("kind").toString(), "controlHandler");
            EXPECT_FALSE(l.value("parameters").toArray().isEmpty());
        }
    }
    EXPECT_TRUE(found);
}

TEST(Probe, LoadsTheHandlersOfAConfiguration) {
    const auto r = probe({"--config", QStringLiteral(QUADROBOT_SOURCE_DIR "/config/quadrobot.xml"),
                          "--duration", "0.5"});
    ASSERT_EQ(r.exitCode, 0) << r.errors.toStdString();
    QStringList devices;
    for (const auto &l : r.lines) {
        if (l.value("type").toString() == "device_health")
            devices.append(l.value("device").toString());
    }
    EXPECT_TRUE(devices.contains("keyboard"));
    EXPECT_TRUE(devices.contains("autoscroll"));
}

TEST(Probe, BadArgumentsExitWithTwo) {
    EXPECT_EQ(probe({}).exitCode, 2);
    EXPECT_EQ(probe({"--plugin", "AutoScroll", "--param", "novalue"}).exitCode, 2);
}
