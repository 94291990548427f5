// SPDX-License-Identifier: GPL-3.0-or-later
// setHandlerParameters(): a device's set-up screen saving its calibration into the
// configuration — lossless, atomic with a .bak, and never writing what the app would refuse.
#include "quadrobot/core/handlerparams.h"

#include "quadrobot/core/config.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

const char kConfig[] = R"(<?xml version="1.0"?>
<!-- Ana's settings, 12 March -->
<quadrobot version="1">
  <handlers>
    <handler plugin="KeySwitch" id="keys"/>
    <handler plugin="FaceGesture" id="face" extra="kept">
      <param name="camera" value="/dev/video0"/>
      <param name="eyesClosedThreshold">0.30</param>
    </handler>
  </handlers>
  <fuser plugin="NaiveFuser"/>
  <screens start="yesno"><screen id="yesno" type="YesNoSelector"/></screens>
</quadrobot>
)";

QString write(const QTemporaryDir &dir, const QByteArray &text) {
    const QString path = dir.filePath(QStringLiteral("quadrobot.xml"));
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return path;
}

QByteArray read(const QString &path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return f.readAll();
}

} // namespace

TEST(HandlerParameters, ChangesAndAddsParametersKeepingEverythingElse) {
    QTemporaryDir dir;
    const QString path = write(dir, kConfig);
    QString error;
    ASSERT_TRUE(setHandlerParameters(path,
                                     QStringLiteral("face"),
                                     {{QStringLiteral("eyesClosedThreshold"), QStringLiteral("0.27")},
                                      {QStringLiteral("eyesClosedHysteresis"), QStringLiteral("0.08")}},
                                     &error))
        << error.toStdString();
    const QByteArray text = read(path);
    EXPECT_TRUE(text.contains("Ana's settings, 12 March"));
    EXPECT_TRUE(text.contains("extra=\"kept\""));
    EXPECT_TRUE(text.contains("<param name=\"eyesClosedThreshold\">0.27</param>")) << text.toStdString();
    EXPECT_TRUE(text.contains("<param name=\"eyesClosedHysteresis\" value=\"0.08\"/>")) << text.toStdString();
    const auto loaded = loadAppConfig(path);
    ASSERT_TRUE(loaded.config);
    EXPECT_EQ(loaded.config->handlers[1].params.value(QStringLiteral("eyesClosedThreshold")),
              QStringLiteral("0.27"));
    EXPECT_EQ(loaded.config->handlers[1].params.value(QStringLiteral("camera")),
              QStringLiteral("/dev/video0"));
    // The version before is kept beside it.
    EXPECT_EQ(read(path + QStringLiteral(".bak")), QByteArray(kConfig));
}

TEST(HandlerParameters, RefusesWithoutTouchingTheFile) {
    QTemporaryDir dir;
    const QString path = write(dir, kConfig);
    QString error;
    EXPECT_FALSE(setHandlerParameters(path, QStringLiteral("eyes"),
                                      {{QStringLiteral("x"), QStringLiteral("1")}}, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("no handler with id \"eyes\""))) << error.toStdString();
    EXPECT_EQ(read(path), QByteArray(kConfig));
    EXPECT_FALSE(QFile::exists(path + QStringLiteral(".bak")));

    // A file that has become unreadable meanwhile: file:line:column, nothing written.
    const QString broken = write(dir, QByteArray(kConfig).replace("</handlers>", "</handler>"));
    EXPECT_FALSE(setHandlerParameters(broken, QStringLiteral("face"),
                                      {{QStringLiteral("x"), QStringLiteral("1")}}, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("quadrobot.xml:"))) << error.toStdString();
    EXPECT_FALSE(QFile::exists(broken + QStringLiteral(".bak")));

    EXPECT_FALSE(setHandlerParameters({}, QStringLiteral("face"), {}, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("safe settings")));
}

TEST(HandlerParameters, AHandlerWithoutAnIdIsAddressedByItsPluginNameAsTheAppKnowsIt) {
    QTemporaryDir dir;
    const QString path = write(dir, QByteArray(kConfig).replace(R"(<handler plugin="KeySwitch" id="keys"/>)",
                                                                R"(<handler plugin="KeySwitch"/>)"));
    QString error;
    ASSERT_TRUE(setHandlerParameters(path, QStringLiteral("KeySwitch"),
                                     {{QStringLiteral("device"), QStringLiteral("/dev/input/event7")}},
                                     &error))
        << error.toStdString();
    const auto loaded = loadAppConfig(path);
    ASSERT_TRUE(loaded.config);
    EXPECT_EQ(loaded.config->handlers[0].id, QStringLiteral("KeySwitch"));
    EXPECT_EQ(loaded.config->handlers[0].params.value(QStringLiteral("device")),
              QStringLiteral("/dev/input/event7"));
}
