// SPDX-License-Identifier: GPL-3.0-or-later
#include "scriptedinput.h"

#include <QCoreApplication>
#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace quadrobot;
using quadrobot::plugins::ScriptedInput;

TEST(ScriptedInput, ParsesStepsWithCommentsAndCoordinates) {
    QString error;
    const auto steps = ScriptedInput::parse(
        QStringLiteral("# demo\n0 moveForward\n250 cursorCoordinates 10.5 20 # gaze\n;100 selectCurrent"),
        &error);
    ASSERT_TRUE(error.isEmpty()) << error.toStdString();
    ASSERT_EQ(steps.size(), 3);
    EXPECT_EQ(steps[1].delayMs, 250);
    EXPECT_EQ(steps[1].command.type, CommandType::CursorCoordinates);
    EXPECT_EQ(steps[1].command.point, QPointF(10.5, 20));
    EXPECT_EQ(steps[2].command.type, CommandType::SelectCurrent);
}

TEST(ScriptedInput, BadStepsNameTheStep) {
    QString error;
    EXPECT_TRUE(ScriptedInput::parse(QStringLiteral("0 moveForward\nsoon selectCurrent"), &error).isEmpty());
    EXPECT_TRUE(error.startsWith("step 2:")) << error.toStdString();
    EXPECT_TRUE(ScriptedInput::parse(QStringLiteral("0 jump"), &error).isEmpty());
    EXPECT_TRUE(error.contains("expected a command"));
    EXPECT_TRUE(ScriptedInput::parse(QStringLiteral("0 cursorCoordinates 5"), &error).isEmpty());
    EXPECT_TRUE(error.contains("X Y"));
}

TEST(ScriptedInput, PlaysTheScriptInOrderAndFinishes) {
    static int argc = 1;
    static char name[] = "scriptedinput_test";
    static char *argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    QString error;
    ScriptedInput input(ScriptedInput::parse(QStringLiteral("5 moveForward; 5 moveBackward; 5 selectCurrent"), &error),
                        0, false);
    QStringList order;
    QObject::connect(&input, &IControlHandler::moveForward, [&] { order << "f"; });
    QObject::connect(&input, &IControlHandler::moveBackward, [&] { order << "b"; });
    QObject::connect(&input, &IControlHandler::selectCurrent, [&] { order << "s"; });
    QSignalSpy done(&input, &ScriptedInput::scriptFinished);
    input.start();
    ASSERT_TRUE(done.wait(3000));
    EXPECT_EQ(order, (QStringList{"f", "b", "s"}));
    EXPECT_EQ(input.played(), 3);
    EXPECT_TRUE(input.finished());
}
