// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 22: enrolment tells the therapist which takes do not sound like the others. A real
// development person's takes (shared/data/speech/real, Speech Commands v0.02) are written as
// the therapist's take folders and enrolled by the real speech-model tool
// (quadrobot-speech-train --enrol --dry-run): consistent takes are not named; a take of
// another word put among a keyword's takes is named by its file, with "record it again", and
// the keyword is said to need another take. The rule was chosen on the development people with
// quadrobot-speech-bench --check-takes (docs/speech.md, session 9).
#include "audiofile.h"
#include "realvoices.h"

#include "../../app/core/spawnedprocess.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot::speech;

namespace {

const QString kTool = QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot-speech-train");
const QString kRealDir = QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/speech/real");
// A development person (docs/speech.md: even first hex digit).
const QString kPerson = QStringLiteral("4c6167ca");
constexpr int kRoomMs = 800;
constexpr int kTakes = 3;

struct ToolRun {
    int exitCode = -1;
    QString out;
    QString err;
};

ToolRun runTool(const QStringList &args) {
    // posix_spawn, not QProcess: pocketsphinx_test runs under ThreadSanitizer in CI, where Qt
    // 6.4's clone(CLONE_VM) start of a child corrupts TSan's state (docs/reliability.md, row 14).
    const QTemporaryDir dir;
    testing_env::SpawnedProcess p(kTool, args, dir.filePath(QStringLiteral("out")),
                                  dir.filePath(QStringLiteral("err")));
    ToolRun r;
    if (!p.started() || !p.waitForFinished(120000)) {
        p.stop();
        r.err = p.started() ? QStringLiteral("timed out") : QStringLiteral("did not start");
        return r;
    }
    r.exitCode = p.exitCode();
    r.out = p.output();
    r.err = p.errorOutput();
    // What the therapist reads: the table and the take check.
    std::printf("%s", qPrintable(r.out.mid(r.out.indexOf(QStringLiteral("| keyword")))));
    return r;
}

class TakeCheck : public testing::Test {
protected:
    void SetUp() override {
        QString error;
        auto c = real::loadCorpus(kRealDir, &error);
        ASSERT_TRUE(c) << error.toStdString();
        corpus = std::move(*c);
        ASSERT_TRUE(dir.isValid());
        config = dir.filePath(QStringLiteral("quadrobot.xml"));
        writeConfig(R"(<handler plugin="PocketSphinx" id="speech">
            <param name="keywords" value="stop=selectCurrent, right=moveForward, left=moveBackward"/>
        </handler>)");
    }

    /// The therapist's configuration: a whole one the app loads, with \a handler in it.
    void writeConfig(const char *handler) {
        QFile f(config);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QByteArray(R"(<?xml version="1.0"?>
<quadrobot version="1">
    <handlers>
        )") + handler + R"(
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="yesno"><screen id="yesno" type="YesNoSelector"/></screens>
</quadrobot>
)");
    }

    /// The person's clip \a c heard in their room, written as \a path.
    void writeTake(const real::Clip &c, const QString &path) {
        QString error;
        const auto *s = audio.samples(c.path, &error);
        ASSERT_TRUE(s) << error.toStdString();
        ASSERT_TRUE(QDir().mkpath(QFileInfo(path).path()));
        ASSERT_TRUE(writeWavFile(path, real::inTheRoom(*s, kRoomMs).samples, &error))
            << error.toStdString();
    }

    /// The first kTakes takes of each keyword in takes/<word>/NN.wav, and the person's other
    /// words (never a keyword) as their ordinary speech.
    QStringList writeEnrolment() {
        QStringList args{QStringLiteral("--config"), config, QStringLiteral("--enrol"),
                         QStringLiteral("--dry-run")};
        for (const QString &w :
             {QStringLiteral("stop"), QStringLiteral("right"), QStringLiteral("left")}) {
            const auto takes = corpus.words.value(kPerson).value(w);
            EXPECT_GE(takes.size(), kTakes) << w.toStdString();
            for (int i = 0; i < kTakes && i < takes.size(); ++i)
                writeTake(takes[i], dir.filePath(QStringLiteral("takes/%1/%2.wav")
                                                     .arg(w)
                                                     .arg(i + 1, 2, 10, QLatin1Char('0'))));
            args << QStringLiteral("--sample")
                 << QStringLiteral("%1=%2").arg(w, dir.filePath(QStringLiteral("takes/") + w));
        }
        const auto others = corpus.otherWords.value(kPerson);
        EXPECT_GE(others.size(), 4);
        for (qsizetype i = 0; i < others.size() && i < 6; ++i)
            writeTake(others[i], dir.filePath(QStringLiteral("talk/%1.wav").arg(i)));
        args << QStringLiteral("--background") << dir.filePath(QStringLiteral("talk"));
        return args;
    }

    real::Corpus corpus;
    real::ClipAudio audio;
    QTemporaryDir dir;
    QString config;
};

} // namespace

TEST_F(TakeCheck, ConsistentTakesAreNotNamed) {
    const ToolRun run = runTool(writeEnrolment());
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_NE(
        run.out.indexOf(QStringLiteral("Every take sounds like the other takes of its keyword.")),
        -1)
        << run.out.toStdString();
    EXPECT_EQ(run.out.indexOf(QStringLiteral("record it again")), -1) << run.out.toStdString();
}

TEST_F(TakeCheck, AWrongWordAmongAKeywordsTakesIsNamedByItsFile) {
    QStringList args = writeEnrolment();
    // The person saying "go" (no keyword of the set) put in the "stop" folder as a 4th take.
    const auto go = corpus.words.value(kPerson).value(QStringLiteral("go"));
    ASSERT_FALSE(go.isEmpty());
    const QString wrong = dir.filePath(QStringLiteral("takes/stop/04.wav"));
    writeTake(go.front(), wrong);
    const ToolRun run = runTool(args);
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("take 4 of \"stop\" (%1)").arg(wrong)), -1)
        << run.out.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("record it again")), -1) << run.out.toStdString();
    // Only the wrong take is named.
    EXPECT_EQ(run.out.count(QStringLiteral("record it again")), 1) << run.out.toStdString();
}

TEST_F(TakeCheck, AnotherKeywordsTakeAmongAKeywordsTakesIsNamedAndMoreTakesAreAskedFor) {
    QStringList args = writeEnrolment();
    // Take 3 of "left" replaced by the person saying "right" (another keyword of the set):
    // "left" has 2 takes that sound alike, fewer than enrolment asks for.
    const auto right = corpus.words.value(kPerson).value(QStringLiteral("right"));
    ASSERT_GT(right.size(), kTakes);
    writeTake(right[kTakes], dir.filePath(QStringLiteral("takes/left/03.wav")));
    const ToolRun run = runTool(args);
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("take 3 of \"left\"")), -1) << run.out.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("sounds more like \"right\" than like \"left\"")), -1)
        << run.out.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("\"left\" needs 1 more take")), -1)
        << run.out.toStdString();
}

TEST_F(TakeCheck, KeywordsWrittenAsElementTextAreTheOnesEnrolled) {
    // <param name="keywords">…</param> is a form the app reads; the tool reads it the same way
    // (it once read only value="…" and fell back to next/ok, refusing the therapist's takes).
    writeConfig(R"(<handler plugin="PocketSphinx">
            <param name="keywords">stop=selectCurrent, right=moveForward, left=moveBackward</param>
        </handler>)");
    QStringList args = writeEnrolment();
    args << QStringLiteral("--handler") << QStringLiteral("PocketSphinx");
    const ToolRun run = runTool(args);
    ASSERT_EQ(run.exitCode, 0) << run.out.toStdString() << run.err.toStdString();
    EXPECT_NE(run.out.indexOf(QStringLiteral("| stop")), -1) << run.out.toStdString();
    EXPECT_NE(
        run.out.indexOf(QStringLiteral("Every take sounds like the other takes of its keyword.")),
        -1)
        << run.out.toStdString();
}

TEST_F(TakeCheck, AConfigurationTheAppWouldRefuseIsNamedBeforeAnyWorkAndLeftAsItWas) {
    QFile f(config);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QByteArray text = f.readAll();
    f.close();
    text.replace("<screens start=\"yesno\">", "<screens start=\"nowhere\">");
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
    f.close();
    QStringList args = writeEnrolment();
    args.removeAll(QStringLiteral("--dry-run"));
    const ToolRun run = runTool(args);
    EXPECT_NE(run.exitCode, 0);
    // file:line:column of what the app would refuse, and no enrolment done on it.
    EXPECT_NE(run.err.indexOf(QStringLiteral("quadrobot.xml:")), -1) << run.err.toStdString();
    EXPECT_EQ(run.out.indexOf(QStringLiteral("| keyword")), -1) << run.out.toStdString();
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), text);
    EXPECT_FALSE(QFile::exists(config + QStringLiteral(".bak")));
}
