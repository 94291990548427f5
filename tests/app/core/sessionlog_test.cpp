// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/sessionlog.h"

#include "qt_test_env.h"
#include "quadrobot/plugin/eventlog.h"
#include "quadrobot/plugin/log.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

TEST(SessionLog, WritesIsoTimestampedLogAndJsonEventStream) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    LoggingConfig config;
    config.viewerTypes = {QStringLiteral("warning"), QStringLiteral("error")};
    QString logFile;
    QString eventFile;
    {
        SessionLog session;
        QString error;
        ASSERT_TRUE(session.open(config, dir.path(), &error)) << error.toStdString();
        logFile = session.logPath();
        eventFile = session.eventPath();
        log::get("tests.session")->info("plain information");
        log::get("tests.session")->warn("the sip/puff tube came loose");
        EventLog::record(QStringLiteral("item_selected"), {{QStringLiteral("item"), "Water"}});
        // The viewer receives the configured types only, on the Qt thread.
        ASSERT_TRUE(testing_env::waitFor([&] { return !session.latestMessage().isEmpty(); }));
        EXPECT_EQ(session.latestMessage(), "the sip/puff tube came loose");
        EXPECT_EQ(session.latestType(), "warning");
        EXPECT_EQ(session.recentMessages().size(), 1);
    }
    QFile log(logFile);
    ASSERT_TRUE(log.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(log.readAll());
    static const QRegularExpression iso(
        QStringLiteral(R"(^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}[+-]\d\d:\d\d \[warning\] \[tests\.session\] the sip/puff tube came loose$)"),
        QRegularExpression::MultilineOption);
    EXPECT_TRUE(iso.match(text).hasMatch()) << text.toStdString();
    EXPECT_TRUE(text.contains("plain information"));

    QFile events(eventFile);
    ASSERT_TRUE(events.open(QIODevice::ReadOnly));
    QStringList types;
    qint64 lastSeq = 0;
    for (const QByteArray &line : events.readAll().split('\n')) {
        if (line.isEmpty())
            continue;
        const QJsonObject e = QJsonDocument::fromJson(line).object();
        ASSERT_FALSE(e.isEmpty()) << line.toStdString();
        EXPECT_EQ(e.value("v").toInt(), 1);
        EXPECT_GT(e.value("seq").toInteger(), lastSeq);
        lastSeq = e.value("seq").toInteger();
        types.append(e.value("type").toString());
    }
    EXPECT_EQ(types, (QStringList{"session_started", "item_selected", "session_ended"}));
}

TEST(SessionLog, UnwritableFolderIsReportedAndLoggingGoesOn) {
    testing_env::ensureApp();
    SessionLog session;
    QString error;
    EXPECT_FALSE(session.open(LoggingConfig{}, QStringLiteral("/proc/quadrobot-cannot-be-here"), &error));
    EXPECT_TRUE(error.contains("cannot")) << error.toStdString();
    log::get("tests.session")->error("still logging");
    EXPECT_TRUE(testing_env::waitFor([&] { return session.latestMessage() == "still logging"; }));
}
