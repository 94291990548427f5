// SPDX-License-Identifier: GPL-3.0-or-later
// Method enrolled: one synthetic user (an espeak-ng voice never used for tuning) enrols with
// its own takes; its keywords at a speed and pitch it never enrolled with fire their commands,
// its conversation fires nothing; bad template files are clear errors and the handler falls
// back to the speaker-independent method; the speech-model tool writes templates and
// maxima that the handler then loads.
#include "speech_test_support.h"

#include "audiofile.h"
#include "enrolment.h"
#include "keywordspotter.h"
#include "pocketsphinxhandler.h"
#include "pocketsphinxparams.h"
#include "spottereval.h"

#include "../../app/core/qt_test_env.h"
#include "../../app/core/spawnedprocess.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <cmath>

using namespace quadrobot;
using namespace quadrobot::speech;
using quadrobot::plugins::PocketSphinxHandler;

namespace {

// A held-out voice (West Midlands English, 185 wpm): never used to tune anything.
corpus::Voice userVoice() { return corpus::heldOutVoices().at(3); }

/// The user's enrolment and test material, synthesised once per test program.
const corpus::EnrolmentMaterial *material(QString *error) {
    static std::optional<corpus::EnrolmentMaterial> m;
    static QString buildError;
    static bool built = false;
    if (!built) {
        built = true;
        QString missing;
        if (!corpus::toolsAvailable(&missing))
            buildError = missing + QStringLiteral(" is not installed (scripts/setup.sh)");
        else
            m = corpus::enrolmentMaterial({QStringLiteral("next"), QStringLiteral("ok")},
                                          userVoice(), QStringLiteral(QUADROBOT_SHARED_DATA_DIR),
                                          {}, &buildError);
    }
    *error = buildError;
    return m ? &*m : nullptr;
}

#define NEED_MATERIAL(m)                                                                           \
    QString materialError;                                                                         \
    const auto *m = material(&materialError);                                                      \
    if (!m)                                                                                        \
        GTEST_SKIP() << "no synthetic speech: " << materialError.toStdString();

KeywordSpotter::Config shippedConfig() {
    QString error;
    auto p = plugins::pocketSphinxParams(speechtest::shippedDefaults(), &error);
    EXPECT_TRUE(p) << error.toStdString();
    return p ? p->spotter : KeywordSpotter::Config{};
}

bool writeText(const QString &path, const QByteArray &text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

/// The commands of a stream, as "phrase@seconds".
std::vector<std::string> firedList(const SpotterRun &run) {
    std::vector<std::string> out;
    for (const auto &f : run.fired)
        out.push_back(QStringLiteral("%1@%2")
                          .arg(f.phrase)
                          .arg(samplesToMs(f.reportedSample) / 1000.0, 0, 'f', 1)
                          .toStdString());
    return out;
}

void expectUserIsHeard(const KeywordSpotter::Config &config, const corpus::EnrolmentMaterial &m) {
    KeywordSpotter s;
    QString error;
    ASSERT_TRUE(s.open(config, &error)) << error.toStdString();
    const auto kwRun = runSpotter(s, m.testKeywords.samples);
    const auto kw = scoreRun(m.testKeywords, kwRun);
    // 2 keywords x 3 unseen takes x (quiet room, pink noise 15 dB, 10 dB).
    ASSERT_EQ(kw.keywords, 18);
    // Measured 16/18 for this voice in session 4, 18/18 in session 5 (docs/speech.md).
    EXPECT_GE(kw.hits, 15) << ::testing::PrintToString(firedList(kwRun));
    EXPECT_EQ(kw.falseCommands, 0) << "a keyword heard as the other one";
    KeywordSpotter b;
    ASSERT_TRUE(b.open(config, &error)) << error.toStdString();
    const auto bgRun = runSpotter(b, m.testBackground.samples);
    EXPECT_TRUE(bgRun.fired.empty())
        << "commands from conversation: " << ::testing::PrintToString(firedList(bgRun));
}

} // namespace

TEST(EnrolledSpotter, UserIsHeardAtAnUnseenSpeedAndPitchAndTheirConversationFiresNothing) {
    NEED_MATERIAL(m);
    QString error;
    auto e = enrol(shippedConfig(), m->enrolKeywords, m->enrolGroups, m->enrolBackground, &error);
    ASSERT_TRUE(e) << error.toStdString();
    EXPECT_EQ(e->templates->byPhrase.value(QStringLiteral("next")).size(), 12u);
    EXPECT_EQ(e->templates->byPhrase.value(QStringLiteral("ok")).size(), 12u);
    expectUserIsHeard(enrolledConfig(shippedConfig(), *e), *m);
}

namespace {
/// \a frames feature frames: a rising then falling contour, the same shape at any length.
Features contour(int frames) {
    Features f;
    for (int i = 0; i < frames; ++i)
        for (int k = 0; k < Features::kDims; ++k)
            f.data.push_back(static_cast<float>(std::sin(3.0 * i / frames + k)));
    return f;
}
} // namespace

// The duration rule of TemplateMatcher: the same shape said up to 25 % slower than the
// slowest take (or faster than the fastest) is the keyword; 30 % longer is other speech.
TEST(TemplateMatcher, AnUtteranceMuchLongerOrShorterThanEveryTakeIsNotTheKeyword) {
    KeywordTemplates t;
    t.byPhrase[QStringLiteral("ok")] = {{QStringLiteral("slow"), contour(50), 0, {}},
                                        {QStringLiteral("fast"), contour(40), 1, {}}};
    auto within = TemplateMatcher::match(t, contour(62)); // 1.24 x the slowest take
    ASSERT_TRUE(within);
    EXPECT_EQ(within->phrase, QStringLiteral("ok"));
    EXPECT_LT(within->distance, 1.0);
    EXPECT_TRUE(TemplateMatcher::match(t, contour(33))); // the fastest take 1.21 x faster
    EXPECT_FALSE(TemplateMatcher::match(t, contour(65))) << "1.3 x the slowest take";
    EXPECT_FALSE(TemplateMatcher::match(t, contour(31))) << "1.29 x faster than the fastest";
}

// The duration rule counts the word without noise peaks at its edges (session 6): the slowest
// "okay" of a user in a television's noise (pink, 10 dB) was cut 1.34 x their slowest take by
// a two-frame noise peak after it, and refused.
TEST(TemplateMatcher, ANoisePeakNextToAWordDoesNotMakeItTooLongForTheKeyword) {
    KeywordTemplates t;
    t.byPhrase[QStringLiteral("ok")] = {{QStringLiteral("slow"), contour(50), 0, {}},
                                        {QStringLiteral("fast"), contour(40), 1, {}}};
    Features heard = contour(66); // 1.32 x the slowest take, with the noise peak
    EXPECT_FALSE(TemplateMatcher::match(t, heard));
    heard.coreFrames = 58; // 1.16 x without it
    const auto m = TemplateMatcher::match(t, heard);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->phrase, QStringLiteral("ok"));
}

// What the extractor measures as that length: in a loud room a two-frame noise burst 60 ms
// after the word is cut off; in a quiet room nothing changes.
TEST(MfccExtractor, InALoudRoomANoiseBurstAfterTheWordIsNotPartOfItsLength) {
    QString error;
    auto pink = corpus::repeatableNoise(QStringLiteral("pinknoise"), 1.0, &error);
    if (!pink)
        GTEST_SKIP() << "sox: " << error.toStdString();
    MfccExtractor mfcc;
    ASSERT_TRUE(mfcc.open(&error)) << error.toStdString();
    auto wordWithBurst = [&](double noiseGain) {
        // 300 ms of room, a 400 ms "vowel" (frames 30..69), 60 ms of room, 20 ms burst
        // (frames 76..77), room to 1 s; the segmenter's cut runs to the burst.
        std::vector<std::int16_t> a;
        for (std::size_t i = 0; i < 16000; ++i) {
            const double t = static_cast<double>(i) / kSampleRate;
            double v = noiseGain * (*pink)[i];
            if (i >= 4800 && i < 11200)
                v += 6000 * std::sin(2 * M_PI * 500.0 * t);
            if (i >= 12160 && i < 12480)
                v += 3 * noiseGain * (*pink)[i];
            a.push_back(static_cast<std::int16_t>(std::lround(v)));
        }
        return mfcc.compute(a.data(), a.size(), 30, 77);
    };
    const Features loud = wordWithBurst(0.5);
    EXPECT_GE(loud.frames(), 46) << "the features keep the segmenter's cut";
    EXPECT_NEAR(loud.lengthForDuration(), 40, 2) << "the burst is not the word";
    const Features quiet = wordWithBurst(0.003);
    EXPECT_EQ(quiet.lengthForDuration(), quiet.frames());
}

// "Okay then." said as one phrase is a reply, not the command (issue 6: no command for
// speech that is not a keyword); "ok" alone is the command. The voice is the one of the fresh
// set (docs/speech.md, session 5) whose "Okay then." fired "ok" at distance 3.59 under its
// maximum 4.20 before the duration rule (an utterance more than 25 % longer than the user's
// slowest take of a keyword is not that keyword). Words at the voice's habit (neither an
// enrolment nor a bench take: pitch 45), in the quiet room, 1.5 s apart.
namespace {
/// \a voice enrolled once per test program with the benchmark's enrolment material (nullptr:
/// no espeak-ng); *material: its enrolment and test material (test conversation \a text).
const Enrolment *enrolledUser(const corpus::Voice &voice, corpus::TestText text, QString *error,
                              const corpus::EnrolmentMaterial **material = nullptr) {
    struct User {
        std::optional<Enrolment> enrolment;
        std::optional<corpus::EnrolmentMaterial> material;
        QString error;
    };
    static std::map<QString, User> users;
    const auto [it, first] = users.try_emplace(voice.name);
    User &u = it->second;
    if (first) {
        QString missing;
        if (!corpus::toolsAvailable(&missing)) {
            u.error = missing + QStringLiteral(" is not installed");
        } else if ((u.material = corpus::enrolmentMaterial(
                        {QStringLiteral("next"), QStringLiteral("ok")}, voice,
                        QStringLiteral(QUADROBOT_SHARED_DATA_DIR), {}, &u.error, text))) {
            u.enrolment = enrol(shippedConfig(), u.material->enrolKeywords,
                                u.material->enrolGroups, u.material->enrolBackground, &u.error);
        }
    }
    *error = u.error;
    if (material)
        *material = u.material ? &*u.material : nullptr;
    return u.enrolment ? &*u.enrolment : nullptr;
}

/// The fresh set's en-029+klatt2 user.
const Enrolment *freshUser(QString *error,
                           const corpus::EnrolmentMaterial **material = nullptr) {
    return enrolledUser(corpus::freshVoices().at(1), corpus::TestText::Fresh, error, material);
}

/// \a clip without espeak-ng's silence before and after the speech (frames under -40 dBFS).
std::vector<std::int16_t> speechOnly(const std::vector<std::int16_t> &clip) {
    const auto end = static_cast<std::size_t>(corpus::speechEnd(clip));
    std::vector<std::int16_t> reversed(clip.rbegin(), clip.rend());
    const auto start = clip.size() - static_cast<std::size_t>(corpus::speechEnd(reversed));
    return start < end ? std::vector<std::int16_t>(clip.begin() + static_cast<std::ptrdiff_t>(start),
                                                   clip.begin() + static_cast<std::ptrdiff_t>(end))
                       : clip;
}

/// The commands \a config gives for \a words after 1.5 s of room, followed by 1.5 s of room;
/// the room is pink noise \a snrDb under the words (45: the benchmark's quiet room), from
/// \a noiseOffset on in the repeatable noise.
std::vector<std::string> commandsFor(const KeywordSpotter::Config &config,
                                     const std::vector<std::int16_t> &words, double snrDb = 45.0,
                                     std::size_t noiseOffset = 0) {
    QString error;
    auto room = corpus::repeatableNoise(QStringLiteral("pinknoise"), 30.0, &error);
    EXPECT_TRUE(room) << error.toStdString();
    if (!room)
        return {};
    std::vector<std::int16_t> audio(kSampleRate * 3 / 2, 0);
    audio.insert(audio.end(), words.begin(), words.end());
    audio.insert(audio.end(), kSampleRate * 3 / 2, 0);
    audio = corpus::mixNoise(audio, *room, noiseOffset, snrDb);
    KeywordSpotter s;
    EXPECT_TRUE(s.open(config, &error)) << error.toStdString();
    std::vector<std::string> commands;
    for (const auto &f : runSpotter(s, audio).fired)
        commands.push_back(f.phrase.toStdString());
    return commands;
}

// The fresh voice whose "Okay then." had fired "ok", at pitch 45: neither an enrolment nor a
// bench take.
corpus::Voice freshVoiceAtUnseenPitch() {
    corpus::Voice voice = corpus::freshVoices().at(1);
    voice.pitch = 45;
    return voice;
}
} // namespace

// "Okay then." said as one phrase is a reply, not the command (issue 6: no command for
// speech that is not a keyword); "ok" alone is the command. The voice is the one of the fresh
// set (docs/speech.md, session 5) whose "Okay then." fired "ok" at distance 3.59 under its
// maximum 4.20 before the duration rule (an utterance more than 25 % longer than the user's
// slowest take of a keyword is not that keyword). Words at the voice's habit with pitch 45
// (neither an enrolment nor a bench take).
TEST(EnrolledSpotter, TheReplyOkayThenGivesNoSelectButOkAloneDoes) {
    QString error;
    const Enrolment *e = freshUser(&error);
    if (!e)
        GTEST_SKIP() << error.toStdString();
    const corpus::Voice voice = freshVoiceAtUnseenPitch();
    const auto config = enrolledConfig(shippedConfig(), *e);
    ASSERT_TRUE(config.keywords.find(QStringLiteral("ok")));
    EXPECT_EQ(config.keywords.find(QStringLiteral("ok"))->command, CommandType::SelectCurrent);
    auto ok = corpus::synthesize(QStringLiteral("ok"), voice, &error);
    auto okayThen = corpus::synthesize(QStringLiteral("Okay then."), voice, &error);
    ASSERT_TRUE(ok && okayThen) << error.toStdString();
    EXPECT_EQ(commandsFor(config, *ok), std::vector<std::string>{"ok"})
        << "the keyword alone must select";
    EXPECT_TRUE(commandsFor(config, *okayThen).empty())
        << "the reply \"Okay then.\" must not select";
}

// "Yes, okay." said to the caregiver gives no command (session 6): the comma pause before
// "okay" (espeak-ng: 120..240 ms) is shorter than the shipped isolation of 300 ms. The voice
// is the one of the third fresh set whose "Yes, okay." (in pink noise at 15 dB) selected with
// the isolation of sessions 3..5, 250 ms, checked here too; "ok" after a real pause selects.
TEST(EnrolledSpotter, YesOkaySaidToTheCaregiverGivesNoCommand) {
    QString error;
    const corpus::Voice voice = corpus::fresh3Voices().at(5);
    const Enrolment *e = enrolledUser(voice, corpus::TestText::Fresh3, &error);
    if (!e)
        GTEST_SKIP() << error.toStdString();
    const auto shipped = enrolledConfig(shippedConfig(), *e);
    ASSERT_EQ(shipped.isolationMs, 300);
    auto yesOkay = corpus::synthesize(QStringLiteral("Yes, okay."), voice, &error);
    auto ok = corpus::synthesize(QStringLiteral("ok"), voice, &error);
    ASSERT_TRUE(yesOkay && ok) << error.toStdString();
    // A television 15 dB under the words, 1.5 s of it before and after.
    auto inTvNoise = [](const KeywordSpotter::Config &config,
                        const std::vector<std::int16_t> &words) {
        return commandsFor(config, words, 15.0, 7919);
    };
    EXPECT_TRUE(inTvNoise(shipped, *yesOkay).empty()) << "\"Yes, okay.\" must not select";
    EXPECT_EQ(inTvNoise(shipped, *ok), std::vector<std::string>{"ok"});
    auto sessionFive = shipped;
    sessionFive.isolationMs = 250;
    EXPECT_EQ(inTvNoise(sessionFive, *yesOkay), std::vector<std::string>{"ok"})
        << "with 250 ms the comma pause counted as a pause before a command";
}

// A keyword that begins a phrase after a short pause ("ok ... water", 180 ms apart: longer
// than endSilence, so "ok" is an utterance of its own) gives no command with the shipped
// quietAfter (250 ms of silence after the word, as before it); with quietAfter off it fired.
// The fresh set's "let it | cool down" was such a case (heard as "next").
TEST(EnrolledSpotter, AKeywordFollowedByMoreSpeechWithinAQuarterSecondGivesNoCommand) {
    QString error;
    const Enrolment *e = freshUser(&error);
    if (!e)
        GTEST_SKIP() << error.toStdString();
    const corpus::Voice voice = freshVoiceAtUnseenPitch();
    auto ok = corpus::synthesize(QStringLiteral("ok"), voice, &error);
    auto water = corpus::synthesize(QStringLiteral("water"), voice, &error);
    ASSERT_TRUE(ok && water) << error.toStdString();
    std::vector<std::int16_t> phrase = speechOnly(*ok);
    phrase.insert(phrase.end(), kSampleRate * 180 / 1000, 0);
    const auto w = speechOnly(*water);
    phrase.insert(phrase.end(), w.begin(), w.end());
    auto shipped = enrolledConfig(shippedConfig(), *e);
    ASSERT_EQ(shipped.quietAfterMs, 250);
    EXPECT_TRUE(commandsFor(shipped, phrase).empty()) << "\"ok\" began a phrase";
    auto immediate = shipped;
    immediate.quietAfterMs = 0;
    EXPECT_EQ(commandsFor(immediate, phrase), std::vector<std::string>{"ok"})
        << "without the pause after it, the same \"ok\" fires (the test would prove nothing)";
    // Followed by silence, the same trimmed "ok" selects with the shipped setting.
    EXPECT_EQ(commandsFor(shipped, speechOnly(*ok)), std::vector<std::string>{"ok"});
}

// The plugin's metadata (what Settings shows the therapist) and the spotter agree on the
// pauses that decide what is a command.
TEST(PocketSphinxParams, TheMetadataDefaultsAreTheSpottersOwn) {
    QFile f(QStringLiteral(QUADROBOT_SOURCE_DIR "/plugins/pocketsphinx/pocketsphinx.json"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QMap<QString, int> defaults;
    for (const auto &v : QJsonDocument::fromJson(f.readAll())
                             .object()
                             .value(QStringLiteral("parameters"))
                             .toArray())
        defaults.insert(v.toObject().value(QStringLiteral("name")).toString(),
                        v.toObject().value(QStringLiteral("default")).toInt(-1));
    QString error;
    const auto parsed = plugins::pocketSphinxParams(
        {{QStringLiteral("keywords"), QStringLiteral("next=moveForward, ok=selectCurrent")}},
        &error);
    ASSERT_TRUE(parsed) << error.toStdString();
    const KeywordSpotter::Config spotter;
    EXPECT_EQ(defaults.value(QStringLiteral("isolation")), spotter.isolationMs);
    EXPECT_EQ(parsed->spotter.isolationMs, spotter.isolationMs);
    EXPECT_EQ(defaults.value(QStringLiteral("quietAfter")), parsed->spotter.quietAfterMs);
    EXPECT_EQ(defaults.value(QStringLiteral("endSilence")), parsed->spotter.endSilenceMs);
}

// Noise matching (session 6): the fresh set's en-029+klatt2 user says "next" and "ok" in a
// quiet room and with a television on (pink noise at 15 and 10 dB SNR), at its habit and at
// a speed and pitch it never enrolled with. With each take also heard through the noise of the
// word it is compared with, it is heard more often (measured: 17 of 18 against 15 of 18 with
// the takes compared as recorded) and still gives no wrong command.
TEST(EnrolledSpotter, InALoudRoomTheTakesHeardThroughItsNoiseHearMoreKeywords) {
    QString error;
    const corpus::EnrolmentMaterial *m = nullptr;
    const Enrolment *e = freshUser(&error, &m);
    if (!e || !m)
        GTEST_SKIP() << error.toStdString();
    const auto matched = enrolledConfig(shippedConfig(), *e);
    auto asRecorded = matched;
    auto stripped = std::make_shared<KeywordTemplates>(*e->templates);
    for (auto &list : stripped->byPhrase)
        for (auto &t : list)
            t.audio = {};
    asRecorded.templates = stripped;
    auto scoreOf = [&](const KeywordSpotter::Config &config) {
        KeywordSpotter s;
        EXPECT_TRUE(s.open(config, &error)) << error.toStdString();
        return scoreRun(m->testKeywords, runSpotter(s, m->testKeywords.samples));
    };
    const SpotterScore withNoise = scoreOf(matched);
    const SpotterScore plain = scoreOf(asRecorded);
    EXPECT_EQ(withNoise.keywords, 18);
    EXPECT_GE(withNoise.hits, plain.hits + 2)
        << "heard through the noise: " << withNoise.hits << ", as recorded: " << plain.hits;
    EXPECT_EQ(withNoise.falseCommands, 0);
}

namespace {
/// 10 log10 of the speech-to-noise ratio of \a a as TemplateMatcher measures it: the mean
/// power of the 10 loudest frames of the word, less the noise, over the noise before it.
double snrDb(const UtteranceAudio &a) {
    auto power = [&](std::size_t from, std::size_t to) {
        double e = 0;
        for (std::size_t i = from; i < to; ++i)
            e += static_cast<double>(a.samples[i]) * a.samples[i];
        return e / static_cast<double>(to - from);
    };
    const double noise = power(0, static_cast<std::size_t>(a.firstFrame - 5) * 160);
    std::vector<double> frames;
    for (int f = a.firstFrame; f <= a.lastFrame; ++f)
        frames.push_back(power(static_cast<std::size_t>(f) * 160,
                               static_cast<std::size_t>(f + 1) * 160));
    std::sort(frames.rbegin(), frames.rend());
    double loud = 0;
    for (int i = 0; i < 10; ++i)
        loud += frames[static_cast<std::size_t>(i)] / 10;
    return 10 * std::log10((loud - noise) / noise);
}

/// 200 ms of \a noise, then a 400 ms 500 Hz "vowel" of amplitude \a level over the noise,
/// then 225 ms of noise (the segmenter's cut: frames 20..59).
UtteranceAudio toneWord(const std::vector<std::int16_t> &noise, double noiseGain, double level) {
    UtteranceAudio a;
    a.firstFrame = 20;
    a.lastFrame = 59;
    for (std::size_t i = 0; i < 10000; ++i) {
        const double t = static_cast<double>(i) / kSampleRate;
        const double vowel = i >= 3200 && i < 9600 ? level * std::sin(2 * M_PI * 500.0 * t) : 0;
        a.samples.push_back(static_cast<std::int16_t>(std::lround(noiseGain * noise[i] + vowel)));
    }
    return a;
}
} // namespace

// The noise added to a take is the utterance's own (from the pause before it), as much as
// makes the take's speech stand as far above its noise as the utterance's does; a take
// already recorded in as much noise, or an utterance with no pause before it, adds nothing.
TEST(TemplateMatcher, ATakeHeardThroughAnUtterancesNoiseStandsAsFarAboveItAsTheUtterance) {
    QString error;
    auto white = corpus::repeatableNoise(QStringLiteral("whitenoise"), 1.0, &error);
    auto pink = corpus::repeatableNoise(QStringLiteral("pinknoise"), 1.0, &error);
    if (!white || !pink)
        GTEST_SKIP() << "sox: " << error.toStdString();
    const UtteranceAudio take = toneWord(*white, 0.01, 8000);  // a quiet room
    const UtteranceAudio loudRoom = toneWord(*pink, 0.5, 6000); // a television
    ASSERT_GT(snrDb(take), 30.0);
    ASSERT_LT(snrDb(loudRoom), 20.0);
    const UtteranceAudio heard = TemplateMatcher::throughNoiseOf(take, loudRoom);
    ASSERT_FALSE(heard.empty());
    EXPECT_NEAR(snrDb(heard), snrDb(loudRoom), 1.0); // from over 30 dB to the room's ~8
    EXPECT_EQ(heard.samples.size(), take.samples.size());
    EXPECT_EQ(heard.firstFrame, take.firstFrame);
    EXPECT_EQ(heard.lastFrame, take.lastFrame);

    EXPECT_TRUE(TemplateMatcher::throughNoiseOf(loudRoom, take).empty())
        << "a take recorded in more noise than the utterance gets none added";
    UtteranceAudio noPause = loudRoom;
    noPause.firstFrame = 3;
    EXPECT_TRUE(TemplateMatcher::throughNoiseOf(take, noPause).empty())
        << "no pause before the utterance: no estimate of its noise";
}

TEST(EnrolledSpotter, AMissingOrDamagedTemplateFileIsAnErrorNamingIt) {
    QTemporaryDir dir;
    auto config = shippedConfig();
    config.method = KeywordSpotter::Method::Enrolled;
    QString error;
    KeywordSpotter s;

    config.templatesFile = dir.filePath(QStringLiteral("missing.json"));
    EXPECT_FALSE(s.open(config, &error));
    EXPECT_NE(error.indexOf(config.templatesFile), -1) << error.toStdString();

    config.templatesFile = dir.filePath(QStringLiteral("broken.json"));
    ASSERT_TRUE(writeText(config.templatesFile, "{\"format\": \"quadrobot-speech-templates\", "));
    EXPECT_FALSE(s.open(config, &error));
    EXPECT_NE(error.indexOf(config.templatesFile + QStringLiteral(": offset")), -1)
        << error.toStdString();

    config.templatesFile = dir.filePath(QStringLiteral("short-frame.json"));
    ASSERT_TRUE(writeText(config.templatesFile,
                          "{\"format\": \"quadrobot-speech-templates\", \"version\": 1, "
                          "\"featureDims\": 25, \"keywords\": [{\"phrase\": \"next\", "
                          "\"templates\": [{\"frames\": [[1, 2, 3]]}]}]}"));
    EXPECT_FALSE(s.open(config, &error));
    EXPECT_NE(error.indexOf(QStringLiteral("short-frame.json: keywords[0] (\"next\") template 0 "
                                           "frame 0: 3 values, expected 25")),
              -1)
        << error.toStdString();

    // A value that is not a number (hand-edited, or written by something else) is named, not
    // read as 0.
    QStringList values(25, QStringLiteral("0.5"));
    values[7] = QStringLiteral("\"x\"");
    config.templatesFile = dir.filePath(QStringLiteral("text-value.json"));
    ASSERT_TRUE(writeText(config.templatesFile,
                          QStringLiteral("{\"format\": \"quadrobot-speech-templates\", "
                                         "\"version\": 1, \"featureDims\": 25, \"keywords\": "
                                         "[{\"phrase\": \"next\", \"templates\": "
                                         "[{\"frames\": [[%1]]}]}]}")
                              .arg(values.join(QStringLiteral(", ")))
                              .toUtf8()));
    EXPECT_FALSE(s.open(config, &error));
    EXPECT_NE(error.indexOf(QStringLiteral("text-value.json: keywords[0] (\"next\") template 0 "
                                           "frame 0 value 7 is not a number")),
              -1)
        << error.toStdString();
}

TEST(EnrolledSpotter, TemplatesSurviveTheFileAndAKeywordWithoutRecordingsIsRefused) {
    NEED_MATERIAL(m);
    QString error;
    auto e = enrol(shippedConfig(), m->enrolKeywords, m->enrolGroups, m->enrolBackground, &error);
    ASSERT_TRUE(e) << error.toStdString();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("user.json"));
    ASSERT_TRUE(e->templates->save(path, &error)) << error.toStdString();
    auto config = enrolledConfig(shippedConfig(), *e);
    config.templates.reset();
    config.templatesFile = path;
    expectUserIsHeard(config, *m);
    auto loaded = KeywordTemplates::load(path, &error);
    ASSERT_TRUE(loaded) << error.toStdString();
    const auto &first = e->templates->byPhrase.first().front();
    const auto &firstLoaded = loaded->byPhrase.first().front();
    EXPECT_EQ(firstLoaded.audio.samples, first.audio.samples) << "the take's recording is kept";
    EXPECT_EQ(firstLoaded.audio.firstFrame, first.audio.firstFrame);
    EXPECT_EQ(firstLoaded.audio.lastFrame, first.audio.lastFrame);

    // A version-1 file (session 4/5: features only) is still read, and the user still heard.
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        root.insert(QStringLiteral("version"), 1);
        QJsonArray keywords = root.value(QStringLiteral("keywords")).toArray();
        for (auto kw = keywords.begin(); kw != keywords.end(); ++kw) {
            QJsonObject o = kw->toObject();
            QJsonArray list = o.value(QStringLiteral("templates")).toArray();
            for (auto t = list.begin(); t != list.end(); ++t) {
                QJsonObject tpl = t->toObject();
                tpl.remove(QStringLiteral("audio"));
                *t = tpl;
            }
            o.insert(QStringLiteral("templates"), list);
            *kw = o;
        }
        root.insert(QStringLiteral("keywords"), keywords);
        const QString v1 = dir.filePath(QStringLiteral("version1.json"));
        ASSERT_TRUE(writeText(v1, QJsonDocument(root).toJson()));
        auto old = config;
        old.templatesFile = v1;
        expectUserIsHeard(old, *m);
    }
    // A damaged recording is an error naming the file, the keyword and the template.
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject saved = QJsonDocument::fromJson(f.readAll()).object();
    f.close();
    const QByteArray tooLong(4 * 16000 * 2 + 2, '\0');
    const QList<std::pair<QJsonObject, QString>> damaged = {
        {{{QStringLiteral("audio"), QStringLiteral("AAAA")}}, QStringLiteral("(3 bytes) does not hold frames")},
        {{{QStringLiteral("audio"), QStringLiteral("@@@@")}}, QStringLiteral("its audio is not base64")},
        {{{QStringLiteral("audio"), QString::fromLatin1(tooLong.toBase64())}},
         QStringLiteral("its audio is longer than 4 s")},
        {{{QStringLiteral("firstFrame"), -1}}, QStringLiteral("does not hold frames -1..")},
        {{{QStringLiteral("lastFrame"), 100000}}, QStringLiteral("does not hold frames")},
        {{{QStringLiteral("coreFrames"), 0}}, QStringLiteral("coreFrames must be 1..")}};
    for (const auto &[change, message] : damaged) {
        QJsonObject root = saved;
        QJsonArray keywords = root.value(QStringLiteral("keywords")).toArray();
        QJsonObject kw0 = keywords.at(0).toObject();
        QJsonArray list0 = kw0.value(QStringLiteral("templates")).toArray();
        QJsonObject t0 = list0.at(0).toObject();
        for (auto it = change.begin(); it != change.end(); ++it)
            t0.insert(it.key(), it.value());
        list0[0] = t0;
        kw0.insert(QStringLiteral("templates"), list0);
        keywords[0] = kw0;
        root.insert(QStringLiteral("keywords"), keywords);
        const QString bad = dir.filePath(QStringLiteral("bad-audio.json"));
        ASSERT_TRUE(writeText(bad, QJsonDocument(root).toJson()));
        EXPECT_FALSE(KeywordTemplates::load(bad, &error)) << message.toStdString();
        EXPECT_NE(error.indexOf(QStringLiteral("bad-audio.json: keywords[0] (\"next\") "
                                               "template 0: ")),
                  -1)
            << error.toStdString();
        EXPECT_NE(error.indexOf(message), -1) << error.toStdString();
    }

    KeywordTemplates onlyNext = *e->templates;
    onlyNext.byPhrase.remove(QStringLiteral("ok"));
    ASSERT_TRUE(onlyNext.save(path, &error)) << error.toStdString();
    KeywordSpotter s;
    EXPECT_FALSE(s.open(config, &error));
    EXPECT_NE(error.indexOf(QStringLiteral("no enrolment recordings of the keyword \"ok\"")), -1)
        << error.toStdString();
}

TEST(EnrolledHandler, ABadTemplateFileFallsBackToTheSpeakerIndependentMethod) {
    testing_env::ensureApp();
    QString missing;
    if (!corpus::toolsAvailable(&missing))
        GTEST_SKIP() << missing.toStdString() << " is not installed";
    QTemporaryDir dir;
    QString error;
    // "next" by a tuning voice, which the speaker-independent method hears (docs/speech.md).
    corpus::Stream st;
    for (int i = 0; i < 2; ++i) {
        auto clip = corpus::synthesize(QStringLiteral("next"), corpus::standardVoices().at(0),
                                       &error);
        ASSERT_TRUE(clip) << error.toStdString();
        st.append(*clip, QStringLiteral("next"), 1000);
    }
    st.append(std::vector<std::int16_t>(kSampleRate / 2, 0), {}, 0);
    const QString wav = dir.filePath(QStringLiteral("next.wav"));
    ASSERT_TRUE(writeWavFile(wav, st.samples, &error)) << error.toStdString();
    const QString bad = dir.filePath(QStringLiteral("damaged-templates.json"));
    ASSERT_TRUE(writeText(bad, "not json"));

    QVariantMap params = speechtest::shippedDefaults();
    params.insert(QStringLiteral("method"), QStringLiteral("enrolled"));
    params.insert(QStringLiteral("templates"), bad);
    params.insert(QStringLiteral("audioFile"), wav);
    params.insert(QStringLiteral("realtime"), false);
    // The plumbing, not the recognition rate: any "next" the verifier hears will do.
    params.insert(QStringLiteral("confidence"), QStringLiteral("next=-5"));
    auto p = plugins::pocketSphinxParams(params, &error);
    ASSERT_TRUE(p) << error.toStdString();
    PocketSphinxHandler h(*p);
    QSignalSpy health(&h, &IControlHandler::healthChanged);
    QSignalSpy finished(&h, &PocketSphinxHandler::streamFinished);
    QSignalSpy forward(&h, &IControlHandler::moveForward);
    h.start();
    ASSERT_TRUE(testing_env::waitFor([&] { return !finished.isEmpty(); }, 60000));
    ASSERT_FALSE(health.isEmpty());
    const auto last = health.constFirst();
    EXPECT_EQ(last.at(0).value<DeviceHealth>(), DeviceHealth::Connected);
    const QString text = last.at(1).toString();
    EXPECT_NE(text.indexOf(QStringLiteral("speaker-independent")), -1) << text.toStdString();
    EXPECT_NE(text.indexOf(bad), -1) << text.toStdString();
    EXPECT_GE(forward.size(), 1) << "the fallback method still gives commands";
}

TEST(SpeechTrainTool, EnrolWritesTemplatesAndMaximaThatTheHandlerLoads) {
    NEED_MATERIAL(m);
    QTemporaryDir dir;
    QString error;
    // The user's recordings as files, one take per file, as a microphone would record them:
    // 0.5 s of the room before the word, 0.4 s after it.
    for (const QString &kw : {QStringLiteral("next"), QStringLiteral("ok")})
        QDir(dir.path()).mkpath(kw);
    int n = 0;
    for (const auto &mark : m->enrolKeywords.marks) {
        if (mark.phrase.isEmpty())
            continue;
        const auto from = std::max<std::int64_t>(0, mark.begin - kSampleRate / 2);
        const auto to = std::min<std::int64_t>(static_cast<std::int64_t>(m->enrolKeywords.samples.size()),
                                               mark.end + kSampleRate * 4 / 10);
        std::vector<std::int16_t> clip(m->enrolKeywords.samples.begin() + from,
                                       m->enrolKeywords.samples.begin() + to);
        ASSERT_TRUE(writeWavFile(
            dir.filePath(QStringLiteral("%1/take-%2.wav").arg(mark.phrase).arg(++n, 2, 10,
                                                                             QLatin1Char('0'))),
            clip, &error))
            << error.toStdString();
    }
    const QString bg = dir.filePath(QStringLiteral("conversation.wav"));
    ASSERT_TRUE(writeWavFile(bg, m->enrolBackground.samples, &error)) << error.toStdString();
    const QString cfg = dir.filePath(QStringLiteral("user.xml"));
    ASSERT_TRUE(writeText(cfg, "<quadrobot version=\"1\">\n  <!-- the therapist's notes -->\n"
                               "  <handlers><handler plugin=\"PocketSphinx\" id=\"speech\"/>"
                               "</handlers>\n  <fuser plugin=\"NaiveFuser\"/>\n"
                               "  <screens start=\"yesno\"><screen id=\"yesno\" "
                               "type=\"YesNoSelector\"/></screens>\n</quadrobot>\n"));
    // posix_spawn, not QProcess: this program runs under ThreadSanitizer in CI, where Qt
    // 6.4's clone(CLONE_VM) start of a child corrupts TSan's state (docs/reliability.md, row 14).
    testing_env::SpawnedProcess tool(
        QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot-speech-train"),
        {QStringLiteral("--config"), cfg, QStringLiteral("--enrol"), QStringLiteral("--sample"),
         QStringLiteral("next=") + dir.filePath("next"), QStringLiteral("--sample"),
         QStringLiteral("ok=") + dir.filePath("ok"), QStringLiteral("--background"), bg},
        dir.filePath(QStringLiteral("speech-train.out")));
    ASSERT_TRUE(tool.started());
    ASSERT_TRUE(tool.waitForFinished(300000));
    const QString out = tool.output();
    ASSERT_EQ(tool.exitCode(), 0) << out.toStdString();
    const QString templates = dir.filePath(QStringLiteral("speech-templates.json"));
    EXPECT_TRUE(QFileInfo::exists(templates)) << out.toStdString();
    EXPECT_TRUE(QFileInfo::exists(cfg + QStringLiteral(".bak")));

    // The handler's parameters as the app reads them from the written configuration.
    QFile f(cfg);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString xml = QString::fromUtf8(f.readAll());
    EXPECT_NE(xml.indexOf(QStringLiteral("the therapist's notes")), -1) << "comment kept";
    QVariantMap params = speechtest::shippedDefaults();
    static const QRegularExpression kParam(
        QStringLiteral("<param name=\"([^\"]+)\" value=\"([^\"]*)\""));
    for (auto it = kParam.globalMatch(xml); it.hasNext();) {
        const auto match = it.next();
        params.insert(match.captured(1), match.captured(2));
    }
    EXPECT_EQ(params.value(QStringLiteral("method")).toString(), QStringLiteral("enrolled"));
    EXPECT_EQ(params.value(QStringLiteral("templates")).toString(), templates);
    auto p = plugins::pocketSphinxParams(params, &error);
    ASSERT_TRUE(p) << error.toStdString();
    EXPECT_EQ(p->spotter.maxDistance.size(), 2) << xml.toStdString();
    expectUserIsHeard(p->spotter, *m);
}

namespace {

/// The benchmark's protocol (quadrobot-speech-bench --method enrolled): every held-out voice
/// enrols with its own takes and is tested on its other takes and other sentences. Computed
/// once for the two target tests.
struct TargetRun {
    SpotterScore keywords;
    int falseOnConversation = 0;
    double conversationMinutes = 0;
    std::vector<std::string> falseCommands;
    QString error;
};
const TargetRun &targetRun() {
    static std::optional<TargetRun> run;
    if (run)
        return *run;
    run.emplace();
    QString missing;
    if (!corpus::toolsAvailable(&missing)) {
        run->error = missing + QStringLiteral(" is not installed");
        return *run;
    }
    const QStringList phrases{QStringLiteral("next"), QStringLiteral("ok")};
    for (const auto &v : corpus::heldOutVoices()) {
        QString error;
        auto m = corpus::enrolmentMaterial(phrases, v, QStringLiteral(QUADROBOT_SHARED_DATA_DIR),
                                           {}, &error);
        auto e = m ? enrol(shippedConfig(), m->enrolKeywords, m->enrolGroups, m->enrolBackground,
                           &error)
                   : std::nullopt;
        KeywordSpotter a;
        KeywordSpotter b;
        if (!e || !a.open(enrolledConfig(shippedConfig(), *e), &error) ||
            !b.open(enrolledConfig(shippedConfig(), *e), &error)) {
            run->error = error;
            return *run;
        }
        const auto kw = scoreRun(m->testKeywords, runSpotter(a, m->testKeywords.samples));
        run->keywords.keywords += kw.keywords;
        run->keywords.hits += kw.hits;
        run->keywords.falseCommands += kw.falseCommands;
        for (const auto &f : runSpotter(b, m->testBackground.samples).fired)
            run->falseCommands.push_back(
                QStringLiteral("%1: \"%2\" at %3 s")
                    .arg(v.name, f.phrase)
                    .arg(samplesToMs(f.reportedSample) / 1000.0, 0, 'f', 1)
                    .toStdString());
        run->conversationMinutes += m->testBackground.minutes();
    }
    return *run;
}

} // namespace

// The issue's targets, for the enrolled method on the held-out voices (measured 106/108 =
// 98.1 %, 0 false commands in 15.05 min in session 4; 105/108 = 97.2 %, 0 in 16.85 min in
// session 5, with the duration rule and noise after each clip: docs/speech.md).
TEST(EnrolledTargets, HearsAtLeast95PercentOfKeywordsAcrossVoicesSpeedsAndNoise) {
    const TargetRun &r = targetRun();
    if (!r.error.isEmpty())
        GTEST_SKIP() << r.error.toStdString();
    EXPECT_EQ(r.keywords.keywords, 108); // 6 voices x 2 keywords x 3 takes x 3 noise levels
    EXPECT_GE(r.keywords.hitRate(), 0.95) << r.keywords.hits << "/" << r.keywords.keywords;
    EXPECT_EQ(r.keywords.falseCommands, 0) << "a keyword heard as the other one";
}

TEST(EnrolledTargets, NoCommandFromConversationShortRepliesOrRealRecordings) {
    const TargetRun &r = targetRun();
    if (!r.error.isEmpty())
        GTEST_SKIP() << r.error.toStdString();
    EXPECT_GT(r.conversationMinutes, 12.0);
    EXPECT_TRUE(r.falseCommands.empty()) << ::testing::PrintToString(r.falseCommands);
}
