// SPDX-License-Identifier: GPL-3.0-or-later
// Speech output with espeak-ng, rendered to WAV and checked for non-silence and duration.
#include "quadrobot/actions/actionrunner.h"
#include "quadrobot/actions/speaker.h"

#include "../core/qt_test_env.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtEndian>

#include <gtest/gtest.h>

#include <malloc.h>

#include <optional>

using namespace quadrobot::actions;
using testing_env::ensureApp;
using testing_env::waitFor;

namespace {
ActionSettings::Speech voice(const QString &language, int rate = 160) {
    ActionSettings::Speech s;
    s.language = language;
    s.rate = rate;
    return s;
}
} // namespace

TEST(SpeechSynthesizer, EnglishSentenceIsAudibleAndAsLongAsSpeech) {
    QString error;
    const auto pcm = SpeechSynthesizer::render(QStringLiteral("I am thirsty, please bring water."),
                                               voice("en"), &error);
    ASSERT_TRUE(pcm) << error.toStdString();
    EXPECT_EQ(pcm->sampleRate, 22050);
    // Six words at 160 words per minute: about 2.3 s of speech plus pauses.
    EXPECT_GT(pcm->durationS(), 1.2);
    EXPECT_LT(pcm->durationS(), 4.0);
    // Silence is 0; espeak-ng speech at volume 100 is in the thousands.
    EXPECT_GT(pcm->rms(), 500.0);
}

TEST(SpeechSynthesizer, RateAndVolumeChangeTheSound) {
    QString error;
    const auto normal = SpeechSynthesizer::render("Call the nurse", voice("en", 160), &error);
    const auto fast = SpeechSynthesizer::render("Call the nurse", voice("en", 320), &error);
    auto quietVoice = voice("en");
    quietVoice.volume = 30;
    const auto quiet = SpeechSynthesizer::render("Call the nurse", quietVoice, &error);
    ASSERT_TRUE(normal && fast && quiet);
    EXPECT_LT(fast->durationS(), normal->durationS() * 0.75);
    EXPECT_LT(quiet->rms(), normal->rms() * 0.6);
}

TEST(SpeechSynthesizer, SpeaksLithuanian) {
    QString error;
    const auto pcm = SpeechSynthesizer::render(QStringLiteral("Man skauda galvą. Ačiū."),
                                               voice("lt"), &error);
    ASSERT_TRUE(pcm) << error.toStdString();
    EXPECT_GT(pcm->durationS(), 0.8);
    EXPECT_GT(pcm->rms(), 500.0);
}

TEST(SpeechSynthesizer, UnknownVoiceIsAClearError) {
    QString error;
    EXPECT_FALSE(SpeechSynthesizer::render("hello", voice("xx-klingon"), &error));
    EXPECT_EQ(error, "espeak-ng has no voice \"xx-klingon\" (try en, en-us, lt)");
}

TEST(SpeechSynthesizer, SwitchingVoicesAndAFailedVoiceLeaveEachLanguageSpoken) {
    // The synthesizer only loads a voice when it changes (espeak-ng keeps memory of every
    // load): a change, a change back and a refused voice must still speak the asked language.
    QString error;
    const auto en = SpeechSynthesizer::render("Water please", voice("en"), &error);
    const auto lt =
        SpeechSynthesizer::render(QStringLiteral("Vandens, prašau"), voice("lt"), &error);
    EXPECT_FALSE(SpeechSynthesizer::render("hello", voice("xx-klingon"), &error));
    const auto enAgain = SpeechSynthesizer::render("Water please", voice("en"), &error);
    ASSERT_TRUE(en && lt && enAgain) << error.toStdString();
    EXPECT_GT(lt->rms(), 500.0);
    // The same words in the same voice sound the same again (espeak-ng varies the samples
    // slightly from run to run): English after Lithuanian is not spoken with its voice.
    EXPECT_NEAR(enAgain->durationS(), en->durationS(), en->durationS() * 0.05);
    EXPECT_NEAR(enAgain->rms(), en->rms(), en->rms() * 0.1);
}

TEST(SpeechSynthesizer, SpeakingManyItemsDoesNotGrowMemory) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    GTEST_SKIP() << "the sanitizers' allocators do not report mallinfo2; LeakSanitizer covers this";
#else
    QString error;
    for (int i = 0; i < 10; ++i)
        ASSERT_TRUE(SpeechSynthesizer::render("Yes", voice("en"), &error)) << error.toStdString();
    const std::size_t before = mallinfo2().uordblks;
    // 300 spoken items: an hour of a patient answering Yes/No. Before the voice was cached,
    // espeak-ng 1.51 kept ~2.3 KiB per item (~700 KiB here).
    for (int i = 0; i < 300; ++i)
        ASSERT_TRUE(SpeechSynthesizer::render("Yes", voice("en"), &error)) << error.toStdString();
    const std::size_t after = mallinfo2().uordblks;
    EXPECT_LT(after > before ? after - before : 0, 64u * 1024u)
        << "heap in use grew from " << before << " to " << after << " bytes";
#endif
}

TEST(SpeechSynthesizer, WavFileHasHeaderAndSamples) {
    QString error;
    const auto pcm = SpeechSynthesizer::render("Yes", voice("en"), &error);
    ASSERT_TRUE(pcm);
    QTemporaryDir dir;
    const QString path = dir.filePath("yes.wav");
    ASSERT_TRUE(SpeechSynthesizer::writeWav(*pcm, path, &error)) << error.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray data = f.readAll();
    ASSERT_EQ(data.size(), 44 + pcm->samples.size());
    EXPECT_EQ(data.left(4), "RIFF");
    EXPECT_EQ(data.mid(8, 8), "WAVEfmt ");
    EXPECT_EQ(qFromLittleEndian<quint32>(data.constData() + 24), 22050u);
    EXPECT_EQ(qFromLittleEndian<quint16>(data.constData() + 34), 16);
}

TEST(Speaker, FileOutputWritesOneWavPerUtteranceInOrder) {
    ensureApp();
    QTemporaryDir dir;
    ActionSettings s;
    s.speech.output = QStringLiteral("file");
    s.speech.dir = dir.path();
    ActionRunner runner(s);
    QList<ActionResult> results;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { results.append(r); });
    runner.speak(QStringLiteral("Yes"), {QStringLiteral("Yes"), {}, QStringLiteral("yesno")});
    runner.speak(QStringLiteral("I would like to sit up, please"), {});
    ASSERT_TRUE(waitFor([&] { return results.size() == 2; }, 10000));
    EXPECT_EQ(results[0].status, ActionResult::Status::Ok) << results[0].message.toStdString();
    EXPECT_EQ(results[1].status, ActionResult::Status::Ok);
    const QStringList files = QDir(dir.path()).entryList({"speech-*.wav"}, QDir::Files, QDir::Name);
    ASSERT_EQ(files.size(), 2);
    // The longer sentence makes the longer file.
    EXPECT_GT(QFileInfo(dir.filePath(files[1])).size(), 2 * QFileInfo(dir.filePath(files[0])).size());
}

TEST(Speaker, NoAudioDeviceIsReportedNotHidden) {
    ensureApp();
    ActionRunner runner({}); // output="audio"
    std::optional<ActionResult> result;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    runner.speak(QStringLiteral("Hello"), {});
    ASSERT_TRUE(waitFor([&] { return result.has_value(); }, 10000));
    if (result->status == ActionResult::Status::Ok)
        GTEST_SKIP() << "this machine has an audio output; the text was played";
    EXPECT_EQ(result->message, "no audio output device; the text is on the screen");
}
