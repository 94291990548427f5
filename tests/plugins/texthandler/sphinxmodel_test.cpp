// SPDX-License-Identifier: GPL-3.0-or-later
#include "sphinxmodel.h"

#include "ngrammodel.h"
#include "test_util.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>


using namespace quadrobot::textpred;
using test::words;

namespace {

// A tiny ARPA model written by hand: log10 probabilities and back-off weights.
constexpr const char *kArpa = R"(\data\
ngram 1=6
ngram 2=3

\1-grams:
-0.5229 </s>
-99 <s> -0.3
-0.6990 my -0.2
-0.6990 head -0.2
-1.0 help -0.1
-1.3010 hello -0.1

\2-grams:
-0.1549 <s> my
-0.0969 my head
-0.3010 head </s>

\end\
)";

class SphinxModelTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("tiny.arpa"));
        test::writeFile(m_path, kArpa);
        QString error;
        m_model = SphinxModel::load(m_path, &error);
        ASSERT_TRUE(m_model) << error.toStdString();
    }
    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<SphinxModel> m_model;
};

} // namespace

TEST_F(SphinxModelTest, ProbabilitiesFollowTheArpaFile) {
    // P(head | my) = 10^-0.0969 = 0.80; P(help | my) backs off: 10^(-0.2 - 1.0) = 0.063.
    EXPECT_NEAR(m_model->probability("head", words({"my"}), 0.75), 0.80, 0.005);
    EXPECT_NEAR(m_model->probability("help", words({"my"}), 0.75), 0.063, 0.002);
    // The sentence start is context, as in our count models.
    EXPECT_NEAR(m_model->probability("my", words({NgramModel::kSentenceStart}), 0.75), 0.70,
                0.005);
    EXPECT_EQ(m_model->probability("elbow", words({"my"}), 0.75), 0.0);
}

TEST_F(SphinxModelTest, UnknownContextWordsFallBackToShorterContext) {
    EXPECT_NEAR(m_model->probability("head", words({"my"}), 0.75),
                m_model->probability("head", words({"elbow", "my"}), 0.75), 1e-9);
}

TEST_F(SphinxModelTest, CandidatesAreTheLikeliestWordsOfThePrefixWithoutMarkup) {
    std::vector<std::string> out;
    m_model->candidates({}, "he", 0, &out, 2);
    EXPECT_EQ(out, words({"head", "help"}));
    EXPECT_TRUE(m_model->contains("hello"));
    EXPECT_FALSE(m_model->contains("<s>"));
    EXPECT_FALSE(m_model->contains("</s>"));
    EXPECT_EQ(m_model->vocabularySize(), 4u);
}

TEST(SphinxModel, MissingOrBrokenFileIsAClearError) {
    QString error;
    EXPECT_FALSE(SphinxModel::load(QStringLiteral("/nonexistent/en-us.lm.bin"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("/nonexistent/en-us.lm.bin"))) << error.toStdString();
    QTemporaryDir dir;
    const QString junk = dir.filePath(QStringLiteral("junk.lm"));
    test::writeFile(junk, QByteArray("this is not a language model\n"));
    error.clear();
    EXPECT_FALSE(SphinxModel::load(junk, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("not an ARPA"))) << error.toStdString();
}

TEST(SphinxModel, ShippedGeneralModelKnowsMedicalWordsPresageLacks) {
    if (!QFileInfo::exists(QStringLiteral(QUADROBOT_GENERAL_MODEL)))
        GTEST_SKIP() << "pocketsphinx-en-us is not installed: " << QUADROBOT_GENERAL_MODEL;
    QString error;
    const auto m = SphinxModel::load(QStringLiteral(QUADROBOT_GENERAL_MODEL), &error);
    ASSERT_TRUE(m) << error.toStdString();
    EXPECT_GT(m->vocabularySize(), 50000u);
    // "bladder" and "blocked" cost the most letters of the words Presage's model lacks
    // (docs/text-prediction.md).
    EXPECT_TRUE(m->contains("bladder"));
    EXPECT_TRUE(m->contains("blocked"));
    EXPECT_GT(m->probability("pain", words({"chest"}), 0.75),
              10 * m->probability("pain", {}, 0.75));
}
