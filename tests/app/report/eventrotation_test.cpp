// SPDX-License-Identifier: GPL-3.0-or-later
// The event stream rotates by size (EventLog, docs/events.md) and the report still reads one
// session across the rotated files: an eye tracker writes ~45 MB an hour, a day-long session
// must neither fill the disk nor fall apart into unreadable pieces for the analyst.
#include "quadrobot/plugin/eventlog.h"
#include "quadrobot/report/eventlogreader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

/// Sets the rotation knobs for the next EventLog::open and restores them afterwards.
class RotationSetting {
public:
    RotationSetting(int bytes, int files) {
        qputenv("QUADROBOT_EVENT_ROTATE_BYTES", QByteArray::number(bytes));
        qputenv("QUADROBOT_EVENT_ROTATE_FILES", QByteArray::number(files));
    }
    ~RotationSetting() {
        qunsetenv("QUADROBOT_EVENT_ROTATE_BYTES");
        qunsetenv("QUADROBOT_EVENT_ROTATE_FILES");
        EventLog::close();
    }
};

/// One cursor command as the eye tracker produces 30 times a second (~200 bytes a line).
void recordCursor(int i) {
    EventLog::record(QStringLiteral("command_received"),
                     {{QStringLiteral("device"), QStringLiteral("eyes")},
                      {QStringLiteral("plugin"), QStringLiteral("EyeTribe")},
                      {QStringLiteral("command"), QStringLiteral("cursorCoordinates")},
                      {QStringLiteral("x"), i % 1280},
                      {QStringLiteral("y"), i % 800}});
}

QStringList streamFileNames(const QDir &dir) {
    return dir.entryList({QStringLiteral("events-*.jsonl")}, QDir::Files, QDir::Name);
}

/// Every line of \a path is one whole JSON event; returns their seq numbers.
std::vector<qint64> seqsOf(const QString &path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    const QByteArray all = f.readAll();
    EXPECT_TRUE(all.isEmpty() || all.endsWith('\n')) << path.toStdString() << " ends mid-line";
    std::vector<qint64> seqs;
    for (const QByteArray &line : all.split('\n')) {
        if (line.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonObject e = QJsonDocument::fromJson(line, &error).object();
        EXPECT_EQ(error.error, QJsonParseError::NoError)
            << path.toStdString() << ": " << line.toStdString();
        seqs.push_back(e.value(QStringLiteral("seq")).toInteger());
    }
    return seqs;
}

} // namespace

TEST(EventRotation, AFullFileMovesToNumberedPartsOfWholeLinesAndTheReportReadsThemAsOneSession) {
    QTemporaryDir dir;
    const QString path =
        QDir(dir.path()).filePath(QStringLiteral("events-20261213-101500-000.jsonl"));
    qint64 firstSeq = 0;
    {
        RotationSetting rotation(8192, 10);
        QString error;
        ASSERT_TRUE(EventLog::open(path, &error)) << error.toStdString();
        EventLog::record(QStringLiteral("session_started"));
        for (int i = 0; i < 150; ++i)
            recordCursor(i);
        EventLog::record(QStringLiteral("session_ended"));
    }
    // ~150 lines of ~190 bytes = ~28 KiB: the current file and three or four rotated parts.
    const QStringList names = streamFileNames(QDir(dir.path()));
    ASSERT_GE(names.size(), 4) << names.join(' ').toStdString();
    EXPECT_TRUE(names.contains(QStringLiteral("events-20261213-101500-000.jsonl")));
    EXPECT_TRUE(names.contains(QStringLiteral("events-20261213-101500-000.1.jsonl")));
    EXPECT_TRUE(names.contains(QStringLiteral("events-20261213-101500-000.2.jsonl")));

    // Oldest part first, each at most the rotation size, whole lines, seq without a gap.
    const QStringList files = report::streamFiles(path);
    ASSERT_EQ(files.size(), names.size());
    EXPECT_EQ(files.last(), path);
    std::vector<qint64> seqs;
    for (const QString &f : files) {
        EXPECT_LE(QFileInfo(f).size(), 8192) << f.toStdString();
        const auto part = seqsOf(f);
        EXPECT_FALSE(part.empty()) << f.toStdString();
        seqs.insert(seqs.end(), part.begin(), part.end());
    }
    ASSERT_EQ(seqs.size(), 152u);
    firstSeq = seqs.front();
    for (std::size_t i = 1; i < seqs.size(); ++i)
        ASSERT_EQ(seqs[i], seqs[i - 1] + 1) << "at line " << i;

    // The analyst's reader: one session with every event, in order, whichever file is named.
    const auto sessions = report::readLogs({dir.path()});
    ASSERT_EQ(sessions.size(), 1);
    const report::Session &s = sessions.first();
    EXPECT_EQ(s.file, path);
    EXPECT_EQ(s.parts, files.size());
    EXPECT_TRUE(s.rejected.isEmpty()) << s.rejected.toStdString();
    EXPECT_EQ(s.corruptLines, 0);
    ASSERT_EQ(s.events.size(), 152);
    EXPECT_EQ(s.events.first().type, QStringLiteral("session_started"));
    EXPECT_EQ(s.events.last().type, QStringLiteral("session_ended"));
    EXPECT_EQ(s.events.first().seq, firstSeq);
    const report::Session fromPart = report::readSession(
        QDir(dir.path()).filePath(QStringLiteral("events-20261213-101500-000.2.jsonl")));
    EXPECT_EQ(fromPart.file, path);
    EXPECT_EQ(fromPart.events.size(), 152);
}

TEST(EventRotation, OnlyTheNewestPartsAreKeptSoARunawayDeviceCannotFillTheDisk) {
    QTemporaryDir dir;
    const QString path =
        QDir(dir.path()).filePath(QStringLiteral("events-20261213-101600-000.jsonl"));
    {
        RotationSetting rotation(4096, 3);
        QString error;
        ASSERT_TRUE(EventLog::open(path, &error)) << error.toStdString();
        for (int i = 0; i < 400; ++i)
            recordCursor(i);
        EventLog::record(QStringLiteral("session_ended"));
    }
    // ~76 KiB written at 4 KiB a file: the current file and the 3 newest parts remain.
    const QStringList names = streamFileNames(QDir(dir.path()));
    EXPECT_EQ(names.size(), 4) << names.join(' ').toStdString();
    EXPECT_FALSE(QFile::exists(
        QDir(dir.path()).filePath(QStringLiteral("events-20261213-101600-000.4.jsonl"))));
    qint64 bytes = 0;
    for (const QString &n : names)
        bytes += QFileInfo(QDir(dir.path()).filePath(n)).size();
    EXPECT_LE(bytes, 4 * 4096);

    // What is kept is the end of the session, whole and in order.
    const report::Session s = report::readSession(path);
    EXPECT_EQ(s.corruptLines, 0);
    ASSERT_GT(s.events.size(), 20);
    EXPECT_EQ(s.events.last().type, QStringLiteral("session_ended"));
    for (qsizetype i = 1; i < s.events.size(); ++i)
        ASSERT_EQ(s.events[i].seq, s.events[i - 1].seq + 1) << "at event " << i;
}

TEST(EventRotation, AStreamThatIsNotRotatedIsReadAsBefore) {
    QTemporaryDir dir;
    const QString path =
        QDir(dir.path()).filePath(QStringLiteral("events-20261213-101700-000.jsonl"));
    {
        RotationSetting rotation(1 << 20, 3);
        QString error;
        ASSERT_TRUE(EventLog::open(path, &error)) << error.toStdString();
        for (int i = 0; i < 20; ++i)
            recordCursor(i);
    }
    EXPECT_EQ(streamFileNames(QDir(dir.path())),
              QStringList{QStringLiteral("events-20261213-101700-000.jsonl")});
    const report::Session s = report::readSession(path);
    EXPECT_EQ(s.parts, 1);
    EXPECT_EQ(s.events.size(), 20);
}
