// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/report/analysis.h"
#include "quadrobot/report/eventlogreader.h"
#include "quadrobot/report/reportwriter.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot::report;

namespace {

/// Writes a hand-made event stream the way the app does (docs/events.md).
class StreamWriter {
public:
    explicit StreamWriter(const QString &path) : m_file(path) {
        QDir().mkpath(QFileInfo(path).absolutePath());
        m_file.open(QIODevice::WriteOnly);
    }
    void event(qint64 ms, const char *type, QJsonObject fields = {}) {
        fields.insert("v", 1);
        fields.insert("ms", ms);
        fields.insert("seq", ++m_seq);
        fields.insert("t", QDateTime::fromMSecsSinceEpoch(1796983200000LL + ms, Qt::UTC).toString(Qt::ISODateWithMs));
        fields.insert("type", QLatin1String(type));
        m_file.write(QJsonDocument(fields).toJson(QJsonDocument::Compact) + '\n');
    }
    void command(qint64 ms, const char *device, const char *plugin, const char *command) {
        event(ms, "command_received", {{"device", device}, {"plugin", plugin}, {"command", command}});
        event(ms, "command_forwarded", {{"device", device}, {"plugin", plugin}, {"command", command}});
    }
    void raw(const QByteArray &bytes) { m_file.write(bytes); }
    QFile m_file;
    qint64 m_seq = 0;
};

/// The thesis task (5.2): from the grid shown to cell 12 selected, with a switch.
void cellTwelve(StreamWriter &w, qint64 t0, qint64 step, const char *device, const char *plugin) {
    w.event(t0, "screen_shown", {{"screen", "main"}, {"screen_type", "ItemSelector"}});
    for (int i = 1; i <= 11; ++i) {
        w.command(t0 + i * step, device, plugin, "moveForward");
        w.event(t0 + i * step, "item_current", {{"screen", "main"}, {"index", i}, {"item", QStringLiteral("Cell %1").arg(i + 1)}});
    }
    w.command(t0 + 12 * step, device, plugin, "selectCurrent");
    w.event(t0 + 12 * step, "item_selected", {{"screen", "main"}, {"index", 11}, {"item", "Cell 12"}});
}

QList<TaskSpec> cellTwelveTask() {
    QString error;
    auto tasks = TaskSpec::parse(R"({"tasks":[{"name":"cell12",
        "start":{"type":"screen_shown","screen":"main"},
        "target":{"type":"item_selected","screen":"main","index":11}}]})", &error);
    EXPECT_TRUE(tasks) << error.toStdString();
    return tasks.value_or(QList<TaskSpec>{});
}

} // namespace

TEST(Summary, MeanStdAndConfidenceIntervalByHand) {
    // 12, 13, 14: mean 13, s = 1, t(0.975, 2) = 4.303 -> CI 4.303 / sqrt(3) = 2.484
    const Summary s = Summary::of({12, 13, 14});
    EXPECT_EQ(s.n, 3);
    EXPECT_DOUBLE_EQ(s.mean, 13);
    EXPECT_DOUBLE_EQ(s.stdDev, 1);
    EXPECT_NEAR(s.ci95, 2.4843, 1e-3);
    EXPECT_DOUBLE_EQ(s.median, 13);
}

TEST(Report, CellTwelveTaskTimesActionsAndErrorsPerAttempt) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("anna/events-1.jsonl"));
        cellTwelve(w, 0, 1000, "sip", "SipPuff");      // 12 s, 12 actions
        cellTwelve(w, 20000, 1100, "sip", "SipPuff");  // 13.2 s
    }
    {
        StreamWriter w(dir.filePath("anna/events-2.jsonl"));
        // A wrong selection, undone, then the right one: 2 errors.
        w.event(0, "screen_shown", {{"screen", "main"}, {"screen_type", "ItemSelector"}});
        w.command(1000, "sip", "SipPuff", "selectCurrent");
        w.event(1000, "item_selected", {{"screen", "main"}, {"index", 0}, {"item", "Cell 1"}});
        w.event(2000, "undo", {{"screen", "main"}});
        cellTwelve(w, 3000, 1000, "sip", "SipPuff");
    }
    const auto sessions = readLogs({dir.path()});
    ASSERT_EQ(sessions.size(), 2);
    const Report r = analyze(sessions, cellTwelveTask());
    ASSERT_EQ(r.attempts.size(), 3);
    EXPECT_TRUE(r.attempts[0].completed);
    EXPECT_DOUBLE_EQ(r.attempts[0].seconds, 12.0);
    EXPECT_EQ(r.attempts[0].actions, 12);
    EXPECT_EQ(r.attempts[0].errors, 0);
    EXPECT_DOUBLE_EQ(r.attempts[1].seconds, 13.2);
    // Second file: the attempt starts at the first screen_shown (0) and ends at 15 s.
    EXPECT_DOUBLE_EQ(r.attempts[2].seconds, 15.0);
    EXPECT_EQ(r.attempts[2].errors, 2);
    EXPECT_EQ(r.attempts[2].actions, 13);
    const Summary time = r.taskTime.value("anna|cell12|SipPuff");
    EXPECT_EQ(time.n, 3);
    EXPECT_NEAR(time.mean, (12.0 + 13.2 + 15.0) / 3, 1e-9);
    EXPECT_NEAR(r.taskErrors.value("anna|cell12|SipPuff").mean, 2.0 / 3, 1e-9);
}

TEST(Report, DeviceRatesSelectionsAndErrorRates) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("bob/events-1.jsonl"));
        w.event(0, "screen_shown", {{"screen", "main"}, {"screen_type", "ItemSelector"}});
        for (int i = 1; i <= 4; ++i) {
            w.command(i * 15000 - 5000, "scan", "AutoScroll", "moveForward");
            w.command(i * 15000, "keys", "KeySwitch", "selectCurrent");
            w.event(i * 15000, "item_selected", {{"screen", "main"}, {"index", i}, {"item", "X"}});
        }
        w.event(61000, "undo", {{"screen", "main"}}); // corrects the last selection (at 60 s)
        w.event(120000, "session_ended");
    }
    const Report r = analyze(readLogs({dir.path()}), {});
    ASSERT_EQ(r.devices.size(), 2);
    const DeviceStats &keys = r.devices[0].device == "keys" ? r.devices[0] : r.devices[1];
    EXPECT_EQ(keys.commands, 4);
    EXPECT_EQ(keys.selections, 4);
    EXPECT_DOUBLE_EQ(keys.minutes, 2.0);
    EXPECT_DOUBLE_EQ(keys.commandsPerMinute(), 2.0);
    ASSERT_EQ(r.combinations.size(), 1);
    const CombinationStats &c = r.combinations.first();
    EXPECT_EQ(c.combination, "AutoScroll+KeySwitch");
    EXPECT_EQ(c.selections, 4);
    EXPECT_EQ(c.errors, 1);
    EXPECT_DOUBLE_EQ(c.errorRate(), 0.25);
    EXPECT_EQ(c.secondsPerSelection, (QList<double>{15, 15, 15, 15}));
}

TEST(Report, RecommendsTheCombinationWithTheFastestCorrectSelections) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("cara/events-1.jsonl"));
        cellTwelve(w, 0, 1000, "sip", "SipPuff"); // 12 s per selection
        for (int i = 1; i < 5; ++i)
            cellTwelve(w, i * 20000, 1000, "sip", "SipPuff");
    }
    {
        StreamWriter w(dir.filePath("cara/events-2.jsonl"));
        for (int i = 0; i < 5; ++i)
            cellTwelve(w, i * 40000, 3000, "speech", "PocketSphinx"); // 36 s
    }
    const Report r = analyze(readLogs({dir.path()}), {});
    ASSERT_EQ(r.recommendations.size(), 1);
    EXPECT_EQ(r.recommendations.first().combination, "SipPuff");
    EXPECT_NEAR(r.recommendations.first().secondsPerCorrectSelection, 12.0, 1e-9);
}

TEST(Report, TextEntryRateKeystrokeSavingsAndPhrases) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("dan/events-1.jsonl"));
        w.event(0, "screen_shown", {{"screen", "text"}, {"screen_type", "TextInput"}});
        // "pain" typed with 2 key selections + 1 prediction (3 selections for 4 characters).
        w.event(1000, "item_selected", {{"screen", "text"}, {"item", "p"}});
        w.event(1000, "text_changed", {{"screen", "text"}, {"text", "p"}});
        w.event(2000, "item_selected", {{"screen", "text"}, {"item", "a"}});
        w.event(2000, "text_changed", {{"screen", "text"}, {"text", "pa"}});
        w.event(3000, "item_selected", {{"screen", "text"}, {"item", "pain"}});
        w.event(3000, "prediction_chosen", {{"screen", "text"}, {"word", "pain"}});
        w.event(3000, "text_changed", {{"screen", "text"}, {"text", "pain "}});
        w.event(61000, "item_selected", {{"screen", "text"}, {"item", "Clear"}});
        w.event(61000, "text_changed", {{"screen", "text"}, {"text", ""}});
    }
    const Report r = analyze(readLogs({dir.path()}), {});
    ASSERT_EQ(r.text.size(), 1);
    const TextStats &t = r.text.first();
    EXPECT_EQ(t.characters, 4);
    EXPECT_EQ(t.keySelections, 4); // p, a, pain, Clear
    EXPECT_EQ(t.predictionsChosen, 1);
    EXPECT_DOUBLE_EQ(t.typingMinutes, 1.0);
    EXPECT_DOUBLE_EQ(t.charactersPerMinute(), 4.0);
    EXPECT_EQ(r.phrases.value("pain"), 1);
}

TEST(Report, HealthTimelineHasLostAndPoorSignalPeriodsAndTheFallbackTaken) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("logs/anna/events-1.jsonl"));
        w.event(0, "config_fallback", {{"config", "/etc/quadrobot.xml"}, {"errors", 2}});
        w.event(0, "device_health", {{"device", "eyes"}, {"health", "connected"}});
        w.event(0, "device_health", {{"device", "sip"}, {"health", "connected"}});
        w.command(1000, "eyes", "EyeTribe", "selectCurrent");
        // The eye tracker loses the eyes for 4 s; the patient carries on with sip/puff.
        w.event(2000, "device_health", {{"device", "eyes"}, {"health", "poor_signal"},
                                        {"message", "EyeTribe: eyes not found"}});
        w.command(3000, "sip", "SipPuff", "moveForward");
        w.command(4000, "sip", "SipPuff", "selectCurrent");
        w.command(5000, "eyes", "EyeTribe", "selectCurrent"); // its own command: no fallback
        w.event(6000, "device_health", {{"device", "eyes"}, {"health", "connected"}});
        // Then sip/puff is unplugged until the end of the session, and nothing else is used.
        w.event(7000, "device_health", {{"device", "sip"}, {"health", "lost"}});
        w.event(9000, "session_ended");
    }
    const Report r = analyze(readLogs({dir.filePath("logs")}), {});
    ASSERT_EQ(r.health.size(), 6);
    EXPECT_EQ(r.health[0].health, QStringLiteral("config_fallback"));
    const HealthEntry &poor = r.health[3];
    EXPECT_EQ(poor.device, QStringLiteral("eyes"));
    EXPECT_EQ(poor.health, QStringLiteral("poor_signal"));
    EXPECT_DOUBLE_EQ(poor.durationS, 4.0);
    EXPECT_EQ(poor.fallbackDevices, QStringList{QStringLiteral("sip")});
    EXPECT_TRUE(r.health[4].fallbackDevices.isEmpty()); // connected again: nothing to replace
    const HealthEntry &lost = r.health[5];
    EXPECT_EQ(lost.health, QStringLiteral("lost"));
    EXPECT_DOUBLE_EQ(lost.durationS, -1.0); // until the end
    EXPECT_TRUE(lost.fallbackDevices.isEmpty());
    // sip was connected from 0 to 7 s.
    EXPECT_DOUBLE_EQ(r.health[2].durationS, 7.0);
}

TEST(EventLogReader, TruncatedAndCorruptLinesAreCountedAndSkipped) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("eve/events-1.jsonl"));
        w.event(0, "screen_shown", {{"screen", "main"}});
        w.raw("this is not json\n");
        w.raw("{\"v\":1,\"type\":\"no_ms\"}\n");
        w.event(5, "item_selected", {{"screen", "main"}, {"index", 0}, {"item", "A"}});
        w.raw("{\"v\":1,\"ms\":9,\"seq\":9,\"type\":\"item_sel"); // crash mid-write
    }
    const Session s = readSession(dir.filePath("eve/events-1.jsonl"));
    EXPECT_TRUE(s.rejected.isEmpty());
    EXPECT_EQ(s.events.size(), 2);
    EXPECT_EQ(s.corruptLines, 3);
    EXPECT_EQ(s.profile, "eve");
    const Report r = analyze({s}, {});
    EXPECT_EQ(r.corruptLines, 3);
}

TEST(EventLogReader, ANewerFormatIsRejectedWithAMessage) {
    QTemporaryDir dir;
    QFile f(dir.filePath("events-9.jsonl"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"v\":2,\"ms\":0,\"seq\":1,\"type\":\"screen_shown\"}\n");
    f.close();
    const Session s = readSession(f.fileName());
    EXPECT_TRUE(s.rejected.contains("newer Quadrobot")) << s.rejected.toStdString();
    EXPECT_TRUE(s.events.isEmpty());
    const Report r = analyze({s}, {});
    EXPECT_EQ(r.sessions, 0);
    ASSERT_EQ(r.rejected.size(), 1);
}

TEST(EventLogReader, TimeWindowKeepsOnlyEventsInside) {
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("f/events-1.jsonl"));
        for (int i = 0; i < 10; ++i)
            w.event(i * 1000, "item_current", {{"screen", "main"}, {"index", i}});
    }
    ReadOptions o;
    o.from = QDateTime::fromMSecsSinceEpoch(1796983200000LL + 3000, Qt::UTC);
    o.to = QDateTime::fromMSecsSinceEpoch(1796983200000LL + 6000, Qt::UTC);
    EXPECT_EQ(readSession(dir.filePath("f/events-1.jsonl"), o).events.size(), 4);
}

TEST(TaskSpec, BadTaskFilesSayWhatIsMissing) {
    QString error;
    EXPECT_FALSE(TaskSpec::parse("{", &error));
    EXPECT_TRUE(error.contains("task file"));
    EXPECT_FALSE(TaskSpec::parse(R"({"tasks":[{"name":"x","start":{"type":"a"}}]})", &error));
    EXPECT_TRUE(error.contains("target"));
}

TEST(ReportWriter, WritesHtmlCsvAndCharts) {
    static int argc = 1;
    static char name[] = "report_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QApplication(argc, argv);
    QTemporaryDir dir;
    {
        StreamWriter w(dir.filePath("logs/anna/events-1.jsonl"));
        cellTwelve(w, 0, 1000, "sip", "SipPuff");
        w.event(13000, "device_health", {{"device", "sip"}, {"health", "lost"}, {"message", "Sip/puff unplugged"}});
        w.event(16000, "device_health", {{"device", "sip"}, {"health", "connected"}});
    }
    const Report r = analyze(readLogs({dir.filePath("logs")}), cellTwelveTask());
    ASSERT_EQ(r.health.size(), 2);
    EXPECT_DOUBLE_EQ(r.health[0].durationS, 3.0);
    QString error;
    ASSERT_TRUE(writeReport(r, dir.filePath("out"), &error)) << error.toStdString();
    for (const char *f : {"report.html", "devices.csv", "combinations.csv", "tasks.csv",
                          "task_attempts.csv", "health.csv", "selection_times.png",
                          "commands_per_minute.png", "task_times.png"})
        EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("out/") + f))) << f;
    QFile tasks(dir.filePath("out/tasks.csv"));
    ASSERT_TRUE(tasks.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(tasks.readAll());
    EXPECT_TRUE(text.contains("anna,cell12,SipPuff,1,12.00")) << text.toStdString();
    QFile html(dir.filePath("out/report.html"));
    ASSERT_TRUE(html.open(QIODevice::ReadOnly));
    EXPECT_TRUE(html.readAll().contains("Sip/puff unplugged"));
}

TEST(ReportWriter, CsvFieldsAreQuotedWhenNeeded) {
    EXPECT_EQ(csvField("plain"), "plain");
    EXPECT_EQ(csvField("a,b"), "\"a,b\"");
    EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
}
