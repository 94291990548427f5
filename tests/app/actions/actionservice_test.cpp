// SPDX-License-Identifier: GPL-3.0-or-later
// The whole path a patient uses: a configuration with <actions>, the real Application and
// screens, selections -> exact MQTT messages on a real broker, a caregiver alert (MQTT +
// HTTP webhook + message), hold-to-run with its dead-man stop, the robotic-arm hand-off,
// spoken Yes/No answers and the keyboard's Speak key.
#include "quadrobot/actions/actionservice.h"
#include "quadrobot/core/application.h"
#include "quadrobot/core/itemselector.h"
#include "quadrobot/core/objectselector.h"
#include "quadrobot/core/textinput.h"
#include "quadrobot/core/yesnoselector.h"

#include "broker.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardItemModel>
#include <QTcpServer>
#include <QTcpSocket>
#include <QVector3D>
#include <QWindow>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::actions;
using namespace testing_env;

namespace {

void writeFile(const QString &path, const QString &text) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text.toUtf8());
}

class ActionServiceTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        if (MosquittoBroker::program().isEmpty())
            GTEST_SKIP() << "mosquitto is not installed (Debian package mosquitto)";
        ASSERT_TRUE(m_broker.start());
        m_webhook.listen(QHostAddress::LocalHost, 0);
        QObject::connect(&m_webhook, &QTcpServer::newConnection, [this] {
            QTcpSocket *s = m_webhook.nextPendingConnection();
            QObject::connect(s, &QTcpSocket::readyRead, [this, s] {
                m_webhookRequests.append(s->readAll());
                s->write("HTTP/1.1 204 No Content\r\nConnection: close\r\n\r\n");
                s->disconnectFromHost();
            });
        });
        const QString dir = m_dir.path();
        writeFile(dir + "/home.xml", QStringLiteral(R"(<list title="Home" rows="2" columns="3">
    <item name="Light on"><action type="mqtt" topic="home/bedroom/light/set" payload="ON" qos="1"/></item>
    <item name="Attention" say="I need help">
        <action type="mqtt" topic="care/alert" payload='{"alert":"attention","from":"{screen}"}' qos="1" timeout="30000"/>
        <action type="http" method="POST" url="http://127.0.0.1:%1/nurse-call" body="{say}"/>
        <action type="message" text="The patient asks for attention"/>
    </item>
    <item name="Forward">
        <action type="mqtt" topic="chair/drive" payload="FWD" hold="true" repeat="100" deadman="400"/>
        <action type="mqtt" topic="chair/drive" payload="STOP" when="stop"/>
    </item>
    <item name="Broken"><action type="lasers" topic="x"/></item>
    <item name="Rooms"><item name="Fan"><action type="mqtt" topic="home/fan/set" payload="ON"/></item></item>
    <item name="Call nurse" next="confirm">
        <action type="mqtt" topic="care/alert" qos="1" payload='{"alert":"attention","item":"{item}"}'/>
        <action type="mqtt" topic="care/alert" qos="1" when="cancelled" payload='{"alert":"cancelled","item":"{item}"}'/>
        <action type="message" when="cancelled" text="Nurse call cancelled"/>
        <action type="mqtt" topic="care/alert" qos="1" when="confirmed" payload='{"alert":"confirmed","item":"{item}"}'/>
    </item>
</list>)").arg(m_webhook.serverPort()));
        writeFile(dir + "/kb.xml", QStringLiteral(R"(<layout name="test">
    <row><key chars="hi"/><key action="space"/><key action="speak"/></row></layout>)"));
        writeFile(dir + "/main.xml", QStringLiteral(R"(<quadrobot version="1">
    <logging level="info" dir="logs"/>
    <handlers><handler plugin="KeySwitch" id="keys"/></handlers>
    <fuser plugin="NaiveFuser"/>
    <actions feedback="2000">
        <mqtt host="127.0.0.1" port="%1" objectTopic="arm/target"/>
        <speech output="file" dir="speech" speakAnswers="true"/>
    </actions>
    <screens start="home">
        <screen id="home" type="ItemSelector" list="home.xml"/>
        <screen id="yesno" type="YesNoSelector" questions="Are you in pain?"/>
        <screen id="confirm" type="YesNoSelector" questions="Is that what you want?" next="home"/>
        <screen id="keyboard" type="TextInput" layout="kb.xml" predictions="0"/>
        <screen id="objects" type="ObjectSelector"/>
    </screens>
</quadrobot>)").arg(m_broker.port()));
        Application::Options o;
        o.configPath = dir + "/main.xml";
        o.pluginDirs = {QStringLiteral(QUADROBOT_PLUGIN_DIR)};
        m_app = std::make_unique<Application>(o);
        QString fatal;
        ASSERT_TRUE(m_app->start(&fatal)) << fatal.toStdString();
        ASSERT_FALSE(m_app->usingSafeConfig()) << m_app->problems().join('\n').toStdString();
        m_service = std::make_unique<ActionService>(m_app.get());
        QObject::connect(m_service->runner(), &ActionRunner::finished,
                         [this](const ActionResult &r) { m_results.append(r); });
        m_sub = std::make_unique<Subscriber>(m_broker.port());
        ASSERT_TRUE(m_sub->waitSubscribed());
    }
    void TearDown() override {
        m_service.reset();
        m_app.reset();
    }

    void select(const QString &screen, int index) {
        Navigator *nav = m_app->navigator();
        ASSERT_TRUE(nav->show(screen));
        nav->current()->setCurrentIndex(index);
        nav->current()->selectCurrent();
    }
    std::vector<ReceivedMessage> on(const QString &topic) {
        std::vector<ReceivedMessage> out;
        for (const auto &m : m_sub->messages())
            if (m.topic == topic)
                out.push_back(m);
        return out;
    }

    QTemporaryDir m_dir;
    MosquittoBroker m_broker;
    QTcpServer m_webhook;
    QList<QByteArray> m_webhookRequests;
    std::unique_ptr<Application> m_app;
    std::unique_ptr<ActionService> m_service;
    std::unique_ptr<Subscriber> m_sub;
    QList<ActionResult> m_results;
};

} // namespace

TEST_F(ActionServiceTest, BadActionIsReportedWithPositionAndTheRestWorks) {
    const QString expected = QStringLiteral("home.xml:12:57: <action type=\"lasers\">: expected type "
                                            "mqtt, http, serial, program, speak, message or sound");
    EXPECT_EQ(m_service->problems(), QStringList{expected});
    EXPECT_TRUE(m_app->problems().contains(expected));
    select("home", 3); // "Broken": nothing runs, nothing breaks
    QTest::qWait(100);
    EXPECT_TRUE(m_results.isEmpty());
}

TEST_F(ActionServiceTest, SelectingAnItemPublishesItsExactMessage) {
    select("home", 0);
    ASSERT_TRUE(m_sub->waitCount(1));
    const auto m = on("home/bedroom/light/set");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].payload, "ON");
    EXPECT_EQ(m[0].qos, 1);
    ASSERT_TRUE(waitFor([&] { return m_results.size() == 1; }));
    EXPECT_EQ(m_results[0].status, ActionResult::Status::Ok);
    EXPECT_EQ(m_service->feedback(), QStringList{"\u2714 Light on: sent"});
    EXPECT_EQ(m_service->feedbackState(), "ok");
    // The feedback is brief: gone after feedback="2000".
    EXPECT_TRUE(waitFor([&] { return m_service->feedback().isEmpty(); }, 3000));
}

TEST_F(ActionServiceTest, SubListItemsRunTheirActionsOpeningTheSubListRunsNothing) {
    select("home", 4); // "Rooms" opens the sub-list
    QTest::qWait(200);
    EXPECT_TRUE(m_sub->messages().empty());
    m_app->navigator()->current()->setCurrentIndex(0);
    m_app->navigator()->current()->selectCurrent(); // "Fan"
    ASSERT_TRUE(m_sub->waitCount(1));
    EXPECT_EQ(on("home/fan/set").size(), 1u);
}

TEST_F(ActionServiceTest, AttentionAlertGoesToMqttAndWebhookAndTheScreen) {
    select("home", 1);
    ASSERT_TRUE(waitFor([&] { return m_results.size() == 3; }));
    for (const auto &r : m_results)
        EXPECT_EQ(r.status, ActionResult::Status::Ok) << r.target.toStdString() << ": " << r.message.toStdString();
    // "ok" means the broker has the message; the subscriber gets it a moment later.
    ASSERT_TRUE(m_sub->waitCount(1));
    const auto alert = on("care/alert");
    ASSERT_EQ(alert.size(), 1u);
    EXPECT_EQ(alert[0].payload, R"({"alert":"attention","from":"home"})");
    ASSERT_EQ(m_webhookRequests.size(), 1);
    EXPECT_TRUE(m_webhookRequests[0].startsWith("POST /nurse-call HTTP/1.1"));
    EXPECT_TRUE(m_webhookRequests[0].endsWith("I need help"));
    EXPECT_TRUE(m_service->feedback().contains("The patient asks for attention"));
}

TEST_F(ActionServiceTest, HoldToRunRepeatsWhileSelectedAndDeadmanStopsIt) {
    select("home", 2);
    EXPECT_TRUE(m_service->holding());
    // The patient keeps selecting (a held switch's auto-repeat) for 1 s.
    for (int i = 0; i < 5; ++i) {
        QTest::qWait(200);
        m_app->navigator()->current()->selectCurrent();
    }
    EXPECT_TRUE(m_service->holding());
    // Then lets go: the dead-man (400 ms) stops the chair.
    ASSERT_TRUE(waitFor([&] { return !m_service->holding(); }, 1500));
    ASSERT_TRUE(waitFor([&] { return !on("chair/drive").empty() && on("chair/drive").back().payload == "STOP"; }));
    const auto drive = on("chair/drive");
    const auto forwards = std::count_if(drive.begin(), drive.end(),
                                        [](const auto &m) { return m.payload == "FWD"; });
    // 1.0 s held + up to 0.4 s dead-man at one repeat per 100 ms.
    EXPECT_GE(forwards, 8);
    EXPECT_LE(forwards, 16);
    QTest::qWait(300);
    EXPECT_EQ(on("chair/drive").back().payload, "STOP") << "no FWD after the stop";
}

TEST_F(ActionServiceTest, HoldToRunStopsAtOnceWhenThePatientMovesOn) {
    select("home", 2);
    ASSERT_TRUE(m_service->holding());
    QTest::qWait(150);
    m_app->navigator()->current()->moveForward();
    EXPECT_FALSE(m_service->holding());
    ASSERT_TRUE(waitFor([&] { return !on("chair/drive").empty() && on("chair/drive").back().payload == "STOP"; }));
}

// The configured KeySwitch ("keys", Space selects) as the patient uses it: real key events
// to a window, through the fuser to the screen. Holding Space drives the chair for as long as
// it is down (the system's auto-repeat keeps the 400 ms dead-man armed), letting go stops it.
TEST_F(ActionServiceTest, HoldToRunStopsWhenTheSwitchIsReleased) {
    QWindow window;
    window.show();
    ASSERT_TRUE(m_app->navigator()->show("home"));
    m_app->navigator()->current()->setCurrentIndex(2); // "Forward"
    QTest::keyPress(&window, Qt::Key_Space);
    ASSERT_TRUE(m_service->holding());
    // Held for 1.2 s, three dead-man times: auto-repeat every 30 ms after a 500 ms delay.
    QTest::qWait(350);
    QElapsedTimer held;
    held.start();
    while (held.elapsed() < 850) {
        QKeyEvent repeat(QEvent::KeyPress, Qt::Key_Space, Qt::NoModifier, QString(), true);
        QCoreApplication::sendEvent(&window, &repeat);
        QTest::qWait(30);
    }
    ASSERT_TRUE(m_service->holding()) << "a held switch keeps the chair going past the dead-man";
    EXPECT_TRUE(m_service->feedback().contains("Forward: running - release to stop"))
        << m_service->feedback().join('|').toStdString();
    QElapsedTimer sinceRelease;
    sinceRelease.start();
    QTest::keyRelease(&window, Qt::Key_Space);
    EXPECT_FALSE(m_service->holding()) << "stopped by the release itself, not a timer";
    ASSERT_TRUE(waitFor([&] { return !on("chair/drive").empty() && on("chair/drive").back().payload == "STOP"; }));
    const qint64 stopMs = sinceRelease.elapsed();
    std::printf("release -> STOP at the subscriber: %lld ms\n", static_cast<long long>(stopMs));
    // The broker round trip on loopback; far below the 400 ms the dead-man would take.
    EXPECT_LT(stopMs, 200);
    const auto drive = on("chair/drive");
    const auto forwards = std::count_if(drive.begin(), drive.end(),
                                        [](const auto &m) { return m.payload == "FWD"; });
    EXPECT_GE(forwards, 9) << "1.2 s at one repeat per 100 ms";
    QTest::qWait(300);
    EXPECT_EQ(on("chair/drive").back().payload, "STOP") << "no FWD after the release";
}

// A device lost while its switch is down (unplugged, hung): no auto-repeat and no release
// ever come. The dead-man timer is the safety net and stops the chair after 400 ms.
TEST_F(ActionServiceTest, HoldToRunOfALostSwitchStopsByTheDeadman) {
    QWindow window;
    window.show();
    ASSERT_TRUE(m_app->navigator()->show("home"));
    m_app->navigator()->current()->setCurrentIndex(2);
    QElapsedTimer since;
    since.start();
    QTest::keyPress(&window, Qt::Key_Space);
    ASSERT_TRUE(m_service->holding());
    ASSERT_TRUE(waitFor([&] { return !m_service->holding(); }, 2000));
    const qint64 stoppedMs = since.elapsed();
    std::printf("lost switch: stopped by the dead-man after %lld ms\n", static_cast<long long>(stoppedMs));
    EXPECT_GE(stoppedMs, 360) << "Qt's coarse timers fire up to 5 % early";
    EXPECT_LT(stoppedMs, 700);
    ASSERT_TRUE(waitFor([&] { return !on("chair/drive").empty() && on("chair/drive").back().payload == "STOP"; }));
}

// The nurse call goes out the moment it is selected, before the confirmation question: a
// patient who cannot answer any more is still heard. "No" (selected by mistake) sends a
// cancellation the caregiver's phone can show; "Yes" confirms it. Through the real screens:
// the item's next= is the Yes/No screen "confirm".
TEST_F(ActionServiceTest, NurseCallGoesOutAtOnceAndNoSendsACancellation) {
    Navigator *nav = m_app->navigator();
    select("home", 5); // "Call nurse"
    ASSERT_EQ(nav->current()->screenId(), "confirm") << "the question follows the item";
    ASSERT_TRUE(waitFor([&] { return on("care/alert").size() == 1; }));
    EXPECT_EQ(on("care/alert")[0].payload, R"({"alert":"attention","item":"Call nurse"})")
        << "sent before any answer";
    QTest::qWait(200);
    EXPECT_EQ(on("care/alert").size(), 1u) << "nothing more until the patient answers";

    nav->current()->setCurrentIndex(1); // "No"
    nav->current()->selectCurrent();
    ASSERT_TRUE(waitFor([&] { return on("care/alert").size() == 2; }));
    EXPECT_EQ(on("care/alert")[1].payload, R"({"alert":"cancelled","item":"Call nurse"})");
    EXPECT_TRUE(m_service->feedback().contains("Nurse call cancelled"))
        << m_service->feedback().join('|').toStdString();
    ASSERT_TRUE(waitFor([&] {
        return m_service->feedback().contains("\u2714 Call nurse cancellation: sent");
    })) << m_service->feedback().join('|').toStdString();
    QTest::qWait(200);
    EXPECT_EQ(on("care/alert").size(), 2u) << "no confirmation after a No";

    // Again, answered Yes: the alert is confirmed.
    nav->current()->selectCurrent(); // leaves the full-screen answer for "home"
    ASSERT_EQ(nav->current()->screenId(), "home");
    select("home", 5);
    ASSERT_TRUE(waitFor([&] { return on("care/alert").size() == 3; }));
    nav->current()->setCurrentIndex(0); // "Yes"
    nav->current()->selectCurrent();
    ASSERT_TRUE(waitFor([&] { return on("care/alert").size() == 4; }));
    EXPECT_EQ(on("care/alert")[3].payload, R"({"alert":"confirmed","item":"Call nurse"})");

    // No answer at all (the screen is left another way): the alert stands, nothing follows,
    // and a later answer on that screen does not cancel an old alert.
    nav->current()->selectCurrent();
    select("home", 5);
    ASSERT_TRUE(waitFor([&] { return on("care/alert").size() == 5; }));
    ASSERT_TRUE(nav->show("home"));
    select("confirm", 1);
    QTest::qWait(300);
    EXPECT_EQ(on("care/alert").size(), 5u);
    EXPECT_EQ(on("care/alert")[4].payload, R"({"alert":"attention","item":"Call nurse"})");
}

TEST_F(ActionServiceTest, SelectedObjectIsHandedToTheArmAsJson) {
    QStandardItemModel model;
    model.setItemRoleNames({{Qt::UserRole + 1, "id"}, {Qt::UserRole + 2, "name"},
                            {Qt::UserRole + 3, "pose"}, {Qt::UserRole + 4, "shape"}});
    auto *cup = new QStandardItem;
    cup->setData(7, Qt::UserRole + 1);
    cup->setData(QStringLiteral("mug"), Qt::UserRole + 2);
    cup->setData(QVector3D(0.1f, -0.05f, 0.8f), Qt::UserRole + 3);
    cup->setData(QStringLiteral("cylinder"), Qt::UserRole + 4);
    model.appendRow(cup);
    auto *objects = qobject_cast<ObjectSelectorScreen *>(m_app->navigator()->screen("objects"));
    ASSERT_TRUE(objects);
    objects->setModel(&model);
    select("objects", 0);
    ASSERT_TRUE(m_sub->waitCount(1));
    const auto m = on("arm/target");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].qos, 1);
    const QJsonObject j = QJsonDocument::fromJson(m[0].payload).object();
    EXPECT_EQ(j.value("id").toInt(), 7);
    EXPECT_EQ(j.value("class").toString(), "mug");
    EXPECT_EQ(j.value("shape").toString(), "cylinder");
    const QJsonObject pose = j.value("pose").toObject();
    EXPECT_EQ(pose.value("frame").toString(), "camera");
    EXPECT_NEAR(pose.value("x").toDouble(), 0.1, 1e-6);
    EXPECT_NEAR(pose.value("y").toDouble(), -0.05, 1e-6);
    EXPECT_NEAR(pose.value("z").toDouble(), 0.8, 1e-6);
    EXPECT_TRUE(j.value("table").isNull()) << "not calibrated: no table frame";
    EXPECT_EQ(j.value("screen").toString(), "objects");

    // Calibrated: the model offers a table-frame pose too.
    model.setItemRoleNames({{Qt::UserRole + 1, "id"}, {Qt::UserRole + 2, "name"},
                            {Qt::UserRole + 3, "pose"}, {Qt::UserRole + 5, "tablePose"}});
    cup->setData(QVector3D(0.3f, 0.2f, 0.05f), Qt::UserRole + 5);
    const QJsonObject table = ActionService::objectMessage(model, 0, "objects").value("table").toObject();
    EXPECT_EQ(table.value("frame").toString(), "table");
    EXPECT_NEAR(table.value("x").toDouble(), 0.3, 1e-6);
}

TEST_F(ActionServiceTest, YesNoAnswerAndSpeakKeyAreSpoken) {
    select("yesno", 0); // "Yes"
    ASSERT_TRUE(waitFor([&] { return m_results.size() == 1; }, 10000));
    EXPECT_EQ(m_results[0].type, Action::Type::Speak);
    EXPECT_EQ(m_results[0].target, "Yes");
    EXPECT_EQ(m_results[0].status, ActionResult::Status::Ok) << m_results[0].message.toStdString();

    auto *kb = qobject_cast<TextInputScreen *>(m_app->navigator()->screen("keyboard"));
    ASSERT_TRUE(kb);
    select("keyboard", kb->indexOfKey("hi"));
    kb->setCurrentIndex(kb->indexOfKey("Speak"));
    kb->selectCurrent();
    ASSERT_TRUE(waitFor([&] { return m_results.size() == 2; }, 10000));
    EXPECT_EQ(m_results[1].target, "hi");
    EXPECT_EQ(m_results[1].status, ActionResult::Status::Ok);
    EXPECT_EQ(kb->text(), "hi") << "speaking keeps the text";
    const QStringList wavs = QDir(m_dir.path() + "/speech").entryList({"*.wav"}, QDir::Files);
    EXPECT_EQ(wavs.size(), 2);
}

// A cancellation needs a question to answer: without a Yes/No next= screen it is reported
// at start-up with its position, and the item's own alert still works.
TEST(ActionServiceConfirmation, CancelledWithoutAYesNoScreenIsReported) {
    ensureApp();
    QTemporaryDir dir;
    writeFile(dir.filePath("home.xml"), QStringLiteral(R"(<list title="Home">
    <item name="Call nurse">
        <action type="message" text="Nurse!"/>
        <action type="message" when="cancelled" text="Cancelled"/>
    </item>
</list>)"));
    writeFile(dir.filePath("main.xml"), QStringLiteral(R"(<quadrobot version="1">
    <handlers><handler plugin="KeySwitch" id="keys"/></handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="home"><screen id="home" type="ItemSelector" list="home.xml"/></screens>
</quadrobot>)"));
    Application::Options o;
    o.configPath = dir.filePath("main.xml");
    o.logDir = dir.filePath("logs");
    o.pluginDirs = {QStringLiteral(QUADROBOT_PLUGIN_DIR)};
    Application app(o);
    QString fatal;
    ASSERT_TRUE(app.start(&fatal)) << fatal.toStdString();
    ActionService service(&app);
    ASSERT_EQ(service.problems().size(), 1) << service.problems().join('\n').toStdString();
    EXPECT_EQ(service.problems()[0],
              "home.xml:4:66: when=\"confirmed\"/\"cancelled\" on \"Call nurse\" needs next=\"...\" "
              "naming a YesNoSelector screen (next=\"\")");
    app.navigator()->current()->selectCurrent();
    EXPECT_TRUE(waitFor([&] { return service.feedback().contains("Nurse!"); }));
}
