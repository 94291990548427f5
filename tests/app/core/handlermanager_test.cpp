// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/handlermanager.h"

#include "qt_test_env.h"
#include "quadrobot/plugin/eventlog.h"

#include <QJsonObject>
#include <QMutex>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

/// Counts what reaches it, like a screen would.
class FakeScreen : public QObject {
    Q_OBJECT
public:
    int forward = 0;
    int backward = 0;
    int select = 0;
    QList<QPointF> points;
public slots:
    void moveForward() { ++forward; }
    void moveBackward() { ++backward; }
    void selectCurrent() { ++select; }
    void cursorCoordinates(QPointF p) { points.append(p); }
};

PluginInstanceConfig scripted(const char *id, const char *commands) {
    PluginInstanceConfig c;
    c.plugin = QStringLiteral("ScriptedInput");
    c.id = QLatin1String(id);
    c.params = {{"commands", QLatin1String(commands)}, {"startDelay", "0"}};
    return c;
}

struct EventCapture {
    QMutex mutex;
    QList<QJsonObject> events;
    int id = 0;
    EventCapture() {
        id = EventLog::addObserver([this](const QJsonObject &e) {
            QMutexLocker l(&mutex);
            events.append(e);
        });
    }
    ~EventCapture() { EventLog::removeObserver(id); }
    int count(const QString &type, const QString &device = {}) {
        QMutexLocker l(&mutex);
        int n = 0;
        for (const auto &e : events) {
            if (e.value("type").toString() == type &&
                (device.isEmpty() || e.value("device").toString() == device))
                ++n;
        }
        return n;
    }
};

class HandlerManagerTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing_env::ensureApp();
        catalog.scan();
    }
    PluginCatalog catalog{{QStringLiteral(QUADROBOT_PLUGIN_DIR),
                           QStringLiteral(QUADROBOT_FIXTURE_PLUGIN_DIR)}};
};

} // namespace

TEST_F(HandlerManagerTest, TwoInstancesOfOneTypeBothReachTheScreenThroughOneFuser) {
    AppConfig config;
    config.handlers = {scripted("left", "10 moveForward; 10 moveForward"),
                       scripted("right", "15 selectCurrent; 5 cursorCoordinates 10 20")};
    config.fuser.plugin = QStringLiteral("NaiveFuser");
    EventCapture capture;
    HandlerManager manager(&catalog);
    const auto report = manager.loadHandlers(config);
    ASSERT_TRUE(report.errors.isEmpty()) << report.errors.first().toString().toStdString();
    ASSERT_EQ(manager.handlers().size(), 2);
    ASSERT_NE(manager.fuser(), nullptr);
    EXPECT_EQ(manager.fuser()->handlers().size(), 2);
    FakeScreen screen;
    manager.connectGUI(&screen);
    manager.startAll();
    ASSERT_TRUE(testing_env::waitFor([&] { return screen.forward == 2 && screen.points.size() == 1; }));
    EXPECT_EQ(screen.select, 1);
    EXPECT_EQ(screen.points.first(), QPointF(10, 20));
    EXPECT_EQ(capture.count("command_received", "left"), 2);
    EXPECT_EQ(capture.count("command_received", "right"), 2);
    EXPECT_EQ(capture.count("command_forwarded"), 4);
    // Each handler's health change is one device_health event naming the instance.
    EXPECT_EQ(capture.count("device_health", "left"), 1);
    EXPECT_EQ(capture.count("device_health", "right"), 1);
}

TEST_F(HandlerManagerTest, ConnectGuiMovesTheFuserToTheNewScreen) {
    AppConfig config;
    config.handlers = {scripted("sw", "10 moveForward; 200 moveForward; 200 selectCurrent")};
    config.fuser.plugin = QStringLiteral("NaiveFuser");
    HandlerManager manager(&catalog);
    manager.loadHandlers(config);
    FakeScreen first;
    FakeScreen second;
    manager.connectGUI(&first);
    manager.startAll();
    ASSERT_TRUE(testing_env::waitFor([&] { return first.forward == 1; }));
    manager.connectGUI(&second);
    EXPECT_EQ(manager.currentGUI(), &second);
    ASSERT_TRUE(testing_env::waitFor([&] { return second.select == 1; }));
    EXPECT_EQ(first.forward, 1);  // nothing more reached the old screen
    EXPECT_EQ(first.select, 0);
    EXPECT_EQ(second.forward, 1);
}

TEST_F(HandlerManagerTest, AFailingHandlerIsSkippedAndTheRestWorks) {
    AppConfig config;
    PluginInstanceConfig broken;
    broken.plugin = QStringLiteral("Refusing");
    broken.id = QStringLiteral("switch");
    broken.params = {{"refuse", "true"}};
    PluginInstanceConfig missing;
    missing.plugin = QStringLiteral("NoSuchDevice");
    missing.id = QStringLiteral("ghost");
    config.handlers = {broken, missing, scripted("ok", "10 selectCurrent")};
    config.fuser.plugin = QStringLiteral("NaiveFuser");
    EventCapture capture;
    HandlerManager manager(&catalog);
    const auto report = manager.loadHandlers(config);
    ASSERT_EQ(report.errors.size(), 2);
    EXPECT_EQ(report.errors[0].kind, PluginError::Kind::FactoryRefused);
    EXPECT_EQ(report.errors[1].kind, PluginError::Kind::NotFound);
    EXPECT_EQ(capture.count("plugin_failed"), 2);
    FakeScreen screen;
    manager.connectGUI(&screen);
    manager.startAll();
    EXPECT_TRUE(testing_env::waitFor([&] { return screen.select == 1; }));
}

TEST_F(HandlerManagerTest, AMissingFuserFallsBackToForwardingEverything) {
    AppConfig config;
    config.handlers = {scripted("sw", "10 moveBackward")};
    config.fuser.plugin = QStringLiteral("QuantumFuser");
    HandlerManager manager(&catalog);
    const auto report = manager.loadHandlers(config);
    ASSERT_EQ(report.errors.size(), 1);
    ASSERT_NE(manager.fuser(), nullptr);
    FakeScreen screen;
    manager.connectGUI(&screen);
    manager.startAll();
    EXPECT_TRUE(testing_env::waitFor([&] { return screen.backward == 1; }));
}

#include "handlermanager_test.moc"
