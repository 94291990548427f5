// SPDX-License-Identifier: GPL-3.0-or-later
// The large messages over every screen (PSSUQ, thesis 5.3.2: error messages and recovery were
// rated worst): what broke, in plain words, and what the patient can use now.
#include "quadrobot/core/application.h"

#include "qt_test_env.h"
#include "yesno_app.h"
#include "quadrobot/plugin/icontrolhandler.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

std::unique_ptr<Application> start(const QTemporaryDir &dir, const QString &handlers) {
    return testing_env::startYesNoApp(dir, handlers);
}

} // namespace

TEST(Alerts, ALostDeviceSaysWhatStillWorksAndClearsWhenItIsBack) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    auto app = start(dir, QStringLiteral(R"(<handler plugin="KeySwitch" id="switch"/>
        <handler plugin="ScriptedInput" id="eyetracker"><param name="commands" value="1000 moveForward"/></handler>)"));
    EXPECT_TRUE(app->alert().isEmpty()) << app->alert().toStdString();
    IControlHandler *eye = app->handlers()->handler(QStringLiteral("eyetracker"));
    ASSERT_NE(eye, nullptr);
    emit eye->healthChanged(DeviceHealth::Lost, QStringLiteral("Eye tracker lost"));
    const QString alert = app->alert();
    EXPECT_TRUE(alert.contains(QStringLiteral("Eye tracker lost"))) << alert.toStdString();
    EXPECT_TRUE(alert.contains(QStringLiteral("Keep going with switch"))) << alert.toStdString();
    emit eye->healthChanged(DeviceHealth::Connected, QString());
    EXPECT_TRUE(app->alert().isEmpty());
}

TEST(Alerts, WhenNoOtherInputWorksTheMessageAsksForTheCaregiver) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    auto app = start(dir, QStringLiteral(R"(<handler plugin="ScriptedInput" id="sippuff"><param name="commands" value="1000 moveForward"/></handler>)"));
    IControlHandler *sp = app->handlers()->handler(QStringLiteral("sippuff"));
    ASSERT_NE(sp, nullptr);
    emit sp->healthChanged(DeviceHealth::Unavailable, QString());
    EXPECT_TRUE(app->alert().contains(QStringLiteral("call the caregiver"))) << app->alert().toStdString();
}

TEST(Alerts, AMissingDevicePluginIsNamedInPlainWordsWithTheAlternative) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    auto app = start(dir, QStringLiteral(R"(<handler plugin="KeySwitch" id="switch"/>
        <handler plugin="TelepathyHeadset" id="mind"/>)"));
    const QString alert = app->alert();
    EXPECT_TRUE(alert.startsWith(QStringLiteral("mind cannot be used: its program is not installed")))
        << alert.toStdString();
    EXPECT_TRUE(alert.contains(QStringLiteral("Use switch instead")));
    EXPECT_FALSE(alert.contains(QStringLiteral("/lib/"))) << "no file paths for the patient";
}
