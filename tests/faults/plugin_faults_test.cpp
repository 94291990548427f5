// SPDX-License-Identifier: GPL-3.0-or-later
// A plugin whose factory throws or blocks costs only that instance: reported with its
// reason, skipped, and everything else configured still works.
#include "quadrobot/core/application.h"
#include "quadrobot/core/plugincatalog.h"

#include "qt_test_env.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>

using namespace quadrobot;

namespace {

PluginInstanceConfig instance(const char *plugin, const char *id) {
    PluginInstanceConfig c;
    c.plugin = QString::fromLatin1(plugin);
    c.id = QString::fromLatin1(id);
    return c;
}

// Options for an app with a KeySwitch and one fixture plugin instance on a Yes/No screen,
// its configuration and logs in \a dir.
Application::Options switchAndFixture(const QTemporaryDir &dir, const char *plugin,
                                      const char *id) {
    const QString config = dir.filePath(QStringLiteral("q.xml"));
    QFile f(config);
    if (f.open(QIODevice::WriteOnly))
        f.write(QStringLiteral(R"(<?xml version="1.0"?>
<quadrobot version="1">
  <handlers>
    <handler plugin="KeySwitch" id="switch"/>
    <handler plugin="%1" id="%2"/>
  </handlers>
  <fuser plugin="NaiveFuser"/>
  <screens start="yesno"><screen id="yesno" type="YesNoSelector"/></screens>
</quadrobot>
)")
                    .arg(QLatin1String(plugin), QLatin1String(id))
                    .toUtf8());
    Application::Options o;
    o.configPath = config;
    o.logDir = dir.filePath(QStringLiteral("logs"));
    o.pluginDirs = {QStringLiteral(QUADROBOT_PLUGIN_DIR),
                    QStringLiteral(QUADROBOT_FIXTURE_PLUGIN_DIR)};
    return o;
}

} // namespace

TEST(PluginFaults, AFactoryThatThrowsIsReportedAndSkipped) {
    testing_env::ensureApp();
    PluginCatalog catalog({QStringLiteral(QUADROBOT_FIXTURE_PLUGIN_DIR)});
    catalog.scan();
    const auto created = catalog.createHandler(instance("FixtureThrowing", "thrower"));
    EXPECT_EQ(created.object, nullptr);
    ASSERT_TRUE(created.error.has_value());
    EXPECT_EQ(created.error->kind, PluginError::Kind::Threw);
    EXPECT_EQ(PluginError::kindName(created.error->kind), QStringLiteral("threw"));
    EXPECT_TRUE(created.error->message.contains(QStringLiteral("model file is corrupt")))
        << created.error->message.toStdString();
}

TEST(PluginFaults, AFactoryThatBlocksIsNoticedAfterTheTimeout) {
    testing_env::ensureApp();
    qputenv("QUADROBOT_PLUGIN_TIMEOUT_MS", "300");
    std::mutex mutex;
    std::optional<PluginError> seen;
    std::atomic<qint64> seenAfterMs{-1};
    QElapsedTimer clock;
    PluginCatalog::setConstructionTimeoutHandler([&](const PluginError &e) {
        std::lock_guard lock(mutex);
        seen = e;
        seenAfterMs = clock.elapsed();
    });
    PluginCatalog catalog({QStringLiteral(QUADROBOT_FIXTURE_PLUGIN_DIR)});
    catalog.scan();
    auto config = instance("FixtureBlocking", "stuck");
    config.params.insert(QStringLiteral("blockMs"), QStringLiteral("1200"));
    clock.start();
    const auto created = catalog.createHandler(config);
    PluginCatalog::setConstructionTimeoutHandler({});
    qunsetenv("QUADROBOT_PLUGIN_TIMEOUT_MS");
    std::lock_guard lock(mutex);
    ASSERT_TRUE(seen.has_value()) << "the watchdog did not fire";
    EXPECT_EQ(seen->kind, PluginError::Kind::TimedOut);
    EXPECT_EQ(seen->instanceId, QStringLiteral("stuck"));
    // Noticed while the factory was still blocked, not after it returned.
    EXPECT_GE(seenAfterMs.load(), 280);
    EXPECT_LT(seenAfterMs.load(), 1100);
    delete created.object;
}

TEST(PluginFaults, AFactoryThatReturnsInTimeDoesNotTriggerTheWatchdog) {
    testing_env::ensureApp();
    qputenv("QUADROBOT_PLUGIN_TIMEOUT_MS", "2000");
    std::atomic<int> fired{0};
    PluginCatalog::setConstructionTimeoutHandler([&](const PluginError &) { ++fired; });
    PluginCatalog catalog({QStringLiteral(QUADROBOT_FIXTURE_PLUGIN_DIR)});
    catalog.scan();
    auto config = instance("FixtureBlocking", "slow");
    config.params.insert(QStringLiteral("blockMs"), QStringLiteral("50"));
    const auto created = catalog.createHandler(config);
    PluginCatalog::setConstructionTimeoutHandler({});
    qunsetenv("QUADROBOT_PLUGIN_TIMEOUT_MS");
    EXPECT_NE(created.object, nullptr);
    EXPECT_EQ(fired.load(), 0);
    delete created.object;
}

TEST(PluginFaults, TheAppSkipsAThrowingPluginAndKeepsTheOtherInputs) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    Application::Options o = switchAndFixture(dir, "FixtureThrowing", "headset");
    Application app(o);
    QString fatal;
    ASSERT_TRUE(app.start(&fatal)) << fatal.toStdString();
    ASSERT_EQ(app.handlers()->handlers().size(), 1);
    EXPECT_EQ(app.handlers()->handlers().first()->instanceId(), QStringLiteral("switch"));
    const QString alert = app.alert();
    EXPECT_TRUE(alert.contains(QStringLiteral("headset cannot be used: its program failed while "
                                              "starting")))
        << alert.toStdString();
    EXPECT_TRUE(alert.contains(QStringLiteral("Use switch instead"))) << alert.toStdString();
}

TEST(PluginFaults, InstancesSkippedAfterABlockedStartAreNamedToTheUser) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    Application::Options o = switchAndFixture(dir, "FixtureBlocking", "tracker");
    o.skipInstances = {QStringLiteral("tracker")}; // as after the restart
    Application app(o);
    QString fatal;
    QElapsedTimer t;
    t.start();
    ASSERT_TRUE(app.start(&fatal)) << fatal.toStdString();
    EXPECT_LT(t.elapsed(), 5000) << "the blocking factory must not be called again";
    ASSERT_EQ(app.handlers()->handlers().size(), 1);
    EXPECT_TRUE(app.alert().contains(QStringLiteral("tracker stopped responding while starting")))
        << app.alert().toStdString();
}
