// SPDX-License-Identifier: GPL-3.0-or-later
// End to end: the real quadrobot executable, offscreen, driven by a ScriptedInput device.
#include "apprun.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

using e2e::AppRun;
using e2e::ofType;
using e2e::runApp;
const QString kLists = QStringLiteral(QUADROBOT_SOURCE_DIR "/config/lists/main.xml");

QString mainConfig(const QString &commands) {
    return QStringLiteral(R"(<?xml version="1.0"?>
<quadrobot version="1">
    <handlers>
        <handler plugin="ScriptedInput" id="script">
            <param name="commands" value="%1"/>
            <param name="startDelay" value="300"/>
        </handler>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="main">
        <screen id="main" type="ItemSelector" list="%2"/>
        <screen id="confirm" type="YesNoSelector" questions="Is that what you want?" next="main"/>
        <screen id="yesno" type="YesNoSelector"/>
    </screens>
</quadrobot>
)")
        .arg(commands, kLists);
}

} // namespace

TEST(QuadrobotApp, ScriptedInputSelectsCellTwelveOfTheGridAndAnswersYes) {
    QTemporaryDir dir;
    QString commands;
    for (int i = 0; i < 11; ++i)
        commands += QStringLiteral("60 moveForward;");
    commands += QStringLiteral("200 selectCurrent; 300 selectCurrent; 300 moveForward");
    const AppRun run = runApp(dir, mainConfig(commands), 5.0,
                           {QStringLiteral("--screenshots"), dir.filePath(QStringLiteral("shots"))});
    ASSERT_EQ(run.exitCode, 0) << run.output.toStdString();

    // The whole chain, device -> fuser -> screen -> selection -> next screen, in the stream.
    const auto received = ofType(run.events, "command_received");
    const auto forwarded = ofType(run.events, "command_forwarded");
    EXPECT_EQ(received.size(), 14);
    EXPECT_EQ(forwarded.size(), 14);
    for (const auto &e : received)
        EXPECT_EQ(e.value("device").toString(), "script");

    const auto selected = ofType(run.events, "item_selected");
    ASSERT_EQ(selected.size(), 2) << run.output.toStdString();
    EXPECT_EQ(selected[0].value("screen").toString(), "main");
    EXPECT_EQ(selected[0].value("index").toInt(), 11);
    EXPECT_EQ(selected[0].value("item").toString(), "Call nurse");
    EXPECT_EQ(selected[1].value("screen").toString(), "confirm");
    EXPECT_EQ(selected[1].value("item").toString(), "Yes");

    const auto answers = ofType(run.events, "answer");
    ASSERT_EQ(answers.size(), 1);
    EXPECT_EQ(answers[0].value("answer").toString(), "Yes");
    EXPECT_EQ(answers[0].value("question").toString(), "Is that what you want?");

    QStringList screens;
    for (const auto &e : ofType(run.events, "screen_shown"))
        screens.append(e.value("screen").toString());
    EXPECT_EQ(screens, (QStringList{"main", "confirm", "main"}));
    EXPECT_EQ(ofType(run.events, "item_current").size(), 11 + 0);

    // Events are in causal order with increasing sequence numbers.
    qint64 seq = 0;
    for (const auto &e : run.events) {
        EXPECT_GT(e.value("seq").toInteger(), seq);
        seq = e.value("seq").toInteger();
    }

    // The session log has ISO-8601 millisecond timestamps and says what was loaded.
    static const QRegularExpression iso(QStringLiteral(
        R"(^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}[+-]\d\d:\d\d \[info\] \[core\.handlers\] handler script \(ScriptedInput\) created$)"),
        QRegularExpression::MultilineOption);
    EXPECT_TRUE(iso.match(run.sessionLog).hasMatch()) << run.sessionLog.toStdString();

    // Screenshots were taken of what the patient saw.
    EXPECT_FALSE(QDir(dir.filePath(QStringLiteral("shots"))).entryList({QStringLiteral("*.png")}).isEmpty());
}

TEST(QuadrobotApp, BrokenConfigurationFallsBackToTheSafeSetupAndSaysWhere) {
    QTemporaryDir dir;
    const AppRun run = runApp(dir, QStringLiteral("<quadrobot version=\"1\">\n  <handlers>\n    <handler plugin=\"KeySwitch\">\n</quadrobot>\n"), 1.5);
    EXPECT_EQ(run.exitCode, 0) << run.output.toStdString();
    EXPECT_TRUE(run.sessionLog.contains(QStringLiteral("quadrobot.xml:4:"))) << run.sessionLog.toStdString();
    EXPECT_TRUE(run.sessionLog.contains(QStringLiteral("built-in safe setup")));
    ASSERT_EQ(ofType(run.events, "config_fallback").size(), 1);
    const auto shown = ofType(run.events, "screen_shown");
    ASSERT_EQ(shown.size(), 1);
    EXPECT_EQ(shown[0].value("screen_type").toString(), "YesNoSelector");
    // The file the therapist wrote is untouched.
    QFile config(dir.filePath(QStringLiteral("quadrobot.xml")));
    ASSERT_TRUE(config.open(QIODevice::ReadOnly));
    EXPECT_TRUE(config.readAll().startsWith("<quadrobot version=\"1\">\n  <handlers>"));
}

TEST(QuadrobotApp, AMissingPluginIsReportedAndTheOtherDevicesWork) {
    QTemporaryDir dir;
    QString config = mainConfig(QStringLiteral("50 moveForward; 50 selectCurrent"));
    config.replace(QStringLiteral("<handlers>"),
                   QStringLiteral("<handlers>\n        <handler plugin=\"TelepathyHeadset\" id=\"mind\"/>"));
    const AppRun run = runApp(dir, config, 2.0);
    EXPECT_EQ(run.exitCode, 0);
    const auto failed = ofType(run.events, "plugin_failed");
    ASSERT_EQ(failed.size(), 1);
    EXPECT_EQ(failed[0].value("device").toString(), "mind");
    EXPECT_EQ(failed[0].value("reason").toString(), "not_found");
    EXPECT_TRUE(run.sessionLog.contains(QStringLiteral("TelepathyHeadset")));
    ASSERT_EQ(ofType(run.events, "item_selected").size(), 1);
    EXPECT_EQ(ofType(run.events, "item_selected")[0].value("item").toString(), "Food");
}

TEST(QuadrobotApp, ReplayingARecordedSessionReproducesItsCommandsAndSelections) {
    // Record: a scripted session. Replay: a ScriptedInput fed with that session's event
    // stream must produce the same command sequence and land on the same items.
    QTemporaryDir first;
    const AppRun original = runApp(first, mainConfig(QStringLiteral(
        "50 moveForward; 120 moveForward; 80 moveBackward; 150 moveForward; 100 selectCurrent")), 2.5);
    ASSERT_EQ(original.exitCode, 0);
    const QString recording = QDir(first.filePath(QStringLiteral("logs")))
                                  .entryInfoList({QStringLiteral("events-*.jsonl")})
                                  .value(0)
                                  .absoluteFilePath();
    ASSERT_FALSE(recording.isEmpty());
    QTemporaryDir second;
    QString config = mainConfig(QStringLiteral("0 moveForward"));
    config.replace(QStringLiteral("<param name=\"commands\" value=\"0 moveForward\"/>"),
                   QStringLiteral("<param name=\"replay\" value=\"%1\"/>").arg(recording));
    const AppRun replay = runApp(second, config, 2.5);
    ASSERT_EQ(replay.exitCode, 0) << replay.output.toStdString();
    auto commands = [](const AppRun &r) {
        QStringList c;
        for (const auto &e : ofType(r.events, "command_forwarded"))
            c.append(e.value("command").toString());
        return c;
    };
    auto items = [](const AppRun &r, const char *type) {
        QStringList c;
        for (const auto &e : ofType(r.events, type))
            c.append(e.value("item").toString());
        return c;
    };
    EXPECT_EQ(commands(replay), commands(original));
    EXPECT_EQ(commands(original).size(), 5);
    EXPECT_EQ(items(replay, "item_current"), items(original, "item_current"));
    EXPECT_EQ(items(replay, "item_selected"), items(original, "item_selected"));
    EXPECT_EQ(items(original, "item_selected"), QStringList{"Pain"});
}
