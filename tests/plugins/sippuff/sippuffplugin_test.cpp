// SPDX-License-Identifier: GPL-3.0-or-later
// The built plugin as the app loads it: QPluginLoader, metadata, factory, real hidapi.
#include "quadrobot/plugin/factory.h"
#include "quadrobot/plugin/parameter.h"

#include "qtapp.h"

#include <QJsonArray>
#include <QPluginLoader>

#include <gtest/gtest.h>

#include <memory>

using namespace quadrobot;

TEST(SipPuffPlugin, LoadsAndCreatesHandlerThroughTheFactory) {
    quadrobot::testing::ensureApp();
    QPluginLoader loader(QStringLiteral(QUADROBOT_PLUGIN_DIR "/sippuff.so"));
    const QJsonObject meta = loader.metaData().value(QStringLiteral("MetaData")).toObject();
    ASSERT_EQ(meta.value(QStringLiteral("name")).toString(), QStringLiteral("SipPuff"));
    QString error;
    const auto schema =
        ParameterSchema::fromJson(meta.value(QStringLiteral("parameters")).toArray(), &error);
    ASSERT_TRUE(schema) << error.toStdString();
    auto *factory = qobject_cast<IControlHandlerFactory *>(loader.instance());
    ASSERT_NE(factory, nullptr) << loader.errorString().toStdString();

    // An id no real device has: the real hidapi enumerates, nothing matches.
    const auto resolved =
        schema->resolve({{QStringLiteral("vendorId"), QStringLiteral("0xfffe")},
                         {QStringLiteral("productId"), QStringLiteral("0xfffd")}});
    ASSERT_TRUE(resolved.errors.isEmpty()) << resolved.errors.join(", ").toStdString();
    std::unique_ptr<IControlHandler> handler(
        factory->createHandler(QStringLiteral("sip1"), resolved.values, &error));
    ASSERT_NE(handler, nullptr) << error.toStdString();
    handler->start();
    ASSERT_TRUE(quadrobot::testing::waitUntil(
        [&] { return handler->health() == DeviceHealth::Unavailable; }));
    EXPECT_TRUE(handler->healthMessage().contains(QStringLiteral("0xfffe:0xfffd")));

    QVariantMap bad = resolved.values;
    bad[QStringLiteral("commands")] = QStringLiteral("sip1=fly");
    EXPECT_EQ(factory->createHandler(QStringLiteral("sip2"), bad, &error), nullptr);
    EXPECT_TRUE(error.contains(QStringLiteral("fly")));
    bad = resolved.values;
    bad[QStringLiteral("vendorId")] = QStringLiteral("0x1FFFF");
    EXPECT_EQ(factory->createHandler(QStringLiteral("sip3"), bad, &error), nullptr);
    EXPECT_TRUE(error.contains(QStringLiteral("vendorId")));
}
