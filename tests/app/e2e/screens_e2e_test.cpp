// SPDX-License-Identifier: GPL-3.0-or-later
// The two tasks of thesis 5.2 end to end, on the real executable driven by ScriptedInput:
// type "chest" on the T9 keyboard, leave with Exit, and select cell 12 of the 4x4 grid.
// Asserts on the event stream, as the analyst's report does.
#include "apprun.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

using e2e::ofType;
const QString kConfig = QStringLiteral(QUADROBOT_SOURCE_DIR "/config");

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
    const e2e::AppRun run = e2e::runApp(dir, config(commands), 7.0);
    EXPECT_EQ(run.exitCode, 0);
    const QString &output = run.output;
    const auto &events = run.events;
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
