// SPDX-License-Identifier: GPL-3.0-or-later
// The command-line tools, run as the user runs them.
#include "ngrammodel.h"

#include "corpus.h"
#include "test_util.h"

#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>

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

TEST_F(Trainer, ShippedModelsAreTheShippedCorporaTrained) {
    // Every shipped topic model must be regenerated when its corpus changes
    // (`cmake --build --preset dev --target texthandler_models`); the Lithuanian one is the
    // training split plus the daily and the patient statements, never the held-out file.
    const std::vector<std::pair<const char *, std::vector<const char *>>> shipped{
        {"config/models/medical.db", {"config/corpora/medical.txt"}},
        {"config/models/everyday.db", {"config/corpora/everyday.txt"}},
        {"config/models/lt/medical.db",
         {"config/corpora/lt/medical.txt", "config/corpora/lt/daily.txt",
          "config/corpora/lt/patient.txt"}}};
    for (const auto &[model, corpora] : shipped) {
        SCOPED_TRACE(model);
        NgramModel fresh(3);
        for (const char *c : corpora) {
            QString error;
            const auto corpus = readCorpus(test::sourcePath(c), &error);
            ASSERT_TRUE(corpus) << error.toStdString();
            for (const auto &s : *corpus)
                fresh.addSentence(s);
        }
        QString error;
        const auto file = NgramModel::load(test::sourcePath(model), &error);
        ASSERT_TRUE(file) << error.toStdString();
        for (int n = 1; n <= 3; ++n) {
            EXPECT_EQ(file->size(n), fresh.size(n));
            fresh.forEach(n, [&](const std::vector<std::string> &g, std::int64_t c) {
                EXPECT_EQ(file->count(g), c);
            });
        }
    }
}

TEST_F(Trainer, TheLithuanianHeldOutStatementsAreInNoTrainingFile) {
    // The held-out split lends no statement to any training file. The judged set lends none to
    // lt/patient.txt, written after it (its statements that were judged statements, or
    // held-out ones, were dropped unseen). judged.txt itself, written after lt/medical.txt and
    // lt/daily.txt, repeats statements of theirs (33 matches) and one UD sentence: measured
    // (session 10), not changed.
    struct Check {
        const char *set;
        std::size_t statements;
        std::vector<const char *> trainingFiles;
    };
    const std::vector<Check> checks{
        {"config/corpora/lt/medical-heldout.txt", 115,
         {"config/corpora/lt/medical.txt", "config/corpora/lt/daily.txt",
          "config/corpora/lt/patient.txt", "config/corpora/lt/ud-alksnis.txt",
          "config/corpora/lt/ud-hse.txt"}},
        {"config/corpora/lt/judged.txt", 139, {"config/corpora/lt/patient.txt"}}};
    for (const Check &check : checks) {
        SCOPED_TRACE(check.set);
        QString error;
        const auto tested = readCorpus(test::sourcePath(check.set), &error);
        ASSERT_TRUE(tested) << error.toStdString();
        EXPECT_EQ(tested->size(), check.statements);
        // The UD treebanks' sentences are only the lexicon's background text, but they are
        // training text too.
        for (const char *c : check.trainingFiles) {
            const auto training = readCorpus(test::sourcePath(c), &error);
            ASSERT_TRUE(training) << error.toStdString();
            for (const auto &s : *tested)
                EXPECT_EQ(std::count(training->begin(), training->end(), s), 0)
                    << c << " has a statement of the test set";
        }
    }
}

TEST_F(Trainer, EvalMeasuresTheHandlerAConfigurationLoads) {
    // The shipped configuration for the Lithuanian interface: its Lithuanian models, weights
    // and lexicon, as the app would load them.
    test::writeFile(path("lt.txt"), "man skauda galvą\nprašau vandens\n");
    ToolRun r = run(QUADROBOT_EVAL_TOOL,
                    {QStringLiteral("--config"), test::sourcePath("config/quadrobot.xml"),
                     QStringLiteral("--language"), QStringLiteral("lt"), QStringLiteral("--corpus"),
                     path("lt.txt")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("language=lt"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("lexicon="))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("words=5"))) << r.out.toStdString();
    EXPECT_TRUE(QRegularExpression(QStringLiteral("p99=[0-9.]+ms")).match(r.out).hasMatch());

    // Another configuration file: its own weights are what is measured.
    QFile shipped(test::sourcePath("config/quadrobot.xml"));
    ASSERT_TRUE(shipped.open(QIODevice::ReadOnly));
    QString xml = QString::fromUtf8(shipped.readAll());
    xml.replace(QStringLiteral("<param name=\"modelDir\" value=\"models\"/>"),
                QStringLiteral("<param name=\"modelDir\" value=\"%1\"/>\n"
                               "        <param name=\"weights\" value=\"topic=1\"/>")
                    .arg(test::sourcePath("config/models")));
    ASSERT_TRUE(QDir().mkpath(path("cfg")));
    for (const char *sub : {"lists", "layouts", "sounds"}) {
        QDir from(test::sourcePath("config/") + QLatin1String(sub));
        QDir().mkpath(path("cfg/") + QLatin1String(sub));
        for (const QString &f : from.entryList(QDir::Files))
            QFile::copy(from.filePath(f), path("cfg/") + QLatin1String(sub) + QLatin1Char('/') + f);
    }
    test::writeFile(path("cfg/quadrobot.xml"), xml.toUtf8());
    r = run(QUADROBOT_EVAL_TOOL,
            {QStringLiteral("--config"), path("cfg/quadrobot.xml"), QStringLiteral("--language"),
             QStringLiteral("lt"), QStringLiteral("--corpus"), path("lt.txt")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("sources=\"topic=1\""))) << r.out.toStdString();

    // A configuration file that cannot be read is refused with the reason.
    test::writeFile(path("broken.xml"), "<quadrobot version=\"1\"><screens>");
    r = run(QUADROBOT_EVAL_TOOL, {QStringLiteral("--config"), path("broken.xml"),
                                  QStringLiteral("--corpus"), path("lt.txt")});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("broken.xml"))) << r.err.toStdString();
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
