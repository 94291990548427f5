// SPDX-License-Identifier: GPL-3.0-or-later
#include "corpus.h"

#include "test_util.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot::textpred;
using test::words;

TEST(Corpus, TokenizeLowercasesAndDropsPunctuation) {
    EXPECT_EQ(tokenize(QStringLiteral("My LEFT knee, hurts!")),
              words({"my", "left", "knee", "hurts"}));
}

TEST(Corpus, TokenizeKeepsInnerApostrophes) {
    EXPECT_EQ(tokenize(QStringLiteral("I can't 'sleep'")), words({"i", "can't", "sleep"}));
}

TEST(Corpus, LithuanianLettersSurvive) {
    const auto s = tokenize(QStringLiteral("Man SKAUDA galvą ir šoną, ŽMONA čia"));
    ASSERT_EQ(s.size(), 7u);
    EXPECT_EQ(s[2], "galvą");
    EXPECT_EQ(s[4], "šoną");
    EXPECT_EQ(s[5], "žmona");
    EXPECT_EQ(s[6], "čia");
}

TEST(Corpus, SentencesEndAtLinesAndFullStops) {
    const auto s = splitSentences(QStringLiteral("i am cold. please help\n\nthank you"));
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0], words({"i", "am", "cold"}));
    EXPECT_EQ(s[1], words({"please", "help"}));
    EXPECT_EQ(s[2], words({"thank", "you"}));
}

class CorpusFile : public ::testing::Test {
protected:
    QString path(const char *name) { return m_dir.filePath(QString::fromLatin1(name)); }
    QTemporaryDir m_dir;
};

TEST_F(CorpusFile, ReadsOneStatementPerLine) {
    test::writeFile(path("c.txt"), "yes\nnot sure\n");
    QString error;
    const auto c = readCorpus(path("c.txt"), &error);
    ASSERT_TRUE(c) << error.toStdString();
    EXPECT_EQ(c->size(), 2u);
    EXPECT_EQ(wordCount(*c), 3u);
}

TEST_F(CorpusFile, RefusesEmptyFile) {
    test::writeFile(path("empty.txt"), "  \n\n");
    QString error;
    EXPECT_FALSE(readCorpus(path("empty.txt"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("empty"))) << error.toStdString();
}

TEST_F(CorpusFile, RefusesBinaryFile) {
    test::writeFile(path("bin.db"), QByteArray("SQLite format 3\0\x01\x02", 18));
    QString error;
    EXPECT_FALSE(readCorpus(path("bin.db"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("not text"))) << error.toStdString();
}

TEST_F(CorpusFile, RefusesInvalidUtf8) {
    test::writeFile(path("latin1.txt"), "skauda galv\xe0\n");
    QString error;
    EXPECT_FALSE(readCorpus(path("latin1.txt"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("UTF-8"))) << error.toStdString();
}

TEST_F(CorpusFile, RefusesTextWithoutWords) {
    test::writeFile(path("punct.txt"), "... !!!\n---\n");
    QString error;
    EXPECT_FALSE(readCorpus(path("punct.txt"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("no words"))) << error.toStdString();
}

TEST_F(CorpusFile, MissingFileIsAnError) {
    QString error;
    EXPECT_FALSE(readCorpus(path("nope.txt"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("cannot read"))) << error.toStdString();
}
