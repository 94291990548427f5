// SPDX-License-Identifier: GPL-3.0-or-later
// The command-line tools, run as the user runs them.
#include "ngrammodel.h"

#include "corpus.h"
#include "test_util.h"

#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot::textpred;
using test::words;

namespace {

struct ToolRun {
    int code = -1;
    QString out;
    QString err;
};

ToolRun run(const char *tool, const QStringList &args) {
    QProcess p;
    p.start(QString::fromLatin1(tool), args);
    p.waitForFinished(120000);
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

class Trainer : public ::testing::Test {
protected:
    QString path(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    QTemporaryDir m_dir;
};

} // namespace

TEST_F(Trainer, SpecializedRoundTrip) {
    test::writeFile(path("c.txt"), "sudden weakness in limbs\nWeakness in legs\nskauda galvą\n");
    const ToolRun r =
        run(QUADROBOT_TRAIN_TOOL,
            {QStringLiteral("--corpus"), path("c.txt"), QStringLiteral("--cardinality"),
             QStringLiteral("3"), QStringLiteral("--out"), path("m.db")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("specialized")));
    QString error;
    const auto m = NgramModel::load(path("m.db"), &error);
    ASSERT_TRUE(m) << error.toStdString();
    EXPECT_EQ(m->count(words({"weakness", "in"})), 2);
    EXPECT_EQ(m->count(words({"weakness", "in", "limbs"})), 1);
    EXPECT_EQ(m->count(words({"galvą"})), 1);
    EXPECT_EQ(m->count(words({"limbs", "weakness"})), 0); // no n-gram across lines
}

TEST_F(Trainer, AdaptedAddsTheBaseCounts) {
    test::writeFile(path("base.txt"), "weakness in arms\n");
    test::writeFile(path("c.txt"), "weakness in legs\n");
    const QStringList common{QStringLiteral("--cardinality"), QStringLiteral("2")};
    ASSERT_EQ(run(QUADROBOT_TRAIN_TOOL, QStringList{QStringLiteral("--corpus"), path("base.txt"),
                                                    QStringLiteral("--out"), path("base.db")} +
                                            common)
                  .code,
              0);
    const ToolRun r =
        run(QUADROBOT_TRAIN_TOOL,
            QStringList{QStringLiteral("--corpus"), path("c.txt"), QStringLiteral("--out"),
                        path("adapted.db"), QStringLiteral("--base"), path("base.db")} +
                common);
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("adapted")));
    QString error;
    const auto adapted = NgramModel::load(path("adapted.db"), &error);
    ASSERT_TRUE(adapted);
    EXPECT_EQ(adapted->count(words({"weakness", "in"})), 2);
    EXPECT_EQ(adapted->count(words({"arms"})), 1);
    EXPECT_EQ(adapted->count(words({"legs"})), 1);
}

TEST_F(Trainer, RefusesEmptyAndBinaryCorpora) {
    test::writeFile(path("empty.txt"), "");
    test::writeFile(path("bin.dat"), QByteArray("\x7f"
                                                "ELF\0\0\0\x02",
                                                8));
    for (const char *bad : {"empty.txt", "bin.dat"}) {
        const ToolRun r = run(QUADROBOT_TRAIN_TOOL, {QStringLiteral("--corpus"), path(bad),
                                                     QStringLiteral("--out"), path("x.db")});
        EXPECT_EQ(r.code, 1) << bad;
        EXPECT_TRUE(r.err.contains(QStringLiteral("refusing"))) << r.err.toStdString();
        EXPECT_FALSE(QFile::exists(path("x.db")));
    }
}

TEST_F(Trainer, ShippedModelIsTheShippedCorpusTrained) {
    // config/models/medical.db must be regenerated when config/corpora/medical.txt changes.
    QString error;
    const auto corpus = readCorpus(test::sourcePath("config/corpora/medical.txt"), &error);
    ASSERT_TRUE(corpus) << error.toStdString();
    NgramModel fresh(3);
    for (const auto &s : *corpus)
        fresh.addSentence(s);
    const auto shipped = NgramModel::load(test::sourcePath("config/models/medical.db"), &error);
    ASSERT_TRUE(shipped) << error.toStdString();
    for (int n = 1; n <= 3; ++n) {
        EXPECT_EQ(shipped->size(n), fresh.size(n));
        fresh.forEach(n, [&](const std::vector<std::string> &g, std::int64_t c) {
            EXPECT_EQ(shipped->count(g), c);
        });
    }
}

TEST_F(Trainer, EvalPrintsOneTpocLinePerConfiguration) {
    test::writeFile(path("c.txt"), "yes\nyes please\nno\n");
    ASSERT_EQ(run(QUADROBOT_TRAIN_TOOL, {QStringLiteral("--corpus"), path("c.txt"),
                                         QStringLiteral("--out"), path("m.db")})
                  .code,
              0);
    const ToolRun r =
        run(QUADROBOT_EVAL_TOOL,
            {QStringLiteral("--model"), path("m.db"), QStringLiteral("--corpus"), path("c.txt"),
             QStringLiteral("--predictions"), QStringLiteral("2"), QStringLiteral("--cardinality"),
             QStringLiteral("2"), QStringLiteral("--engine"), QStringLiteral("both"),
             QStringLiteral("--word-list"), QString()});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const auto lines = r.out.trimmed().split(QLatin1Char('\n'));
    ASSERT_EQ(lines.size(), 2) << r.out.toStdString();
    // Known answer for our engine: "yes" and "no" are offered before any letter (0%), and
    // after "yes" the only follower "please" too: TPOC 0%.
    EXPECT_TRUE(lines[1].contains(QStringLiteral("engine=quadrobot")));
    EXPECT_TRUE(lines[1].contains(QStringLiteral("TPOC=0.00%"))) << lines[1].toStdString();
    EXPECT_TRUE(QRegularExpression(QStringLiteral("TPOC=[0-9.]+%")).match(lines[0]).hasMatch());
}

TEST_F(Trainer, EvalRefusesABadCorpus) {
    test::writeFile(path("empty.txt"), "\n");
    const ToolRun r = run(QUADROBOT_EVAL_TOOL, {QStringLiteral("--corpus"), path("empty.txt")});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("empty")));
}
