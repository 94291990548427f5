// SPDX-License-Identifier: GPL-3.0-or-later
// MQTT actions against a real Mosquitto broker started by the test on a loopback port, with
// a libmosquitto subscriber asserting the exact messages; broker down -> clear error, retry.
#include "quadrobot/actions/actionrunner.h"
#include "quadrobot/actions/mqttclient.h"

#include "broker.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <gtest/gtest.h>

#include <optional>

using namespace quadrobot;
using namespace quadrobot::actions;
using namespace testing_env;

namespace {

ActionSettings settingsFor(int port) {
    ActionSettings s;
    s.mqtt.host = QStringLiteral("127.0.0.1");
    s.mqtt.port = port;
    s.mqtt.clientId = QStringLiteral("quadrobot-test-%1").arg(port);
    return s;
}

Action mqtt(const QString &topic, const QString &payload, int qos, bool retain, int timeoutMs = 5000) {
    Action a;
    a.type = Action::Type::Mqtt;
    a.topic = topic;
    a.payload = payload;
    a.qos = qos;
    a.retain = retain;
    a.timeoutMs = timeoutMs;
    return a;
}

class MqttActions : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        if (MosquittoBroker::program().isEmpty())
            GTEST_SKIP() << "mosquitto is not installed (Debian package mosquitto)";
    }
};

} // namespace

TEST_F(MqttActions, PublishesExactTopicPayloadQosAndRetain) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start()) << broker.output().toStdString();
    Subscriber sub(broker.port());
    ASSERT_TRUE(sub.waitSubscribed());
    ActionRunner runner(settingsFor(broker.port()));
    QList<ActionResult> results;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { results.append(r); });
    const ActionContext context{QStringLiteral("Light on"), {}, QStringLiteral("home")};
    runner.run(mqtt("home/bedroom/light/set", "ON", 1, false), context);
    runner.run(mqtt("quadrobot/selected", R"({"item":"{item}","screen":"{screen}"})", 0, false), context);
    runner.run(mqtt("home/bedroom/fan/set", "OFF", 2, true), context);
    ASSERT_TRUE(waitFor([&] { return results.size() == 3; }));
    for (const auto &r : results)
        EXPECT_EQ(r.status, ActionResult::Status::Ok) << r.message.toStdString();
    ASSERT_TRUE(sub.waitCount(3));
    auto m = sub.messages();
    std::sort(m.begin(), m.end(), [](const auto &a, const auto &b) { return a.topic < b.topic; });
    EXPECT_EQ(m[0].topic, "home/bedroom/fan/set");
    EXPECT_EQ(m[0].payload, "OFF");
    EXPECT_EQ(m[0].qos, 2);
    EXPECT_EQ(m[1].topic, "home/bedroom/light/set");
    EXPECT_EQ(m[1].payload, "ON");
    EXPECT_EQ(m[1].qos, 1);
    EXPECT_FALSE(m[1].retain);
    EXPECT_EQ(m[2].topic, "quadrobot/selected");
    EXPECT_EQ(m[2].payload, R"({"item":"Light on","screen":"home"})");

    // Retained: a subscriber that connects later (a caregiver's phone) still gets the state.
    Subscriber late(broker.port());
    ASSERT_TRUE(late.waitSubscribed());
    ASSERT_TRUE(late.waitCount(1));
    EXPECT_EQ(late.messages()[0].topic, "home/bedroom/fan/set");
    EXPECT_TRUE(late.messages()[0].retain);
}

TEST_F(MqttActions, BrokerDownGivesAClearErrorThenRetriesWhenItComesBack) {
    const int port = freeLoopbackPort();
    ActionRunner runner(settingsFor(port));
    std::optional<ActionResult> result;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    runner.run(mqtt("care/alert", "attention", 1, false, 800), {QStringLiteral("Attention"), {}, {}});
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, 3000));
    EXPECT_EQ(result->status, ActionResult::Status::TimedOut);
    EXPECT_TRUE(result->message.startsWith(
        QStringLiteral("MQTT broker 127.0.0.1:%1 not connected (Connection refused)").arg(port)))
        << result->message.toStdString();
    EXPECT_TRUE(result->message.endsWith("still retrying")) << result->message.toStdString();

    // An alert with a long timeout waits for the broker, which starts 1 s later.
    result.reset();
    runner.run(mqtt("care/alert", "attention", 1, false, 15000), {QStringLiteral("Attention"), {}, {}});
    QTest::qWait(1000);
    EXPECT_FALSE(result.has_value());
    MosquittoBroker broker(port);
    ASSERT_TRUE(broker.start()) << broker.output().toStdString();
    Subscriber sub(port);
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, 14000));
    EXPECT_EQ(result->status, ActionResult::Status::Ok) << result->message.toStdString();
    EXPECT_TRUE(runner.mqtt()->isConnected());

    // Broker stops and starts again: the client reconnects by itself.
    broker.stop();
    ASSERT_TRUE(waitFor([&] { return !runner.mqtt()->isConnected(); }, 5000));
    MosquittoBroker again(port);
    ASSERT_TRUE(again.start());
    ASSERT_TRUE(waitFor([&] { return runner.mqtt()->isConnected(); }, 10000));
    Subscriber sub2(port);
    ASSERT_TRUE(sub2.waitSubscribed());
    result.reset();
    runner.run(mqtt("care/alert", "second", 1, false), {});
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, 5000));
    EXPECT_EQ(result->status, ActionResult::Status::Ok);
    ASSERT_TRUE(sub2.waitCount(1));
    EXPECT_EQ(sub2.messages()[0].payload, "second");
}

TEST_F(MqttActions, UsernameAndPasswordAreUsedAndARefusedLoginSaysSo) {
    QTemporaryDir dir;
    const QString passwords = dir.filePath("passwords");
    const QString tool = QStandardPaths::findExecutable(QStringLiteral("mosquitto_passwd"));
    if (tool.isEmpty())
        GTEST_SKIP() << "mosquitto_passwd is not available";
    SpawnedProcess passwd(tool, {"-c", "-b", passwords, "bed3", "s3cret"},
                          dir.filePath("passwd.log"));
    ASSERT_TRUE(passwd.waitForFinished(5000));
    ASSERT_EQ(passwd.exitCode(), 0) << passwd.output().toStdString();
    // Started as root, mosquitto reads the password file after dropping to its own user.
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                          QFile::ReadOther | QFile::ExeOther);
    QFile::setPermissions(passwords, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadOther);
    MosquittoBroker broker(0, QStringLiteral("allow_anonymous false\npassword_file %1\n").arg(passwords));
    ASSERT_TRUE(broker.start()) << broker.output().toStdString();

    ActionSettings good = settingsFor(broker.port());
    good.mqtt.username = QStringLiteral("bed3");
    good.mqtt.password = QStringLiteral("s3cret");
    ActionRunner runner(good);
    std::optional<ActionResult> result;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    runner.run(mqtt("home/light", "ON", 1, false), {});
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, 6000));
    EXPECT_EQ(result->status, ActionResult::Status::Ok) << result->message.toStdString();

    ActionSettings bad = good;
    bad.mqtt.password = QStringLiteral("wrong");
    bad.mqtt.clientId = QStringLiteral("quadrobot-bad");
    ActionRunner refused(bad);
    result.reset();
    QObject::connect(&refused, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    refused.run(mqtt("home/light", "ON", 1, false, 1500), {});
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, 6000));
    EXPECT_EQ(result->status, ActionResult::Status::TimedOut);
    EXPECT_TRUE(result->message.contains("not authorised")) << result->message.toStdString();
}

// The caregiver's phone parses the alert as JSON: an item name with quotes, a backslash, a
// line break or Lithuanian letters must arrive as that name, not break the message.
TEST_F(MqttActions, JsonPayloadsCarryAnyItemNameIntact) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start()) << broker.output().toStdString();
    Subscriber sub(broker.port());
    ASSERT_TRUE(sub.waitSubscribed());
    ActionRunner runner(settingsFor(broker.port()));
    int done = 0;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &) { ++done; });
    const QString item = QStringLiteral("Skauda \"čia\" \\ nugarą\nlabai");
    runner.run(mqtt("quadrobot/alert", R"({"alert":"attention","item":"{item}"})", 1, false),
               {item, {}, QStringLiteral("main")});
    runner.run(mqtt("quadrobot/selected", "{item}", 1, false), {item, {}, QStringLiteral("main")});
    ASSERT_TRUE(waitFor([&] { return done == 2; }));
    ASSERT_TRUE(sub.waitCount(2));
    auto m = sub.messages();
    std::sort(m.begin(), m.end(), [](const auto &a, const auto &b) { return a.topic < b.topic; });
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(m[0].payload, &error);
    ASSERT_EQ(error.error, QJsonParseError::NoError) << m[0].payload.toStdString();
    EXPECT_EQ(doc.object().value("item").toString(), item);
    EXPECT_EQ(m[1].payload, item.toUtf8()) << "a plain-text payload is the name as it is";
}
