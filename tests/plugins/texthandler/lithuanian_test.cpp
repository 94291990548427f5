// SPDX-License-Identifier: GPL-3.0-or-later
// Lithuanian word prediction (issue 25) with the shipped Lithuanian models: inflected forms,
// diacritics typed on a keyboard with and without their keys, case, the user's own store.
#include "test_util.h"
#include "texthandler.h"

#include <QCoreApplication>
#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot::textpred;

namespace {

// The letters of config/layouts/qwerty.xml and of config/layouts/qwerty-lt.xml.
const QString kPlainKeys = QStringLiteral("qwertyuiopasdfghjklzxcvbnm");
const QString kLithuanianKeys = QStringLiteral("ąčęėįšųūžqwertyuiopasdfghjklzxcvbnm");

// What a patient does not write as a word: an acronym ("API", "ES"), a name with an inner
// capital ("BeOS", "kB"), an abbreviation without a vowel ("mln", "kg", "Nr") or a single
// letter other than the one-letter words "a", "o", "į".
bool isAbbreviation(const QString &word) {
    static const QRegularExpression vowel(QStringLiteral("[aąeęėiįyouųū]"));
    if (word.size() > 1 && word.mid(1) != word.mid(1).toLower())
        return true;
    const QString w = word.toLower();
    if (w.size() == 1)
        return !QStringLiteral("aoį").contains(w);
    return !w.contains(vowel);
}

class LithuanianTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { test::ensureCoreApp(); }
    TextHandlerConfig config() const { return test::shippedConfig("lt", m_learning.path()); }
    QTemporaryDir m_learning;
};

} // namespace

TEST_F(LithuanianTest, TheLithuanianTopicWorksOnDayOne) {
    TextHandler h(config());
    ASSERT_TRUE(h.isAvailable()) << h.unavailableReason().toStdString();
    EXPECT_TRUE(h.warnings().isEmpty()) << h.warnings().join(';').toStdString();
    EXPECT_TRUE(h.activeSources().join(' ').contains(QStringLiteral("lexicon")))
        << h.activeSources().join(' ').toStdString();
    const QStringList first = h.predictionsFor(QString());
    EXPECT_TRUE(first.contains(QStringLiteral("aš")) || first.contains(QStringLiteral("man")))
        << first.join(',').toStdString();
    const QStringList pain = h.predictionsFor(QStringLiteral("man sk"));
    EXPECT_TRUE(pain.contains(QStringLiteral("skauda"))) << pain.join(',').toStdString();
}

TEST_F(LithuanianTest, InflectedFormsTheCorpusNeverUsedAreOffered) {
    TextHandler h(config());
    // The training corpus has "galvą" and "galva" but never "galvos": the lexicon has it
    // from hunspell-lt's affix rules.
    const QStringList p = h.predictionsFor(QStringLiteral("galvo"));
    EXPECT_TRUE(p.contains(QStringLiteral("galvos"))) << p.join(',').toStdString();
}

TEST_F(LithuanianTest, OtherTensesOfTheCorpusVerbsAndWhatAPatientSaysOfHimselfAreOffered) {
    TextHandler h(config());
    // The corpus says "guliu" (present) but never "gulėjau": the past is another dictionary
    // entry ("gulėjo"), which joins the lexicon as a principal part of the same verb.
    QStringList p = h.predictionsFor(QStringLiteral("aš gulėj"));
    EXPECT_TRUE(p.contains(QStringLiteral("gulėjau"))) << p.join(',').toStdString();
    // No corpus word is a form of "sušalti": the lexicon has the first person singular of
    // every verb ("sušalau", "I got cold").
    p = h.predictionsFor(QStringLiteral("aš sušala"));
    EXPECT_TRUE(p.contains(QStringLiteral("sušalau"))) << p.join(',').toStdString();
}

TEST_F(LithuanianTest, NoAcronymOrAbbreviationIsOffered) {
    // hunspell-lt lists acronyms and abbreviations ("API", "TODO", "ES", "mln", "kg") among
    // its words; the lexicon leaves them out (make_lexicon.py, patient_word).
    QFile lexicon(test::sourcePath("config/models/lt/lexicon.lm"));
    ASSERT_TRUE(lexicon.open(QIODevice::ReadOnly | QIODevice::Text));
    QStringList found;
    bool inUnigrams = false;
    while (!lexicon.atEnd()) {
        const QString line = QString::fromUtf8(lexicon.readLine()).trimmed();
        if (line.startsWith(QLatin1Char('\\'))) {
            inUnigrams = line == QStringLiteral("\\1-grams:");
            continue;
        }
        const QString word = line.section(QLatin1Char(' '), 1, 1);
        if (inUnigrams && !word.isEmpty() && isAbbreviation(word))
            found << word;
    }
    EXPECT_TRUE(found.isEmpty()) << found.size() << " in the lexicon: "
                                 << found.mid(0, 20).join(' ').toStdString();
    // What the row offers, at the start of a statement and after a word, for every letter and
    // for the beginnings of the acronyms that ranked highest before.
    TextHandler h(config());
    h.setKeyboardLetters(kLithuanianKeys);
    QStringList prefixes;
    for (const QChar c : kLithuanianKeys)
        prefixes << QString(c);
    prefixes << QStringLiteral("es") << QStringLiteral("la") << QStringLiteral("at")
             << QStringLiteral("se") << QStringLiteral("so") << QStringLiteral("ja")
             << QStringLiteral("ap") << QStringLiteral("tv") << QStringLiteral("ok")
             << QStringLiteral("to") << QStringLiteral("ml") << QStringLiteral("kg");
    for (const QString &prefix : std::as_const(prefixes)) {
        for (const QString &text : {prefix, QStringLiteral("man ") + prefix}) {
            for (const QString &p : h.predictionsFor(text))
                EXPECT_FALSE(isAbbreviation(p)) << "\"" << text.toStdString() << "\" offers "
                                                << p.toStdString();
        }
    }
}

TEST_F(LithuanianTest, DiacriticsWithoutTheirKeysAreTypedWithTheBaseLetter) {
    TextHandler h(config());
    // A keyboard without "š": "sal" reads as "šal" too.
    h.setKeyboardLetters(kPlainKeys);
    QStringList p = h.predictionsFor(QStringLiteral("man sal"));
    EXPECT_TRUE(p.contains(QStringLiteral("šalta"))) << p.join(',').toStdString();
    p = h.predictionsFor(QStringLiteral("a"));
    // The Lithuanian layout has "š": "sal" means "sal", and "šal" is typed with its key.
    h.setKeyboardLetters(kLithuanianKeys);
    p = h.predictionsFor(QStringLiteral("man sal"));
    EXPECT_FALSE(p.contains(QStringLiteral("šalta"))) << p.join(',').toStdString();
    p = h.predictionsFor(QStringLiteral("man šal"));
    EXPECT_TRUE(p.contains(QStringLiteral("šalta"))) << p.join(',').toStdString();
}

TEST_F(LithuanianTest, ACapitalIsKeptAndUppercaseDiacriticsMatch) {
    TextHandler h(config());
    const QStringList p = h.predictionsFor(QStringLiteral("Ska"));
    EXPECT_TRUE(p.contains(QStringLiteral("Skauda"))) << p.join(',').toStdString();
    EXPECT_EQ(h.completion(QStringLiteral("Ska"), QStringLiteral("Skauda")),
              QStringLiteral("Skauda "));
    // "Š" typed as a capital finds the lowercase word and shows it with the capital.
    const QStringList s = h.predictionsFor(QStringLiteral("Šal"));
    EXPECT_TRUE(s.contains(QStringLiteral("Šalta"))) << s.join(',').toStdString();
}

TEST_F(LithuanianTest, LearningGoesToTheLithuanianStoreAndImprovesWithUse) {
    TextHandler h(config());
    EXPECT_TRUE(h.config().learningPath().contains(QStringLiteral("/lt/")));
    EXPECT_FALSE(h.predictionsFor(QStringLiteral("mano ")).contains(QStringLiteral("katinas")));
    h.learn(QStringLiteral("Mano katinas alkanas. Mano katinas miega."));
    EXPECT_TRUE(h.predictionsFor(QStringLiteral("mano ")).contains(QStringLiteral("katinas")));
    EXPECT_TRUE(QFile::exists(QDir(m_learning.path()).filePath(QStringLiteral("lt/medical.db"))));
}
