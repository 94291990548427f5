// SPDX-License-Identifier: GPL-3.0-or-later
// The device-stream recorder and replayer on their own: what is written is what comes
// back, at its time or at once; the size bound; damaged and foreign files.
#include "quadrobot/devicekit/streamrecorder.h"
#include "quadrobot/devicekit/streamreplayer.h"

#include "qtapp.h"

#include "quadrobot/plugin/eventlog.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QThread>

#include <gtest/gtest.h>

#include <thread>

using namespace quadrobot::devicekit;
using quadrobot::EventLog;
using namespace quadrobot::testing;

namespace {

StreamRecorder::Header header(bool text = false) {
    return {QStringLiteral("MindWave"), QStringLiteral("eeg"), QStringLiteral("serial"),
            QStringLiteral("/dev/ttyUSB0"), text};
}

/// What a replayer emitted, in order, with the wall time since start() of each.
struct Played {
    QList<QByteArray> data;
    QStringList markers;
    std::vector<qint64> recordedMs;
    std::vector<qint64> wallMs;
    bool finished = false;
    QElapsedTimer clock;

    explicit Played(StreamReplayer *r) {
        clock.start();
        QObject::connect(r, &StreamReplayer::dataReceived, [this](const QByteArray &b, qint64 ms) {
            data << b;
            recordedMs.push_back(ms);
            wallMs.push_back(clock.elapsed());
        });
        QObject::connect(r, &StreamReplayer::opened,
                         [this](const QString &d) { markers << QStringLiteral("open ") + d; });
        QObject::connect(r, &StreamReplayer::lost,
                         [this](const QString &d) { markers << QStringLiteral("lost ") + d; });
        QObject::connect(r, &StreamReplayer::finished, [this] { finished = true; });
    }
};

void writeFile(const QString &path, const QByteArray &bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

const QByteArray kHeaderLine =
    R"({"format":"quadrobot-device-stream","v":1,"device":"MindWave","instance":"eeg"})"
    "\n";

} // namespace

TEST(DeviceStream, RecordingPathSitsNextToTheEventStream) {
    EXPECT_EQ(recordingPathFor(QStringLiteral("/logs/events-20261213-101500-123.jsonl"),
                               QStringLiteral("eeg")),
              QStringLiteral("/logs/devices-20261213-101500-123-eeg.jsonl"));
    // An instance id is free text from the configuration: no folder can be made of it.
    EXPECT_EQ(recordingPathFor(QStringLiteral("/logs/events-1.jsonl"), QStringLiteral("../x y")),
              QStringLiteral("/logs/devices-1-___x_y.jsonl"));
    EXPECT_TRUE(recordingPathFor(QString(), QStringLiteral("eeg")).isEmpty());
}

TEST(DeviceStream, OptionsComeFromPluginParameters) {
    const auto o =
        DeviceStreamOptions::fromParams({{QStringLiteral("record"), true},
                                         {QStringLiteral("recordLimit"), 2},
                                         {QStringLiteral("replay"), QStringLiteral(" f ")},
                                         {QStringLiteral("replayTiming"), QStringLiteral("fast")}});
    EXPECT_TRUE(o.record);
    EXPECT_EQ(o.recordLimitBytes, 2 * 1024 * 1024);
    EXPECT_EQ(o.replayFile, QStringLiteral("f"));
    EXPECT_EQ(o.replayTiming, ReplayTiming::Fast);
    const auto d = DeviceStreamOptions::fromParams({});
    EXPECT_FALSE(d.record);
    EXPECT_FALSE(d.replaying());
    EXPECT_EQ(d.replayTiming, ReplayTiming::Original);
}

TEST(DeviceStream, EveryByteComesBackInOrderWithItsMarkers) {
    ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    QByteArray all256;
    for (int i = 0; i < 256; ++i)
        all256.append(char(i));
    {
        StreamRecorder rec(path, header(), 1 << 20);
        ASSERT_TRUE(rec.isRecording()) << rec.error().toStdString();
        rec.recordOpen(QStringLiteral("/dev/ttyUSB0 at 57600 bit/s"));
        rec.recordData(all256);
        rec.recordData(QByteArray("\xaa\xaa\x04", 3));
        rec.recordLost(QStringLiteral("no data for 3 s"));
        rec.recordOpen(QStringLiteral("again"));
        rec.recordData(QByteArray("\x00\n\xff", 3));
    }
    QString error;
    auto loaded = StreamRecording::load(path, QStringLiteral("MindWave"), &error);
    ASSERT_TRUE(loaded) << error.toStdString();
    EXPECT_EQ(loaded->instance, QStringLiteral("eeg"));
    EXPECT_EQ(loaded->source, QStringLiteral("/dev/ttyUSB0"));
    EXPECT_EQ(loaded->skippedLines, 0);
    StreamReplayer replayer(std::move(*loaded));
    Played played(&replayer);
    replayer.start(ReplayTiming::Fast);
    ASSERT_TRUE(waitUntil([&] { return played.finished; }, 2000));
    ASSERT_EQ(played.data.size(), 3);
    EXPECT_EQ(played.data[0], all256);
    EXPECT_EQ(played.data[1], QByteArray("\xaa\xaa\x04", 3));
    EXPECT_EQ(played.data[2], QByteArray("\x00\n\xff", 3));
    EXPECT_EQ(played.markers,
              (QStringList{QStringLiteral("open /dev/ttyUSB0 at 57600 bit/s"),
                           QStringLiteral("lost no data for 3 s"), QStringLiteral("open again")}));
    EXPECT_TRUE(replayer.isFinished());
}

TEST(DeviceStream, TextStreamsStayReadableInTheFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    {
        StreamRecorder rec(path, header(true), 1 << 20);
        rec.recordData(QByteArray(R"({"category":"heartbeat","statuscode":200})"
                                  "\n"));
        rec.recordData(QByteArray("\xff\xfe", 2)); // not UTF-8: kept exactly, as base64
    }
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray content = f.readAll();
    EXPECT_TRUE(content.contains(R"("text":"{\"category\":\"heartbeat\")")) << content.data();
    EXPECT_TRUE(content.contains(R"("b64":"//4=")")) << content.data();
    QString error;
    auto loaded = StreamRecording::load(path, {}, &error);
    ASSERT_TRUE(loaded);
    ASSERT_EQ(loaded->chunks.size(), 2u);
    EXPECT_EQ(loaded->chunks[1].bytes, QByteArray("\xff\xfe", 2));
}

TEST(DeviceStream, OriginalTimingPlaysEachChunkAtItsRecordedTime) {
    ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    writeFile(path, kHeaderLine + R"({"ms":0,"b64":"AQ=="}
{"ms":150,"b64":"Ag=="}
{"ms":300,"b64":"Aw=="}
)");
    QString error;
    auto loaded = StreamRecording::load(path, {}, &error);
    ASSERT_TRUE(loaded) << error.toStdString();
    StreamReplayer replayer(std::move(*loaded));
    Played played(&replayer);
    replayer.start(ReplayTiming::Original);
    ASSERT_TRUE(waitUntil([&] { return played.finished; }, 3000));
    ASSERT_EQ(played.wallMs.size(), 3u);
    EXPECT_EQ(played.recordedMs, (std::vector<qint64>{0, 150, 300}));
    // Never early; late only by scheduling (generous bound: the machine is shared).
    EXPECT_GE(played.wallMs[1], 150);
    EXPECT_GE(played.wallMs[2], 300);
    EXPECT_LT(played.wallMs[2], 300 + 1000); // not waiting twice; loose for a loaded machine
}

TEST(DeviceStream, FastTimingDoesNotWait) {
    ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    QByteArray body = kHeaderLine;
    for (int i = 0; i < 2000; ++i)
        body += QByteArray(R"({"ms":)") + QByteArray::number(i * 100) + R"(,"b64":"AQ=="})" + '\n';
    writeFile(path, body); // 200 s of recording
    auto loaded = StreamRecording::load(path, {}, nullptr);
    ASSERT_TRUE(loaded);
    StreamReplayer replayer(std::move(*loaded));
    Played played(&replayer);
    replayer.start(ReplayTiming::Fast);
    ASSERT_TRUE(waitUntil([&] { return played.finished; }, 5000));
    EXPECT_EQ(played.data.size(), 2000);
    EXPECT_EQ(played.recordedMs.back(), 199900);
}

TEST(DeviceStream, RecordingStopsAtItsSizeLimitWithAnEndLine) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    constexpr int kLimit = 4096;
    StreamRecorder rec(path, header(), kLimit);
    for (int i = 0; i < 1000; ++i)
        rec.recordData(QByteArray(40, char(i)));
    EXPECT_TRUE(rec.isTruncated());
    EXPECT_FALSE(rec.isRecording());
    EXPECT_LE(QFileInfo(path).size(), kLimit);
    EXPECT_GT(QFileInfo(path).size(), kLimit / 2);
    auto loaded = StreamRecording::load(path, {}, nullptr);
    ASSERT_TRUE(loaded);
    ASSERT_FALSE(loaded->chunks.empty());
    EXPECT_EQ(loaded->chunks.back().kind, StreamChunk::Kind::End);
    EXPECT_TRUE(loaded->chunks.back().text.contains(QStringLiteral("size limit")));
}

TEST(DeviceStream, RecordsFromSeveralThreadsWithoutTornLines) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    {
        StreamRecorder rec(path, header(), 1 << 24);
        std::thread a([&] {
            for (int i = 0; i < 2000; ++i)
                rec.recordData(QByteArray(8, 'a'));
        });
        for (int i = 0; i < 2000; ++i)
            rec.recordData(QByteArray(8, 'b'));
        a.join();
    }
    auto loaded = StreamRecording::load(path, {}, nullptr);
    ASSERT_TRUE(loaded);
    EXPECT_EQ(loaded->skippedLines, 0);
    EXPECT_EQ(loaded->chunks.size(), 4000u);
}

TEST(DeviceStream, ACrashMidWriteLosesOnlyThatLine) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.jsonl"));
    writeFile(path, kHeaderLine + R"({"ms":0,"b64":"AQ=="}
garbage that is not json
{"ms":5,"b64":"not base64!"}
{"ms":6}
{"ms":10,"b64":"Ag=="}
{"ms":12,"b64":"Aw)");
    QString error;
    auto loaded = StreamRecording::load(path, QStringLiteral("MindWave"), &error);
    ASSERT_TRUE(loaded) << error.toStdString();
    EXPECT_EQ(loaded->skippedLines, 4);
    ASSERT_EQ(loaded->chunks.size(), 2u);
    EXPECT_EQ(loaded->chunks[0].bytes, QByteArray(1, '\x01'));
    EXPECT_EQ(loaded->chunks[1].bytes, QByteArray(1, '\x02'));
}

TEST(DeviceStream, ForeignOrNewerFilesAreRejectedNamingFileLineAndColumn) {
    QTemporaryDir dir;
    const QString events = dir.filePath(QStringLiteral("events.jsonl"));
    writeFile(events, R"({"v":1,"type":"session_started"})"
                      "\n");
    QString error;
    EXPECT_FALSE(StreamRecording::load(events, {}, &error));
    EXPECT_EQ(error, events + QStringLiteral(":1:1: not a Quadrobot device recording (no "
                                             "\"format\":\"quadrobot-device-stream\" header)"));

    const QString newer = dir.filePath(QStringLiteral("newer.jsonl"));
    writeFile(newer, R"({"format":"quadrobot-device-stream","v":2,"device":"MindWave"})"
                     "\n");
    EXPECT_FALSE(StreamRecording::load(newer, {}, &error));
    EXPECT_TRUE(error.endsWith(QStringLiteral(":1:1: recording format 2; this Quadrobot reads up "
                                              "to 1")))
        << error.toStdString();

    const QString other = dir.filePath(QStringLiteral("other.jsonl"));
    writeFile(other, kHeaderLine);
    EXPECT_FALSE(StreamRecording::load(other, QStringLiteral("EyeTribe"), &error));
    EXPECT_TRUE(error.endsWith(QStringLiteral("a recording of a MindWave device, not of EyeTribe")))
        << error.toStdString();

    const QString broken = dir.filePath(QStringLiteral("broken.jsonl"));
    writeFile(broken, "\n{\"format\": oops}\n");
    EXPECT_FALSE(StreamRecording::load(broken, {}, &error));
    EXPECT_TRUE(error.startsWith(broken + QStringLiteral(":2:12: not a Quadrobot device")))
        << error.toStdString();

    EXPECT_FALSE(StreamRecording::load(dir.filePath(QStringLiteral("missing")), {}, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("cannot open the recording"))) << error.toStdString();
}

TEST(DeviceStream, SessionRecorderIsAnnouncedInTheEventStream) {
    QTemporaryDir dir;
    const QString events = dir.filePath(QStringLiteral("events-20261213-120000-000.jsonl"));
    ASSERT_TRUE(EventLog::open(events, nullptr));
    QJsonObject announced;
    const int id = EventLog::addObserver([&](const QJsonObject &e) {
        if (e.value(QStringLiteral("type")).toString() == QLatin1String("device_recording"))
            announced = e;
    });
    auto rec = StreamRecorder::forSession(QStringLiteral("test"), header(), 1 << 20);
    EventLog::removeObserver(id);
    EventLog::close();
    ASSERT_TRUE(rec);
    EXPECT_EQ(rec->path(), dir.filePath(QStringLiteral("devices-20261213-120000-000-eeg.jsonl")));
    EXPECT_TRUE(QFileInfo::exists(rec->path()));
    EXPECT_EQ(announced.value(QStringLiteral("file")).toString(), rec->path());
    EXPECT_EQ(announced.value(QStringLiteral("device")).toString(), QStringLiteral("eeg"));
    // Without a session folder nothing is recorded, and nothing fails.
    EXPECT_FALSE(StreamRecorder::forSession(QStringLiteral("test"), header(), 1 << 20));
}
