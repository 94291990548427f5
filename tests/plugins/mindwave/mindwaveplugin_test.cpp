// SPDX-License-Identifier: GPL-3.0-or-later
// The built plugin as the app loads it: QPluginLoader, metadata, factory.
#include "quadrobot/plugin/factory.h"
#include "quadrobot/plugin/parameter.h"

#include "qtapp.h"

#include <QJsonArray>
#include <QPluginLoader>

#include <gtest/gtest.h>

#include <memory>

using namespace quadrobot;

TEST(MindWavePlugin, LoadsAndCreatesHandlerFromMetadataDefaults) {
    quadrobot::testing::ensureApp();
    QPluginLoader loader(QStringLiteral(QUADROBOT_PLUGIN_DIR "/mindwave.so"));
    const QJsonObject meta = loader.metaData().value(QStringLiteral("MetaData")).toObject();
    ASSERT_EQ(meta.value(QStringLiteral("name")).toString(), QStringLiteral("MindWave"));
    EXPECT_EQ(meta.value(QStringLiteral("kind")).toString(), QStringLiteral("controlHandler"));
    QString error;
    const auto schema =
        ParameterSchema::fromJson(meta.value(QStringLiteral("parameters")).toArray(), &error);
    ASSERT_TRUE(schema) << error.toStdString();
    for (const char *name : {"port", "baud", "dongle", "attentionThreshold", "meditationThreshold",
                             "hysteresis", "refractory", "dataTimeout"})
        EXPECT_NE(schema->find(QString::fromLatin1(name)), nullptr) << name;
    const auto resolved = schema->resolve({{QStringLiteral("port"), QStringLiteral("/dev/pts/99")},
                                           {QStringLiteral("baud"), QStringLiteral("115200")}});
    ASSERT_TRUE(resolved.errors.isEmpty()) << resolved.errors.join(", ").toStdString();

    auto *factory = qobject_cast<IControlHandlerFactory *>(loader.instance());
    ASSERT_NE(factory, nullptr) << loader.errorString().toStdString();
    std::unique_ptr<IControlHandler> handler(
        factory->createHandler(QStringLiteral("eeg1"), resolved.values, &error));
    ASSERT_NE(handler, nullptr) << error.toStdString();
    EXPECT_EQ(handler->instanceId(), QStringLiteral("eeg1"));
    EXPECT_EQ(handler->health(), DeviceHealth::Starting);

    const auto refused =
        schema->resolve({{QStringLiteral("attentionThreshold"), QStringLiteral("150")}});
    EXPECT_FALSE(refused.errors.isEmpty()) << "threshold above 100 is refused by the schema";
    QVariantMap noPort = resolved.values;
    noPort[QStringLiteral("port")] = QString();
    EXPECT_EQ(factory->createHandler(QStringLiteral("eeg2"), noPort, &error), nullptr);
    EXPECT_TRUE(error.contains(QStringLiteral("port")));
}
