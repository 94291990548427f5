// SPDX-License-Identifier: GPL-3.0-or-later
#include "ngrammodel.h"

#include "sqlite_util.h"
#include "test_util.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot::textpred;
using test::words;

TEST(NgramModel, CountsTheThesisExample) {
    // Thesis 5.6.2: "constant numbness of legs" gives the bi-grams "constant numbness",
    // "numbness of" and "of legs" (plus our sentence-start bi-gram).
    NgramModel m(3);
    m.addSentence(words({"constant", "numbness", "of", "legs"}));
    EXPECT_EQ(m.size(1), 4u);
    EXPECT_EQ(m.size(2), 4u);
    EXPECT_EQ(m.size(3), 3u);
    EXPECT_EQ(m.count(words({"numbness", "of"})), 1);
    EXPECT_EQ(m.count(words({"<s>", "constant"})), 1);
    EXPECT_EQ(m.count(words({"<s>", "constant", "numbness"})), 1);
    EXPECT_EQ(m.count(words({"<s>"})), 0);
    EXPECT_EQ(m.totalWords(), 4);
}

TEST(NgramModel, NgramsDoNotCrossSentences) {
    NgramModel m(2);
    m.addSentence(words({"i", "am", "cold"}));
    m.addSentence(words({"please", "help"}));
    EXPECT_EQ(m.count(words({"cold", "please"})), 0);
    EXPECT_EQ(m.count(words({"<s>", "please"})), 1);
}

TEST(NgramModel, RepeatedNgramsIncrementCounts) {
    NgramModel m(2);
    m.addSentence(words({"more", "pain"}));
    m.addSentence(words({"less", "pain"}));
    m.addSentence(words({"more", "pain"}));
    EXPECT_EQ(m.count(words({"pain"})), 3);
    EXPECT_EQ(m.count(words({"more", "pain"})), 2);
}

TEST(NgramModel, AdaptedIsBasePlusCorpusSpecializedIsCorpusOnly) {
    NgramModel base(2);
    base.addNgram(words({"pain"}), 10);
    base.addNgram(words({"the"}), 100);
    base.addNgram(words({"the", "pain"}), 4);
    NgramModel specialized(2);
    specialized.addSentence(words({"the", "pain", "is", "sharp"}));
    NgramModel adapted(2);
    adapted.merge(base);
    adapted.merge(specialized);
    EXPECT_EQ(specialized.count(words({"pain"})), 1);
    EXPECT_EQ(adapted.count(words({"pain"})), 11);
    EXPECT_EQ(adapted.count(words({"the", "pain"})), 5);
    EXPECT_EQ(adapted.count(words({"sharp"})), 1);
    EXPECT_EQ(specialized.count(words({"the", "pain"})), 1);
    EXPECT_EQ(adapted.totalWords(), 114);
}

TEST(NgramModel, SaveLoadRoundTripInPresageFormat) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.db"));
    NgramModel m(3);
    m.addSentence(words({"sudden", "weakness", "in", "limbs"}));
    m.addSentence(words({"weakness", "in", "legs"}));
    m.addSentence(words({"skauda", "galvą"}));
    QString error;
    ASSERT_TRUE(m.save(path, &error)) << error.toStdString();
    const auto back = NgramModel::load(path, &error);
    ASSERT_TRUE(back) << error.toStdString();
    EXPECT_EQ(back->cardinality(), 3);
    for (int n = 1; n <= 3; ++n) {
        EXPECT_EQ(back->size(n), m.size(n));
        m.forEach(n, [&](const std::vector<std::string> &g, std::int64_t c) {
            EXPECT_EQ(back->count(g), c);
        });
    }
    EXPECT_TRUE(back->contains("galvą"));

    // Presage's SmoothedNgramPredictor reads columns word_2, word_1, word, count.
    sql::Database db;
    ASSERT_TRUE(db.open(path, false, true, &error));
    sql::Statement q(db, "SELECT count FROM _3_gram WHERE word_2='weakness' AND "
                         "word_1='in' AND word='limbs'");
    ASSERT_TRUE(q.ok());
    ASSERT_EQ(q.step(), SQLITE_ROW);
    EXPECT_EQ(q.integer(0), 1);
}

TEST(NgramModel, LoadCapsCardinality) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.db"));
    NgramModel m(4);
    m.addSentence(words({"a", "b", "c", "d"}));
    QString error;
    ASSERT_TRUE(m.save(path, &error));
    const auto two = NgramModel::load(path, &error, 2);
    ASSERT_TRUE(two);
    EXPECT_EQ(two->cardinality(), 2);
    EXPECT_EQ(two->size(3), 0u);
}

TEST(NgramModel, MissingOrForeignFileIsAClearError) {
    QTemporaryDir dir;
    QString error;
    EXPECT_FALSE(NgramModel::load(dir.filePath(QStringLiteral("none.db")), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("does not exist"))) << error.toStdString();
    test::writeFile(dir.filePath(QStringLiteral("text.db")), "hello world\n");
    EXPECT_FALSE(NgramModel::load(dir.filePath(QStringLiteral("text.db")), &error));
    EXPECT_FALSE(error.isEmpty());
}

TEST(NgramModel, ProbabilitiesFollowContextAndSumToAtMostOne) {
    NgramModel m(3);
    m.addSentence(words({"my", "head", "hurts"}));
    m.addSentence(words({"my", "back", "hurts"}));
    m.addSentence(words({"my", "head", "is", "hot"}));
    const auto ctx = words({"<s>", "my"});
    EXPECT_GT(m.probability("head", ctx, 0.75), m.probability("back", ctx, 0.75));
    EXPECT_GT(m.probability("back", ctx, 0.75), m.probability("hot", ctx, 0.75));
    double sum = 0.0;
    for (const auto &w : m.vocabulary())
        sum += m.probability(w, ctx, 0.75);
    EXPECT_GT(sum, 0.99);
    EXPECT_LE(sum, 1.0 + 1e-9);
}

TEST(NgramModel, ReadsPresageStandardModel) {
    if (!QFileInfo::exists(QStringLiteral(QUADROBOT_STANDARD_MODEL)))
        GTEST_SKIP() << "libpresage-data is not installed (" QUADROBOT_STANDARD_MODEL ")";
    QString error;
    const auto m = NgramModel::load(QStringLiteral(QUADROBOT_STANDARD_MODEL), &error);
    ASSERT_TRUE(m) << error.toStdString();
    EXPECT_EQ(m->cardinality(), 3);
    EXPECT_GT(m->size(1), 5000u);
    EXPECT_GT(m->count(words({"the"})), 1000);
}
