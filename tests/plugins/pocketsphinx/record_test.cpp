// SPDX-License-Identifier: GPL-3.0-or-later
// The speech-model tool records the takes itself (quadrobot-speech-train --record, issue 6):
// the real binary cuts a recording made in the test (espeak-ng words in a quiet room's noise,
// as a therapist's one long arecord file would be) into one WAV file per take with the live
// plugin's segmenter, says what it did with every utterance, never replaces a take, and its
// takes enrol; without a microphone it says so and writes nothing.
#include "audiofile.h"
#include "audiosource.h"
#include "speechcorpus.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace quadrobot::speech;

namespace {

const QString kTool = QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot-speech-train");

// The user: a held-out voice (West Midlands English, 185 wpm), as in enrolled_test.cpp.
corpus::Voice userVoice() {
    return corpus::heldOutVoices().at(3);
}

// The takes as a user varies them: a little slower and quicker, lower and higher (the
// enrolment advice of docs/speech.md).
struct Take {
    double rate;
    int pitch;
};
const QList<Take> kTakes = {{1.0, 50}, {0.85, 40}, {1.15, 60}, {0.9, 55}, {1.1, 45}, {1.0, 35}};
// The pause the user leaves between takes, and the room before the first.
constexpr int kPauseMs = 1000;
constexpr int kLeadMs = 1500;
// A quiet room's own noise under everything (enrolment.cpp kQuietSnrDb).
constexpr double kRoomSnrDb = 45.0;
// Said after the 3rd take instead of the word: a sentence, longer than any command.
const QString kSentence =
    QStringLiteral("Would you like some tea or a glass of water with your lunch?");

struct ToolRun {
    int exitCode = -1;
    QString out;
    QString err;
};

ToolRun runTool(const QStringList &args, int timeoutMs = 300000) {
    QProcess p;
    p.start(kTool, args);
    ToolRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = QStringLiteral("timed out");
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

std::vector<std::int16_t> silence(int ms) {
    return std::vector<std::int16_t>(static_cast<std::size_t>(ms) * kSampleRate / 1000, 0);
}

/// The user says \a word once per take (kTakes), with \a kSentence after the third, in a
/// quiet room; returns the recording.
std::optional<std::vector<std::int16_t>> sessionRecording(const QString &word, QString *error) {
    std::vector<std::int16_t> s = silence(kLeadMs);
    auto add = [&](const std::vector<std::int16_t> &clip) {
        s.insert(s.end(), clip.begin(), clip.begin() + corpus::speechEnd(clip));
        const auto pause = silence(kPauseMs);
        s.insert(s.end(), pause.begin(), pause.end());
    };
    for (qsizetype i = 0; i < kTakes.size(); ++i) {
        corpus::Voice v = userVoice();
        v.wpm = static_cast<int>(std::lround(v.wpm * kTakes[i].rate));
        v.pitch = kTakes[i].pitch;
        auto clip = corpus::synthesize(word, v, error);
        if (!clip)
            return std::nullopt;
        add(*clip);
        if (i == 2) {
            auto sentence = corpus::synthesize(kSentence, userVoice(), error);
            if (!sentence)
                return std::nullopt;
            add(*sentence);
        }
    }
    auto room = corpus::repeatableNoise(QStringLiteral("pinknoise"), 30.0, error);
    if (!room)
        return std::nullopt;
    return corpus::mixNoise(s, *room, 0, kRoomSnrDb);
}

/// Milliseconds from the start of \a clip to its first 10 ms frame louder than -40 dBFS, and
/// from its last such frame to its end.
std::pair<double, double> roomAround(const std::vector<std::int16_t> &clip) {
    const std::int64_t end = corpus::speechEnd(clip);
    if (end == 0)
        return {-1, -1};
    const std::vector<std::int16_t> reversed(clip.rbegin(), clip.rend());
    const auto size = static_cast<std::int64_t>(clip.size());
    return {samplesToMs(size - corpus::speechEnd(reversed)), samplesToMs(size - end)};
}

QStringList takeFiles(const QString &folder) {
    return QDir(folder).entryList({QStringLiteral("*.wav")}, QDir::Files, QDir::Name);
}

QByteArray readAll(const QString &path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

int count(const QString &text, const QString &what) {
    return static_cast<int>(text.count(what));
}

/// Qt Multimedia's device list needs an application object; one for the whole program.
void ensureApp() {
    static int argc = 1;
    static char name[] = "record_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QCoreApplication(argc, argv);
}

#define NEED_TOOLS()                                                                               \
    do {                                                                                           \
        QString missing;                                                                           \
        if (!corpus::toolsAvailable(&missing))                                                     \
            GTEST_SKIP() << missing.toStdString() << " is not installed (scripts/setup.sh)";       \
    } while (false)

} // namespace

TEST(SpeechTrainRecord, CutsEveryTakeOfOneRecordingAndReportsTheSentence) {
    NEED_TOOLS();
    QTemporaryDir dir;
    QString error;
    auto rec = sessionRecording(QStringLiteral("next"), &error);
    ASSERT_TRUE(rec) << error.toStdString();
    const QString input = dir.filePath(QStringLiteral("session.wav"));
    ASSERT_TRUE(writeWavFile(input, *rec, &error)) << error.toStdString();
    const QString folder = dir.filePath(QStringLiteral("takes/next"));

    const ToolRun run =
        runTool({QStringLiteral("--record"), QStringLiteral("next=") + folder,
                 QStringLiteral("--takes"), QStringLiteral("6"), QStringLiteral("--input"), input});
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    // What the therapist reads: a prompt per take, every take kept, the sentence refused.
    EXPECT_NE(run.out.indexOf(QStringLiteral("Say \"next\" now — take 1 of 6")), -1)
        << run.out.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("Say \"next\" now — take 4 of 6")), -1);
    EXPECT_EQ(count(run.out, QStringLiteral("kept as take")), 6) << run.out.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("too long")), 1) << run.out.toStdString();
    // The sentence came between take 3 and take 4.
    EXPECT_LT(run.out.indexOf(QStringLiteral("kept as take 3 of 6")),
              run.out.indexOf(QStringLiteral("too long")));
    EXPECT_LT(run.out.indexOf(QStringLiteral("too long")),
              run.out.indexOf(QStringLiteral("kept as take 4 of 6")));

    const QStringList files = takeFiles(folder);
    ASSERT_EQ(files, (QStringList{"01.wav", "02.wav", "03.wav", "04.wav", "05.wav", "06.wav"}))
        << run.out.toStdString();
    for (const QString &f : files) {
        auto clip = readAudioFile(QDir(folder).filePath(f), &error);
        ASSERT_TRUE(clip) << error.toStdString();
        const double ms = samplesToMs(static_cast<std::int64_t>(clip->size()));
        // One word (0.3..0.7 s) with half a second of room on both sides: never the sentence
        // (~3 s), never two words.
        EXPECT_GT(ms, 1000) << f.toStdString();
        EXPECT_LT(ms, 2000) << f.toStdString();
        // The room before the word that enrolment needs (isolation, 300 ms), and after it; the
        // recorder keeps 500 ms, less what the -40 dBFS measure counts as the word's edges.
        const auto [before, after] = roomAround(*clip);
        EXPECT_GE(before, 400) << f.toStdString();
        EXPECT_GE(after, 400) << f.toStdString();
    }

    // A second session into the same folder continues the numbering; the first takes stay.
    const QByteArray first = readAll(QDir(folder).filePath(QStringLiteral("01.wav")));
    const QByteArray sixth = readAll(QDir(folder).filePath(QStringLiteral("06.wav")));
    const ToolRun again =
        runTool({QStringLiteral("--record"), QStringLiteral("next=") + folder,
                 QStringLiteral("--takes"), QStringLiteral("6"), QStringLiteral("--input"), input});
    ASSERT_EQ(again.exitCode, 0) << again.out.toStdString() << again.err.toStdString();
    EXPECT_NE(again.out.indexOf(QStringLiteral("new takes from 07.wav")), -1)
        << again.out.toStdString();
    QStringList twelve;
    for (int i = 1; i <= 12; ++i)
        twelve << QStringLiteral("%1.wav").arg(i, 2, 10, QLatin1Char('0'));
    EXPECT_EQ(takeFiles(folder), twelve) << again.out.toStdString();
    EXPECT_EQ(readAll(QDir(folder).filePath(QStringLiteral("01.wav"))), first);
    EXPECT_EQ(readAll(QDir(folder).filePath(QStringLiteral("06.wav"))), sixth);
    // No temporary file is left behind.
    EXPECT_EQ(QDir(folder).entryList(QDir::Files | QDir::Hidden).size(), 12);
}

TEST(SpeechTrainRecord, RecordsBothKeywordsAndEnrolsInOneGo) {
    NEED_TOOLS();
    QTemporaryDir dir;
    QString error;
    // One long recording: six "next", then six "ok" (each with the sentence after the third).
    auto next = sessionRecording(QStringLiteral("next"), &error);
    auto ok = sessionRecording(QStringLiteral("ok"), &error);
    ASSERT_TRUE(next && ok) << error.toStdString();
    std::vector<std::int16_t> both = *next;
    both.insert(both.end(), ok->begin(), ok->end());
    const QString input = dir.filePath(QStringLiteral("session.wav"));
    ASSERT_TRUE(writeWavFile(input, both, &error)) << error.toStdString();
    // The user's ordinary speech, in the same room: sentences and short replies.
    std::vector<std::int16_t> talk = silence(kLeadMs);
    const QStringList sentences =
        corpus::conversationSentences().mid(0, 4) +
        QStringList{QStringLiteral("Thank you."), QStringLiteral("Not now."),
                    QStringLiteral("Wait."), QStringLiteral("Nick."), QStringLiteral("Hey.")};
    for (const QString &s : sentences) {
        auto clip = corpus::synthesize(s, userVoice(), &error);
        ASSERT_TRUE(clip) << error.toStdString();
        talk.insert(talk.end(), clip->begin(), clip->end());
        const auto pause = silence(700);
        talk.insert(talk.end(), pause.begin(), pause.end());
    }
    auto room = corpus::repeatableNoise(QStringLiteral("pinknoise"), 30.0, &error);
    ASSERT_TRUE(room) << error.toStdString();
    const QString conversation = dir.filePath(QStringLiteral("conversation.wav"));
    ASSERT_TRUE(writeWavFile(conversation, corpus::mixNoise(talk, *room, 7919, kRoomSnrDb), &error))
        << error.toStdString();
    const QString config = dir.filePath(QStringLiteral("quadrobot.xml"));
    {
        QFile f(config);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(R"(<?xml version="1.0"?>
<quadrobot version="1">
    <handlers>
        <handler plugin="PocketSphinx" id="speech"/>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="yesno"><screen id="yesno" type="YesNoSelector"/></screens>
</quadrobot>
)");
    }

    const ToolRun run =
        runTool({QStringLiteral("--record"), QStringLiteral("next=") + dir.filePath("takes/next"),
                 QStringLiteral("--record"), QStringLiteral("ok=") + dir.filePath("takes/ok"),
                 QStringLiteral("--takes"), QStringLiteral("6"), QStringLiteral("--input"), input,
                 QStringLiteral("--enrol"), QStringLiteral("--config"), config,
                 QStringLiteral("--background"), conversation});
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("Say \"ok\" now — take 1 of 6")), -1)
        << run.out.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("kept as take")), 12) << run.out.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("too long")), 2) << run.out.toStdString();
    EXPECT_EQ(takeFiles(dir.filePath("takes/next")).size(), 6);
    EXPECT_EQ(takeFiles(dir.filePath("takes/ok")).size(), 6);
    // Every take the recorder kept is cut as one utterance by enrolment too (the same
    // segmenter): "| next | 6 | 6 |".
    EXPECT_NE(run.out.indexOf(QStringLiteral("| next | 6 | 6 |")), -1) << run.out.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("| ok | 6 | 6 |")), -1) << run.out.toStdString();
    EXPECT_TRUE(QFileInfo::exists(dir.filePath(QStringLiteral("speech-templates.json"))))
        << run.out.toStdString();
    const QString xml = QString::fromUtf8(readAll(config));
    EXPECT_NE(xml.indexOf(QStringLiteral("name=\"method\" value=\"enrolled\"")), -1)
        << xml.toStdString();
    EXPECT_NE(xml.indexOf(QStringLiteral("name=\"maxDistance\"")), -1) << xml.toStdString();
}

TEST(SpeechTrainRecord, WordsSaidWithoutAPauseAreNotKeptAndTheToolSaysWhy) {
    NEED_TOOLS();
    QTemporaryDir dir;
    QString error;
    auto clip = corpus::synthesize(QStringLiteral("next"), userVoice(), &error);
    ASSERT_TRUE(clip) << error.toStdString();
    // The word from its first to its last frame above -40 dBFS: the gaps below are pauses
    // between the words' speech.
    const std::int64_t start = static_cast<std::int64_t>(roomAround(*clip).first) * 16;
    const std::vector<std::int16_t> word(clip->begin() + start,
                                         clip->begin() + corpus::speechEnd(*clip));
    std::vector<std::int16_t> s = silence(kLeadMs);
    auto say = [&](int pauseAfterMs) {
        s.insert(s.end(), word.begin(), word.end());
        const auto pause = silence(pauseAfterMs);
        s.insert(s.end(), pause.begin(), pause.end());
    };
    say(kPauseMs); // take 1
    say(kPauseMs); // take 2
    // "next" 200 ms "next": two utterances, the first followed by speech, the second not
    // after a pause.
    say(200);
    say(kPauseMs);
    // "next" 120 ms "next": one utterance (the pause is shorter than endSilence 150 ms),
    // twice as long as a take.
    say(120);
    say(kPauseMs);
    say(kPauseMs); // take 3
    auto room = corpus::repeatableNoise(QStringLiteral("pinknoise"), 30.0, &error);
    ASSERT_TRUE(room) << error.toStdString();
    const QString input = dir.filePath(QStringLiteral("hurried.wav"));
    ASSERT_TRUE(writeWavFile(input, corpus::mixNoise(s, *room, 0, kRoomSnrDb), &error))
        << error.toStdString();
    const QString folder = dir.filePath(QStringLiteral("takes/next"));
    const ToolRun run =
        runTool({QStringLiteral("--record"), QStringLiteral("next=") + folder,
                 QStringLiteral("--takes"), QStringLiteral("3"), QStringLiteral("--input"), input});
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("kept as take")), 3) << run.out.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("more speech within 0.25 s after it")), 1)
        << run.out.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("not after a pause")), 1) << run.out.toStdString();
    EXPECT_EQ(count(run.out, QStringLiteral("unlike the takes so far")), 1)
        << run.out.toStdString();
    // Take 3 is the last word, said on its own.
    EXPECT_GT(run.out.indexOf(QStringLiteral("kept as take 3 of 3")),
              run.out.indexOf(QStringLiteral("unlike the takes so far")));
    EXPECT_EQ(takeFiles(folder), (QStringList{"01.wav", "02.wav", "03.wav"}));
}

TEST(SpeechTrainRecord, EnrolWithoutTheUsersOtherSpeechIsRefusedBeforeRecording) {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("takes/next"));
    const ToolRun run =
        runTool({QStringLiteral("--record"), QStringLiteral("next=") + folder,
                 QStringLiteral("--input"), dir.filePath("none.wav"), QStringLiteral("--enrol"),
                 QStringLiteral("--config"), dir.filePath("quadrobot.xml")});
    EXPECT_NE(run.exitCode, 0);
    EXPECT_NE(run.err.indexOf(QStringLiteral("--background")), -1) << run.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(folder));
}

TEST(SpeechTrainRecord, WithoutAMicrophoneItSaysSoAndWritesNothing) {
    ensureApp();
    QString why;
    const QString device = MicrophoneAudioSource::findDevice({}, &why);
    if (!device.isEmpty())
        GTEST_SKIP() << "this computer has a microphone (\"" << device.toStdString()
                     << "\"): the no-microphone message cannot be seen here";
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("takes/next"));
    const ToolRun run = runTool({QStringLiteral("--record"), QStringLiteral("next=") + folder});
    EXPECT_NE(run.exitCode, 0) << run.out.toStdString();
    EXPECT_NE(run.err.indexOf(QStringLiteral("no microphone found")), -1) << run.err.toStdString();
    EXPECT_NE(run.err.indexOf(QStringLiteral("--input FILE")), -1) << run.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(folder));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).size(), 0);
}

TEST(SpeechTrainRecord, ListensToTheMicrophoneAndPrompts) {
    ensureApp();
    QString why;
    const QString device = MicrophoneAudioSource::findDevice({}, &why);
    if (device.isEmpty())
        GTEST_SKIP() << "no microphone: " << why.toStdString();
    // Nobody speaks: the tool opens the microphone, prompts, and is still listening after
    // 3 s; it is stopped as a therapist would stop it.
    QTemporaryDir dir;
    QProcess p;
    p.start(kTool, {QStringLiteral("--record"),
                    QStringLiteral("next=") + dir.filePath(QStringLiteral("takes/next"))});
    ASSERT_TRUE(p.waitForStarted());
    EXPECT_FALSE(p.waitForFinished(3000)) << p.readAllStandardError().toStdString();
    p.terminate();
    p.waitForFinished();
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    EXPECT_NE(out.indexOf(QStringLiteral("listening to the microphone")), -1) << out.toStdString();
    EXPECT_NE(out.indexOf(QStringLiteral("Say \"next\" now — take 1 of 10")), -1)
        << out.toStdString();
}

TEST(SpeechTrainRecord, ANewWavFileNeverReplacesAnExistingTake) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("01.wav"));
    QString error;
    const std::vector<std::int16_t> take(kSampleRate / 2, 1000);
    ASSERT_TRUE(writeNewWavFile(path, take, &error)) << error.toStdString();
    auto read = readAudioFile(path, &error);
    ASSERT_TRUE(read) << error.toStdString();
    EXPECT_EQ(*read, take);
    const QByteArray before = readAll(path);
    EXPECT_FALSE(writeNewWavFile(path, std::vector<std::int16_t>(100, -5), &error));
    EXPECT_NE(error.indexOf(QStringLiteral("01.wav")), -1) << error.toStdString();
    EXPECT_EQ(readAll(path), before);
    // An ordinary file that others may read, like arecord's (not a private temporary file).
    EXPECT_TRUE(QFileInfo(path).permissions() & QFileDevice::ReadOther);
    // Nothing else is left in the folder (no temporary file).
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}
