// SPDX-License-Identifier: GPL-3.0-or-later
// End to end, speech (issue 6): a synthetic user enrols with quadrobot-speech-train --enrol,
// then the real quadrobot executable, offscreen, hears that user say "next" eleven times and
// "ok" from a WAV file through the PocketSphinx plugin (method enrolled), and the event stream
// shows the thesis 5.2.2 task done: cell 12 of the 4x4 main grid selected, nothing else.
#include "../../app/e2e/apprun.h"

#include "audiofile.h"
#include "enrolment.h"
#include "speechcorpus.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::speech;

namespace {

const QString kLists = QStringLiteral(QUADROBOT_SOURCE_DIR "/config/lists/main.xml");

// The user: a held-out voice (West Midlands English, 185 wpm), as in enrolled_test.cpp.
corpus::Voice userVoice() { return corpus::heldOutVoices().at(3); }

// The task is spoken at the voice's own rate with pitch 47: neither an enrolment take
// (0.85/1.15 x rate, pitch 40/60) nor a benchmark test take (pitch 50, 65, 35).
constexpr int kTaskPitch = 47;
// Pause after each word: the user waits for the highlight to move (the bench's thesis task:
// ~155 ms to the command plus 500 ms reaction, rounded up).
constexpr int kPauseMs = 1000;
// The room before the first word: the app is up and the user is silent.
constexpr int kLeadMs = 2000;
// A quiet room's own noise under everything (enrolment.cpp kQuietSnrDb: a microphone never
// delivers digital silence, and the segmenter's noise floor needs it).
constexpr double kRoomSnrDb = 45.0;

std::vector<std::int16_t> silence(int ms) {
    return std::vector<std::int16_t>(static_cast<std::size_t>(ms) * kSampleRate / 1000, 0);
}

bool writeText(const QString &path, const QString &text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    f.write(text.toUtf8());
    return true;
}

/// The app's configuration: PocketSphinx as the only input, the main 4x4 list. The speech
/// tool adds method, templates and maxDistance to the handler.
QString appConfig(const QString &wav) {
    return QStringLiteral(R"(<?xml version="1.0"?>
<quadrobot version="1">
    <handlers>
        <handler plugin="PocketSphinx" id="speech">
            <param name="audioFile" value="%1"/>
            <param name="realtime" value="true"/>
        </handler>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="main">
        <screen id="main" type="ItemSelector" list="%2"/>
        <screen id="confirm" type="YesNoSelector" questions="Is that what you want?" next="main"/>
        <screen id="yesno" type="YesNoSelector"/>
    </screens>
</quadrobot>
)")
        .arg(wav, kLists);
}

} // namespace

TEST(SpeechEndToEnd, EnrolledUserSaysNextElevenTimesAndOkAndTheAppSelectsCellTwelve) {
    QString missing;
    if (!corpus::toolsAvailable(&missing))
        GTEST_SKIP() << missing.toStdString() << " is not installed (scripts/setup.sh)";
    QTemporaryDir dir;
    QString error;
    const QStringList phrases{QStringLiteral("next"), QStringLiteral("ok")};
    auto m = corpus::enrolmentMaterial(phrases, userVoice(),
                                       QStringLiteral(QUADROBOT_SHARED_DATA_DIR), {}, &error);
    ASSERT_TRUE(m) << error.toStdString();

    // 1. The user's enrolment recordings as files, one take each (0.5 s of room before the
    // word, 0.4 s after), and their ordinary speech.
    for (const QString &kw : phrases)
        ASSERT_TRUE(QDir(dir.path()).mkpath(kw));
    int n = 0;
    for (const auto &mark : m->enrolKeywords.marks) {
        if (mark.phrase.isEmpty())
            continue;
        const auto from = std::max<std::int64_t>(0, mark.begin - kSampleRate / 2);
        const auto to = std::min<std::int64_t>(
            static_cast<std::int64_t>(m->enrolKeywords.samples.size()),
            mark.end + kSampleRate * 4 / 10);
        const std::vector<std::int16_t> clip(m->enrolKeywords.samples.begin() + from,
                                             m->enrolKeywords.samples.begin() + to);
        ASSERT_TRUE(writeWavFile(dir.filePath(QStringLiteral("%1/take-%2.wav")
                                                  .arg(mark.phrase)
                                                  .arg(++n, 2, 10, QLatin1Char('0'))),
                                 clip, &error))
            << error.toStdString();
    }
    const QString conversation = dir.filePath(QStringLiteral("conversation.wav"));
    ASSERT_TRUE(writeWavFile(conversation, m->enrolBackground.samples, &error))
        << error.toStdString();

    // 2. The task as the user says it, at a rate and pitch never enrolled.
    corpus::Voice taskVoice = userVoice();
    taskVoice.pitch = kTaskPitch;
    auto next = corpus::synthesize(QStringLiteral("next"), taskVoice, &error);
    auto ok = corpus::synthesize(QStringLiteral("ok"), taskVoice, &error);
    ASSERT_TRUE(next && ok) << error.toStdString();
    std::vector<std::int16_t> task = silence(kLeadMs);
    for (int i = 0; i < 12; ++i) {
        const auto &word = i < 11 ? *next : *ok;
        task.insert(task.end(), word.begin(), word.begin() + corpus::speechEnd(word));
        const auto pause = silence(kPauseMs);
        task.insert(task.end(), pause.begin(), pause.end());
    }
    auto room = corpus::repeatableNoise(QStringLiteral("pinknoise"), 30.0, &error);
    ASSERT_TRUE(room) << error.toStdString();
    const QString wav = dir.filePath(QStringLiteral("task.wav"));
    ASSERT_TRUE(writeWavFile(wav, corpus::mixNoise(task, *room, 0, kRoomSnrDb), &error))
        << error.toStdString();
    const double taskSeconds = static_cast<double>(task.size()) / kSampleRate;

    // 3. Enrolment by the speech-model tool, into the app's own configuration.
    const QString config = dir.filePath(QStringLiteral("quadrobot.xml"));
    ASSERT_TRUE(writeText(config, appConfig(wav)));
    QProcess tool;
    tool.setProgram(QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot-speech-train"));
    tool.setArguments({QStringLiteral("--config"), config, QStringLiteral("--enrol"),
                       QStringLiteral("--sample"), QStringLiteral("next=") + dir.filePath("next"),
                       QStringLiteral("--sample"), QStringLiteral("ok=") + dir.filePath("ok"),
                       QStringLiteral("--background"), conversation});
    tool.start();
    ASSERT_TRUE(tool.waitForFinished(120000));
    ASSERT_EQ(tool.exitCode(), 0)
        << QString::fromLocal8Bit(tool.readAllStandardOutput() + tool.readAllStandardError())
               .toStdString();
    QFile written(config);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly));
    const QString configText = QString::fromUtf8(written.readAll());
    ASSERT_NE(configText.indexOf(QStringLiteral("\"enrolled\"")), -1) << configText.toStdString();

    // 4. The real app hears the file in real time.
    const e2e::AppRun run = e2e::runApp(dir, configText, taskSeconds + 4.0);
    ASSERT_EQ(run.exitCode, 0) << run.output.toStdString();

    // What the user notices: every word moved the highlight once, "ok" selected cell 12.
    QStringList commands;
    for (const auto &e : e2e::ofType(run.events, "command_received")) {
        EXPECT_EQ(e.value("device").toString(), "speech");
        commands.append(e.value("command").toString());
    }
    QStringList expected(11, QStringLiteral("moveForward"));
    expected.append(QStringLiteral("selectCurrent"));
    EXPECT_EQ(commands, expected) << run.output.toStdString();
    EXPECT_EQ(e2e::ofType(run.events, "command_forwarded").size(), 12);
    const auto selected = e2e::ofType(run.events, "item_selected");
    ASSERT_EQ(selected.size(), 1) << run.output.toStdString();
    EXPECT_EQ(selected[0].value("screen").toString(), "main");
    EXPECT_EQ(selected[0].value("index").toInt(), 11);
    EXPECT_EQ(selected[0].value("item").toString(), "Call nurse");
    // The handler ran the enrolled method (not the speaker-independent fallback).
    EXPECT_EQ(run.output.indexOf(QStringLiteral("speaker-independent")), -1)
        << run.output.toStdString();
}
