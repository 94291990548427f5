// SPDX-License-Identifier: GPL-3.0-or-later
// The two tasks of thesis 5.2 end to end, on the real executable driven by ScriptedInput:
// type "chest" on the T9 keyboard, leave with Exit, and select cell 12 of the 4x4 grid.
// Asserts on the event stream, as the analyst's report does.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

const QString kApp = QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot");
const QString kConfig = QStringLiteral(QUADROBOT_SOURCE_DIR "/config");

QList<QJsonObject> runApp(const QTemporaryDir &dir, const QString &configText, double seconds,
                          QString *output) {
    const QString configPath = dir.filePath(QStringLiteral("quadrobot.xml"));
    QFile config(configPath);
    EXPECT_TRUE(config.open(QIODevice::WriteOnly));
    config.write(configText.toUtf8());
    config.close();
    const QString logDir = dir.filePath(QStringLiteral("logs"));
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::MergedChannels);
    app.start(kApp, {QStringLiteral("--config"), configPath, QStringLiteral("--log-dir"), logDir,
                     QStringLiteral("--duration"), QString::number(seconds)});
    EXPECT_TRUE(app.waitForStarted(10000));
    EXPECT_TRUE(app.waitForFinished(static_cast<int>(seconds * 1000) + 30000));
    EXPECT_EQ(app.exitCode(), 0);
    *output = QString::fromUtf8(app.readAll());
    QList<QJsonObject> events;
    const QDir logs(logDir);
    for (const QString &name : logs.entryList({QStringLiteral("events-*.jsonl")})) {
        QFile f(logs.filePath(name));
        EXPECT_TRUE(f.open(QIODevice::ReadOnly));
        for (const QByteArray &line : f.readAll().split('\n'))
            if (!line.isEmpty())
                events.append(QJsonDocument::fromJson(line).object());
    }
    return events;
}

QList<QJsonObject> ofType(const QList<QJsonObject> &events, const char *type) {
    QList<QJsonObject> out;
    for (const auto &e : events)
        if (e.value("type").toString() == QLatin1String(type))
            out.append(e);
    return out;
}

QString config(const QString &commands) {
    return QStringLiteral(R"(<?xml version="1.0"?>
<quadrobot version="1">
    <style fullScreen="false"/>
    <handlers>
        <handler plugin="ScriptedInput" id="sippuff">
            <param name="commands" value="%1"/>
            <param name="startDelay" value="400"/>
        </handler>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="keyboard">
        <screen id="keyboard" type="TextInput" layout="%2/layouts/t9.xml" exit="main"/>
        <screen id="main" type="ItemSelector" list="%2/lists/main.xml"/>
        <screen id="confirm" type="YesNoSelector" questions="Is that what you want?" next="main"/>
    </screens>
</quadrobot>
)")
        .arg(commands, kConfig);
}

/// "N x COMMAND" steps 80 ms apart (well inside the T9 multi-tap timeout of 1.5 s).
QString steps(std::initializer_list<std::pair<int, const char *>> parts) {
    QStringList out;
    for (const auto &[n, command] : parts)
        for (int i = 0; i < n; ++i)
            out.append(QStringLiteral("80 %1").arg(QLatin1String(command)));
    return out.join(QStringLiteral("; "));
}

} // namespace

TEST(ThesisTasks, TypeChestOnT9ThenSelectCellTwelve) {
    QTemporaryDir dir;
    // T9 keys: 0 ".,?!", 1 abc, 2 def, 3 ghi, 4 jkl, 5 mno, 6 pqrs, 7 tuv, 8 wxyz, 9 Space,
    // 10 Delete, 11 Clear, 12 Exit.
    const QString commands = steps({{1, "moveForward"}, {3, "selectCurrent"},   // c
                                    {2, "moveForward"}, {2, "selectCurrent"},   // h
                                    {1, "moveBackward"}, {2, "selectCurrent"},  // e
                                    {4, "moveForward"}, {4, "selectCurrent"},   // s
                                    {1, "moveForward"}, {1, "selectCurrent"},   // t
                                    {5, "moveForward"}, {1, "selectCurrent"},   // Exit
                                    {11, "moveForward"}, {1, "selectCurrent"}}); // cell 12
    QString output;
    const auto events = runApp(dir, config(commands), 7.0, &output);
    ASSERT_FALSE(events.isEmpty()) << output.toStdString();

    EXPECT_EQ(ofType(events, "command_received").size(), 27 + 12);
    const auto texts = ofType(events, "text_changed");
    ASSERT_FALSE(texts.isEmpty()) << output.toStdString();
    EXPECT_EQ(texts.last().value("text").toString(), "chest") << output.toStdString();
    EXPECT_EQ(texts.last().value("screen").toString(), "keyboard");
    // Exactly the letters typed and cycled: 5 first taps + 7 further multi-taps.
    int keys = 0, taps = 0;
    for (const auto &t : texts) {
        keys += t.value("cause").toString() == QLatin1String("key");
        taps += t.value("cause").toString() == QLatin1String("multitap");
    }
    EXPECT_EQ(keys, 5);
    EXPECT_EQ(taps, 7);

    QStringList shown;
    for (const auto &e : ofType(events, "screen_shown"))
        shown.append(e.value("screen").toString());
    EXPECT_EQ(shown, (QStringList{"keyboard", "main", "confirm"}));

    const auto selected = ofType(events, "item_selected");
    ASSERT_FALSE(selected.isEmpty());
    EXPECT_EQ(selected.last().value("screen").toString(), "main");
    EXPECT_EQ(selected.last().value("index").toInt(), 11);
    EXPECT_EQ(selected.last().value("item").toString(), "Call nurse");
}
