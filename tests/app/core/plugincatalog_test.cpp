// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/plugincatalog.h"

#include <QCoreApplication>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

PluginInstanceConfig instance(const char *plugin, const char *id = "dev",
                              QMap<QString, QString> params = {}) {
    PluginInstanceConfig c;
    c.plugin = QLatin1String(plugin);
    c.id = QLatin1String(id);
    c.params = std::move(params);
    return c;
}

class PluginCatalogTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        static int argc = 1;
        static char name[] = "plugincatalog_test";
        static char *argv[] = {name, nullptr};
        if (!QCoreApplication::instance())
            new QCoreApplication(argc, argv);
    }
    PluginCatalog catalog{{QStringLiteral(QUADROBOT_PLUGIN_DIR),
                           QStringLiteral(QUADROBOT_FIXTURE_PLUGIN_DIR)}};
    void SetUp() override { catalog.scan(); }
};

} // namespace

TEST_F(PluginCatalogTest, FindsTheShippedPluginsWithTheirParameters) {
    const PluginInfo *scan = catalog.find(QStringLiteral("AutoScroll"));
    ASSERT_NE(scan, nullptr);
    EXPECT_EQ(scan->kind, PluginKind::ControlHandler);
    EXPECT_EQ(scan->iid, QUADROBOT_ICONTROLHANDLER_IID);
    const ParameterSpec *interval = scan->parameters.find(QStringLiteral("interval"));
    ASSERT_NE(interval, nullptr);
    EXPECT_EQ(interval->unit, "ms");
    EXPECT_EQ(interval->defaultValue.toInt(), 1500);
    EXPECT_FALSE(interval->help.isEmpty());
    ASSERT_NE(catalog.find(QStringLiteral("NaiveFuser")), nullptr);
    EXPECT_EQ(catalog.find(QStringLiteral("NaiveFuser"))->kind, PluginKind::Fuser);
    EXPECT_NE(catalog.find(QStringLiteral("KeySwitch")), nullptr);
    EXPECT_NE(catalog.find(QStringLiteral("ScriptedInput")), nullptr);
}

TEST_F(PluginCatalogTest, CreatesSeveralInstancesOfOneType) {
    auto a = catalog.createHandler(instance("AutoScroll", "a"));
    auto b = catalog.createHandler(instance("AutoScroll", "b", {{"interval", "700"}}));
    ASSERT_TRUE(a.object) << a.error->toString().toStdString();
    ASSERT_TRUE(b.object);
    EXPECT_NE(a.object, b.object);
    EXPECT_EQ(static_cast<IControlHandler *>(a.object)->instanceId(), "a");
    EXPECT_EQ(static_cast<IControlHandler *>(b.object)->instanceId(), "b");
    delete a.object;
    delete b.object;
}

TEST_F(PluginCatalogTest, UnknownPluginIsNotFoundAndListsWhatIsThere) {
    auto r = catalog.createHandler(instance("EyeTribe2000"));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::NotFound);
    EXPECT_TRUE(r.error->message.contains("AutoScroll")) << r.error->message.toStdString();
}

TEST_F(PluginCatalogTest, AnotherMajorVersionIsAWrongInterface) {
    auto r = catalog.createHandler(instance("WrongVersion"));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::WrongInterface);
    EXPECT_TRUE(r.error->message.contains("IControlHandler/2.0")) << r.error->message.toStdString();
}

TEST_F(PluginCatalogTest, AFuserWhereAHandlerIsNeededIsAWrongInterface) {
    auto r = catalog.createHandler(instance("NaiveFuser"));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::WrongInterface);
}

TEST_F(PluginCatalogTest, RootObjectThatIsNoFactoryIsAWrongInterface) {
    auto r = catalog.createHandler(instance("NotAFactory"));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::WrongInterface);
    EXPECT_TRUE(r.error->message.contains("not a controlHandler factory"));
}

TEST_F(PluginCatalogTest, BadMetadataAndNonPluginsAreReportedAtScan) {
    EXPECT_EQ(catalog.find(QStringLiteral("BadMetadata")), nullptr);
    bool badMetadata = false;
    bool notPlugin = false;
    for (const auto &p : catalog.scanProblems()) {
        if (p.kind == PluginError::Kind::BadMetadata && p.message.contains("banana"))
            badMetadata = true;
        if (p.kind == PluginError::Kind::LoadFailed && p.plugin.contains("notaplugin"))
            notPlugin = true;
    }
    EXPECT_TRUE(badMetadata);
    EXPECT_TRUE(notPlugin);
    auto r = catalog.createHandler(instance("BadMetadata"));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::NotFound);
}

TEST_F(PluginCatalogTest, ParametersOutOfRangeAreRejectedBeforeTheFactory) {
    auto r = catalog.createHandler(instance("Refusing", "dev", {{"level", "11"}}));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::ParametersRejected);
    EXPECT_EQ(r.error->message, "level: 11 is above the maximum 10 steps");
    auto notANumber = catalog.createHandler(instance("AutoScroll", "s", {{"interval", "fast"}}));
    ASSERT_TRUE(notANumber.error);
    EXPECT_EQ(notANumber.error->kind, PluginError::Kind::ParametersRejected);
    EXPECT_TRUE(notANumber.error->message.contains("not a whole number"));
}

TEST_F(PluginCatalogTest, FactoryRefusalIsReportedWithItsReason) {
    auto r = catalog.createHandler(instance("Refusing", "dev", {{"refuse", "true"}}));
    ASSERT_TRUE(r.error);
    EXPECT_EQ(r.error->kind, PluginError::Kind::FactoryRefused);
    EXPECT_EQ(r.error->message, "the test device is switched off");
    auto ok = catalog.createHandler(instance("Refusing", "dev", {{"refuse", "false"}}));
    EXPECT_TRUE(ok.object);
    delete ok.object;
}

TEST_F(PluginCatalogTest, UnknownParametersAreKeptAndWarned) {
    auto r = catalog.createHandler(instance("AutoScroll", "s", {{"speeed", "3"}}));
    ASSERT_TRUE(r.object);
    ASSERT_EQ(r.warnings.size(), 1);
    EXPECT_TRUE(r.warnings.first().contains("speeed"));
    delete r.object;
}
