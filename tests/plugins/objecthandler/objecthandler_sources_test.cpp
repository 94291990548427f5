// SPDX-License-Identifier: GPL-3.0-or-later
// The ObjectHandler's source selected from the configuration file, as a caregiver sets it in
// Settings: the Cyclops stereo source on a Middlebury scene, a missing OpenNI2 camera, a
// wrong source type.
#include "quadrobot/core/config.h"
#include "quadrobot/core/handlermanager.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/plugin/icontrolhandler.h"
#include "quadrobot/plugin/log.h"
#include "quadrobot/plugin/parameter.h"
#include "quadrobot/vision/openni2_source.h"

#include <QAbstractItemModel>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <spdlog/sinks/ringbuffer_sink.h>

#include <gtest/gtest.h>

#include <optional>

using namespace quadrobot;

namespace {

void ensureApp() {
    static int argc = 1;
    static char name[] = "objecthandler_sources_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QGuiApplication(argc, argv);
}

/// A whole configuration file with one ObjectHandler whose <param>s are \a params.
std::optional<AppConfig> configWith(const QTemporaryDir &dir, const QString &params,
                                    std::string *why) {
    const QString path = dir.filePath(QStringLiteral("quadrobot.xml"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return std::nullopt;
    f.write(QStringLiteral(R"(<?xml version="1.0" encoding="UTF-8"?>
<quadrobot version="1">
    <handlers>
        <handler plugin="ObjectHandler" id="objects">%1</handler>
        <handler plugin="AutoScroll" id="scan"/>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="yesno"><screen id="yesno" type="YesNoSelector" questions="A?"/></screens>
</quadrobot>
)")
                .arg(params)
                .toUtf8());
    f.close();
    const auto loaded = loadAppConfig(path);
    if (!loaded.config && why && !loaded.errors.isEmpty())
        *why = loaded.errors.first().toString().toStdString();
    return loaded.config;
}

class ObjectHandlerSources : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        m_catalog.scan();
    }
    PluginCatalog m_catalog{{QStringLiteral(QUADROBOT_PLUGIN_DIR)}};
};

} // namespace

TEST_F(ObjectHandlerSources, SettingsShowTheSourceTypeAndItsOptions) {
    // Settings builds its editors from the metadata alone: the source type is a choice.
    QFile f(QStringLiteral(QUADROBOT_SOURCE_DIR "/plugins/objecthandler/objecthandler.json"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QString error;
    const auto schema = ParameterSchema::fromJson(
        QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("parameters")).toArray(),
        &error);
    ASSERT_TRUE(schema) << error.toStdString();
    const ParameterSpec *type = schema->find(QStringLiteral("sourceType"));
    ASSERT_TRUE(type);
    EXPECT_EQ(type->type, ParameterSpec::Type::Choice);
    EXPECT_EQ(type->choices, (QStringList{QStringLiteral("pcd"), QStringLiteral("stereo"),
                                          QStringLiteral("openni2")}));
    for (const char *name :
         {"stereoCalibration", "stereoLeftDevice", "stereoRightDevice", "stereoDisparities",
          "stereoMaxDepth", "cyclopsOptions", "openni2Device"})
        EXPECT_TRUE(schema->find(QString::fromLatin1(name))) << name;
    const auto wrong = schema->resolve({{QStringLiteral("sourceType"), QStringLiteral("kinect")}});
    ASSERT_EQ(wrong.errors.size(), 1);
    EXPECT_TRUE(wrong.errors.first().contains(QStringLiteral("sourceType")))
        << wrong.errors.first().toStdString();
}

TEST_F(ObjectHandlerSources, StereoSceneFromTheConfigurationListsItsObjects) {
    QTemporaryDir dir;
    std::string why;
    const auto config = configWith(dir,
                                   QStringLiteral(R"(<param name="sourceType" value="stereo"/>
            <param name="source" value="%1/middlebury2014/trainingQ/Playtable"/>
            <param name="period" value="0"/>
            <param name="planeDistance" value="0.03"/>
            <param name="minHeight" value="0.03"/>)")
                                       .arg(QStringLiteral(QUADROBOT_SHARED_DATA_DIR)),
                                   &why);
    ASSERT_TRUE(config) << why;
    HandlerManager manager(&m_catalog);
    const auto report = manager.loadHandlers(*config);
    ASSERT_TRUE(report.errors.isEmpty()) << report.errors.first().toString().toStdString();
    IControlHandler *handler = manager.handler(QStringLiteral("objects"));
    ASSERT_TRUE(handler);
    auto *model = handler->property("objects").value<QAbstractItemModel *>();
    ASSERT_TRUE(model);
    manager.startAll();
    // Cyclops + the pipeline take ~0.5-2 s a frame on the shared machine.
    EXPECT_TRUE(QTest::qWaitFor([&] { return model->rowCount() > 0; }, 60000));
    EXPECT_EQ(handler->health(), DeviceHealth::Connected) << handler->healthMessage().toStdString();
}

TEST_F(ObjectHandlerSources, MissingOpenNI2CameraIsReportedAndTheAppGoesOn) {
    if (!vision::openNI2Devices().empty())
        GTEST_SKIP() << "an OpenNI2 device is attached; this test needs none";
    auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(32);
    auto logger = log::get("plugins.objecthandler");
    logger->sinks().push_back(sink);
    QTemporaryDir dir;
    std::string why;
    const auto config =
        configWith(dir, QStringLiteral(R"(<param name="sourceType" value="openni2"/>)"), &why);
    ASSERT_TRUE(config) << why;
    HandlerManager manager(&m_catalog);
    const auto report = manager.loadHandlers(*config);
    ASSERT_TRUE(report.errors.isEmpty()) << report.errors.first().toString().toStdString();
    IControlHandler *handler = manager.handler(QStringLiteral("objects"));
    ASSERT_TRUE(handler);
    QElapsedTimer started;
    started.start();
    manager.startAll();
    EXPECT_LT(started.elapsed(), 2000); // probing for the camera does not hold up the app
    EXPECT_EQ(handler->health(), DeviceHealth::Unavailable);
    EXPECT_TRUE(handler->healthMessage().contains(QStringLiteral("no device")))
        << handler->healthMessage().toStdString();
    EXPECT_TRUE(handler->property("lastError").toString().contains(QStringLiteral("OpenNI2")));
    // The other handler keeps running and the event loop keeps turning.
    EXPECT_TRUE(manager.handler(QStringLiteral("scan")));
    QTest::qWait(200);
    EXPECT_EQ(handler->property("objects").value<QAbstractItemModel *>()->rowCount(), 0);
    logger->sinks().pop_back();
    int logged = 0;
    for (const auto &line : sink->last_formatted())
        logged += line.find("objects: OpenNI2: no device connected") != std::string::npos;
    EXPECT_EQ(logged, 1);
}
