// SPDX-License-Identifier: GPL-3.0-or-later
#include "ngrampredictor.h"

#include "evaluation.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace quadrobot::textpred;
using test::words;

namespace {

bool has(const std::vector<std::string> &list, const std::string &w) {
    return std::find(list.begin(), list.end(), w) != list.end();
}

class NgramPredictorTest : public ::testing::Test {
protected:
    void SetUp() override {
        for (const auto &s : {words({"my", "head", "hurts"}), words({"my", "back", "hurts"}),
                              words({"my", "head", "is", "hot"}), words({"please", "help", "me"}),
                              words({"i", "need", "help"}), words({"i", "feel", "sick"})})
            m_domain.addSentence(s);
        m_general.addNgram(words({"the"}), 1000);
        m_general.addNgram(words({"heart"}), 30);
        m_general.addNgram(words({"hello"}), 20);
        m_general.addNgram(words({"the", "heart"}), 5);
        m_predictor.setDomainModel(&m_domain);
        m_predictor.setGeneralModel(&m_general);
    }
    NgramModel m_domain{3};
    NgramModel m_general{2};
    NgramPredictor m_predictor;
};

} // namespace

TEST_F(NgramPredictorTest, NothingTypedGivesTheLikeliestFirstWords) {
    const auto p = m_predictor.predict({}, "", 2);
    EXPECT_EQ(p, words({"my", "i"}));
}

TEST_F(NgramPredictorTest, ContextDecides) {
    EXPECT_EQ(m_predictor.predict(words({"my"}), "", 1), words({"head"}));
    EXPECT_EQ(m_predictor.predict(words({"my", "head"}), "", 2), words({"hurts", "is"}));
}

TEST_F(NgramPredictorTest, PrefixFilters) {
    const auto p = m_predictor.predict(words({"my"}), "b", 3);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p[0], "back");
    for (const auto &w : p)
        EXPECT_EQ(w[0], 'b');
}

TEST_F(NgramPredictorTest, GeneralModelCompletesWordsTheDomainNeverSaw) {
    // "heart" is not in the medical statements, but the standard model knows it.
    const auto p = m_predictor.predict(words({"my"}), "hea", 3);
    EXPECT_TRUE(has(p, "head"));
    EXPECT_TRUE(has(p, "heart"));
    EXPECT_EQ(p[0], "head");
}

TEST_F(NgramPredictorTest, GeneralModelStaysQuietWithoutALetter) {
    EXPECT_FALSE(has(m_predictor.predict({}, "", 3), "the"));
}

TEST_F(NgramPredictorTest, PassedOverWordsAreNotOfferedAgainForTheSameWord) {
    const auto first = m_predictor.predict(words({"my"}), "", 1);
    ASSERT_EQ(first, words({"head"}));
    const auto second = m_predictor.predict(words({"my"}), "h", 1);
    EXPECT_FALSE(has(second, "head"));
    // A new word (other context) starts afresh.
    EXPECT_EQ(m_predictor.predict(words({"your"}), "h", 1).size(), 1u);
    EXPECT_EQ(m_predictor.predict(words({"my"}), "", 1), words({"head"}));
}

TEST_F(NgramPredictorTest, RepeatSuggestionsKeepsThem) {
    NgramPredictor::Params params;
    params.repeatSuggestions = true;
    NgramPredictor p(params);
    p.setDomainModel(&m_domain);
    ASSERT_EQ(p.predict(words({"my"}), "", 1), words({"head"}));
    EXPECT_EQ(p.predict(words({"my"}), "h", 1), words({"head"}));
}

TEST_F(NgramPredictorTest, WordListIsTheLastResort) {
    const WordList list = WordList::fromWords(words({"zebra", "zest", "zealous"}));
    m_predictor.setWordList(&list);
    EXPECT_EQ(m_predictor.predict({}, "ze", 2), words({"zest", "zebra"}));
}

TEST_F(NgramPredictorTest, LearningMakesANewWordPredictable) {
    NgramModel learned(3);
    m_predictor.setLearningModel(&learned);
    EXPECT_FALSE(has(m_predictor.predict(words({"my"}), "", 3), "elbow"));
    m_predictor.learnSentence(words({"my", "elbow", "hurts"}));
    m_predictor.learnSentence(words({"my", "elbow", "is", "swollen"}));
    EXPECT_TRUE(has(m_predictor.predict(words({"my"}), "", 3), "elbow"));
    EXPECT_EQ(learned.count(words({"elbow"})), 2);
    EXPECT_EQ(m_domain.count(words({"elbow"})), 0); // the shipped counts are untouched
}

TEST(NgramPredictorOnCorpus, BeatsPlainMaximumLikelihoodOnTheMedicalCorpus) {
    QString error;
    const auto corpus = readCorpus(test::sourcePath("config/corpora/medical.txt"), &error);
    ASSERT_TRUE(corpus) << error.toStdString();
    NgramModel model(3);
    for (const auto &s : *corpus)
        model.addSentence(s);
    NgramPredictor p;
    p.setDomainModel(&model);
    const Summary s = summarize(evaluate(*corpus, p, EvaluationOptions{}));
    // Thesis table 5.6: specialized, 3 predictions, 13.45%; our target is <= 10%.
    EXPECT_LT(s.tpoc, 10.0);
    EXPECT_EQ(s.words, 1656u);
}
