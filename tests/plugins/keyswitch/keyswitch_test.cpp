// SPDX-License-Identifier: GPL-3.0-or-later
#include "keyswitch.h"

#include <QGuiApplication>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>

#include <gtest/gtest.h>

using namespace quadrobot;
using quadrobot::plugins::KeySwitch;

namespace {

void ensureApp() {
    static int argc = 1;
    static char name[] = "keyswitch_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QGuiApplication(argc, argv);
}

KeySwitch::Params defaults(int debounce = 0) {
    QString error;
    KeySwitch::Params p;
    p.forwardKeys = KeySwitch::parseKeys(QStringLiteral("Right,Tab"), &error);
    p.backwardKeys = KeySwitch::parseKeys(QStringLiteral("Left"), &error);
    p.selectKeys = KeySwitch::parseKeys(QStringLiteral("Space,Return"), &error);
    p.selectButton = Qt::LeftButton;
    p.debounceMs = debounce;
    return p;
}

} // namespace

TEST(KeySwitch, ParsesKeyNamesAndRejectsUnknownOnes) {
    QString error;
    EXPECT_EQ(KeySwitch::parseKeys(QStringLiteral("Space, F1 ,A"), &error),
              (QList<int>{Qt::Key_Space, Qt::Key_F1, Qt::Key_A}));
    EXPECT_TRUE(KeySwitch::parseKeys(QStringLiteral("Space,Banana"), &error).isEmpty());
    EXPECT_TRUE(error.contains("\"Banana\" is not a key name")) << error.toStdString();
}

TEST(KeySwitch, KeysPressedInTheWindowBecomeCommands) {
    ensureApp();
    KeySwitch sw(defaults());
    sw.start();
    QSignalSpy forward(&sw, &IControlHandler::moveForward);
    QSignalSpy backward(&sw, &IControlHandler::moveBackward);
    QSignalSpy select(&sw, &IControlHandler::selectCurrent);
    QWindow window;
    window.show();
    QTest::keyClick(&window, Qt::Key_Right);
    QTest::keyClick(&window, Qt::Key_Tab);
    QTest::keyClick(&window, Qt::Key_Left);
    QTest::keyClick(&window, Qt::Key_Space);
    QTest::keyClick(&window, Qt::Key_X); // not mapped
    QTest::mouseClick(&window, Qt::LeftButton);
    EXPECT_EQ(forward.size(), 2);
    EXPECT_EQ(backward.size(), 1);
    EXPECT_EQ(select.size(), 2);
}

TEST(KeySwitch, AutoRepeatAndBouncesAreOnePress) {
    ensureApp();
    KeySwitch sw(defaults(200));
    QSignalSpy select(&sw, &IControlHandler::selectCurrent);
    EXPECT_TRUE(sw.handleKey(Qt::Key_Space, false));
    EXPECT_FALSE(sw.handleKey(Qt::Key_Space, true));  // held key
    EXPECT_FALSE(sw.handleKey(Qt::Key_Space, false)); // bounce within 200 ms
    QTest::qWait(220);
    EXPECT_TRUE(sw.handleKey(Qt::Key_Space, false));
    EXPECT_EQ(select.size(), 2);
}

// Hold-to-run needs to know when the patient lets go: select keys and the select button
// report "held" with the press and each auto-repeat, and "released" with the key-up.
TEST(KeySwitch, SelectSwitchReportsHeldWhileDownAndReleasedOnKeyUp) {
    ensureApp();
    KeySwitch sw(defaults());
    sw.start();
    QSignalSpy select(&sw, &IControlHandler::selectCurrent);
    QSignalSpy held(&sw, &KeySwitch::switchHeld);
    QSignalSpy released(&sw, &KeySwitch::switchReleased);
    QWindow window;
    window.show();

    QTest::keyPress(&window, Qt::Key_Space);
    EXPECT_EQ(select.size(), 1);
    EXPECT_EQ(held.size(), 1);
    // The system's auto-repeat while the key stays down: "still held", no new selection.
    for (int i = 0; i < 3; ++i) {
        QKeyEvent repeat(QEvent::KeyPress, Qt::Key_Space, Qt::NoModifier, QString(), true);
        QCoreApplication::sendEvent(&window, &repeat);
        QKeyEvent repeatUp(QEvent::KeyRelease, Qt::Key_Space, Qt::NoModifier, QString(), true);
        QCoreApplication::sendEvent(&window, &repeatUp); // X11 pairs each repeat with an up
    }
    EXPECT_EQ(select.size(), 1);
    EXPECT_EQ(held.size(), 4);
    EXPECT_EQ(released.size(), 0) << "auto-repeat key-ups are not a release";
    QTest::keyRelease(&window, Qt::Key_Space);
    EXPECT_EQ(released.size(), 1);

    // Other keys never report hold or release; the mouse select button does.
    QTest::keyClick(&window, Qt::Key_Right);
    EXPECT_EQ(held.size(), 4);
    EXPECT_EQ(released.size(), 1);
    QTest::mousePress(&window, Qt::LeftButton);
    EXPECT_EQ(held.size(), 5);
    QTest::mouseRelease(&window, Qt::LeftButton);
    EXPECT_EQ(released.size(), 2);

    // Two select keys down: released only when the last one goes up.
    QTest::keyPress(&window, Qt::Key_Space);
    QTest::keyPress(&window, Qt::Key_Return);
    QTest::keyRelease(&window, Qt::Key_Space);
    EXPECT_EQ(released.size(), 2);
    QTest::keyRelease(&window, Qt::Key_Return);
    EXPECT_EQ(released.size(), 3);

    // The window loses the keyboard while the key is down: its key-up will go elsewhere.
    QTest::keyPress(&window, Qt::Key_Space);
    QFocusEvent out(QEvent::FocusOut);
    QCoreApplication::sendEvent(&window, &out);
    EXPECT_EQ(released.size(), 4);
    QTest::keyRelease(&window, Qt::Key_Space);
    EXPECT_EQ(released.size(), 4) << "already released";
}
