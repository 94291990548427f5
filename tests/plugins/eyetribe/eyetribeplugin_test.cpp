// SPDX-License-Identifier: GPL-3.0-or-later
// The built plugin as the app loads it, talking to a fake Tracker Server.
#include "quadrobot/plugin/factory.h"
#include "quadrobot/plugin/parameter.h"

#include "faketrackerserver.h"
#include "qtapp.h"

#include <QJsonArray>
#include <QPluginLoader>

#include <gtest/gtest.h>

#include <memory>

using namespace quadrobot;

TEST(EyeTribePlugin, LoadsAndConnectsThroughTheFactory) {
    quadrobot::testing::ensureApp();
    quadrobot::testing::FakeTrackerServer server;
    ASSERT_TRUE(server.listen());
    QPluginLoader loader(QStringLiteral(QUADROBOT_PLUGIN_DIR "/eyetribe.so"));
    const QJsonObject meta = loader.metaData().value(QStringLiteral("MetaData")).toObject();
    ASSERT_EQ(meta.value(QStringLiteral("name")).toString(), QStringLiteral("EyeTribe"));
    QString error;
    const auto schema =
        ParameterSchema::fromJson(meta.value(QStringLiteral("parameters")).toArray(), &error);
    ASSERT_TRUE(schema) << error.toStdString();
    EXPECT_EQ(schema->find(QStringLiteral("port"))->defaultValue.toInt(), 6555);
    auto *factory = qobject_cast<IControlHandlerFactory *>(loader.instance());
    ASSERT_NE(factory, nullptr) << loader.errorString().toStdString();
    const auto resolved =
        schema->resolve({{QStringLiteral("host"), QStringLiteral("127.0.0.1")},
                         {QStringLiteral("port"), QString::number(server.port())}});
    ASSERT_TRUE(resolved.errors.isEmpty()) << resolved.errors.join(", ").toStdString();
    std::unique_ptr<IControlHandler> handler(
        factory->createHandler(QStringLiteral("eyes"), resolved.values, &error));
    ASSERT_NE(handler, nullptr) << error.toStdString();
    std::vector<QPointF> cursor;
    QObject::connect(handler.get(), &IControlHandler::cursorCoordinates,
                     [&](QPointF p) { cursor.push_back(p); });
    handler->start();
    ASSERT_TRUE(quadrobot::testing::waitUntil(
        [&] { return handler->health() == DeviceHealth::Connected; }));
    server.sendFrame(100, 7, 300, 200);
    ASSERT_TRUE(quadrobot::testing::waitUntil([&] { return !cursor.empty(); }));
    EXPECT_EQ(cursor[0], QPointF(300, 200));

    QVariantMap bad = resolved.values;
    bad[QStringLiteral("blinkMin")] = 700;
    EXPECT_EQ(factory->createHandler(QStringLiteral("eyes2"), bad, &error), nullptr);
    EXPECT_TRUE(error.contains(QStringLiteral("blinkMin")));
}
