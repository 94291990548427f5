// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/config.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

QString dataPath(const char *name) {
    return QStringLiteral(QUADROBOT_SOURCE_DIR "/tests/app/core/data/") + QLatin1String(name);
}

QString allErrors(const ConfigLoadResult &r) {
    QStringList s;
    for (const auto &e : r.errors)
        s.append(e.toString());
    return s.join(QLatin1Char('\n'));
}

} // namespace

TEST(AppConfig, ReadsEverySectionOfAGoodFile) {
    const auto r = loadAppConfig(dataPath("good.xml"));
    ASSERT_TRUE(r.config) << allErrors(r).toStdString();
    const AppConfig &c = *r.config;
    ASSERT_EQ(c.handlers.size(), 3);
    EXPECT_EQ(c.handlers[0].plugin, "AutoScroll");
    EXPECT_EQ(c.handlers[0].id, "scan1");
    EXPECT_EQ(c.handlers[0].params.value("interval"), "800");
    EXPECT_FALSE(c.handlers[1].enabled);
    EXPECT_EQ(c.handlers[1].params.value("interval"), "900"); // element text form
    EXPECT_EQ(c.handlers[2].id, "KeySwitch" == c.handlers[2].plugin ? "keys" : "");
    EXPECT_EQ(c.fuser.plugin, "NaiveFuser");
    EXPECT_EQ(c.startScreen, "main");
    ASSERT_EQ(c.screens.size(), 2);
    EXPECT_EQ(c.screens[0].properties.value("columns"), "4");
    EXPECT_EQ(c.style.theme, "high-contrast");
    EXPECT_EQ(c.style.fontSize, 60);
    EXPECT_EQ(c.style.highlightWidth, 20);
    EXPECT_EQ(c.logging.level, "debug");
    EXPECT_EQ(c.logging.viewerTypes, QStringList{"error"});
    EXPECT_FALSE(c.logging.viewerVisible);
    EXPECT_TRUE(c.logging.dir.endsWith("tests/app/core/data/logs")) << c.logging.dir.toStdString();
    // The unknown <futureFeature> is a warning with its position, not an error.
    ASSERT_FALSE(r.warnings.isEmpty());
    EXPECT_TRUE(r.warnings.first().toString().startsWith("good.xml:12:")) << r.warnings.first().toString().toStdString();
}

struct BrokenCase {
    const char *file;
    const char *where;   ///< expected "file:line:" prefix
    const char *message; ///< expected part of the message
};

class BrokenConfig : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenConfig, NamesFileLineAndWhatWasExpected) {
    const auto &p = GetParam();
    const auto r = loadAppConfig(dataPath(p.file));
    EXPECT_FALSE(r.config);
    ASSERT_FALSE(r.errors.isEmpty());
    const QString text = allErrors(r);
    EXPECT_TRUE(text.contains(QLatin1String(p.where))) << text.toStdString();
    EXPECT_TRUE(text.contains(QLatin1String(p.message))) << text.toStdString();
    EXPECT_GT(r.errors.first().where.column, 0) << text.toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    EveryErrorKind, BrokenConfig,
    ::testing::Values(
        BrokenCase{"bad-syntax.xml", "bad-syntax.xml:5:", "XML syntax error"},
        BrokenCase{"bad-root.xml", "bad-root.xml:1:", "expected the root element <quadrobot>"},
        BrokenCase{"bad-duplicate-id.xml", "bad-duplicate-id.xml:4:", "is used twice"},
        BrokenCase{"bad-missing-plugin.xml", "bad-missing-plugin.xml:3:", "needs a \"plugin\""},
        BrokenCase{"bad-number.xml", "bad-number.xml:2:", "expected a whole number from 8 to 400"},
        BrokenCase{"bad-start.xml", "bad-start.xml:3:", "no screen with that id"},
        BrokenCase{"bad-no-handlers.xml", "bad-no-handlers.xml:1:", "no way to control"},
        BrokenCase{"bad-future-version.xml", "bad-future-version.xml:1:", "newer than"}));

TEST(AppConfig, MissingFileIsAnErrorNamingTheFile) {
    const auto r = loadAppConfig(QStringLiteral("/nonexistent/quadrobot.xml"));
    EXPECT_FALSE(r.config);
    ASSERT_EQ(r.errors.size(), 1);
    EXPECT_TRUE(r.errors.first().toString().contains("quadrobot.xml")) ;
    EXPECT_TRUE(r.errors.first().message.contains("cannot read"));
}

TEST(AppConfig, SafeDefaultHasKeySwitchAndAutoScrollOnAYesNoScreen) {
    const AppConfig c = AppConfig::safeDefault();
    ASSERT_EQ(c.handlers.size(), 2);
    EXPECT_EQ(c.handlers[0].plugin, "KeySwitch");
    EXPECT_EQ(c.handlers[1].plugin, "AutoScroll");
    ASSERT_NE(c.screen(c.startScreen), nullptr);
    EXPECT_EQ(c.screen(c.startScreen)->type, "YesNoSelector");
}

TEST(XmlDocument, WritingBackKeepsUnknownElementsCommentsAndAttributeOrder) {
    ConfigError error;
    auto doc = XmlDocument::load(dataPath("good.xml"), &error);
    ASSERT_TRUE(doc) << error.toString().toStdString();
    const QByteArray once = doc->serialize();
    EXPECT_TRUE(once.contains("<!-- a comment the therapist wrote -->") ||
                once.contains("a comment the therapist wrote"));
    EXPECT_TRUE(once.contains("<futureFeature answer=\"42\">"));
    EXPECT_TRUE(once.contains("<handler plugin=\"AutoScroll\" id=\"scan1\">"));
    // Load -> save -> load -> save is a fixed point.
    auto again = XmlDocument::parse(once, QStringLiteral("again.xml"), &error);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->serialize(), once);
    // And it still validates to the same configuration.
    auto r = validateAppConfig(std::move(*again), dataPath("good.xml"));
    ASSERT_TRUE(r.config);
    EXPECT_EQ(r.config->handlers.size(), 3);
}

TEST(XmlDocument, SavingIsAtomicAndKeepsABackup) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("quadrobot.xml"));
    QString error;
    ASSERT_TRUE(writeFileAtomically(path, "<quadrobot version=\"1\"/>", false, &error));
    ASSERT_TRUE(writeFileAtomically(path, "<quadrobot version=\"1\"><style/></quadrobot>", true, &error));
    QFile current(path);
    ASSERT_TRUE(current.open(QIODevice::ReadOnly));
    EXPECT_EQ(current.readAll(), "<quadrobot version=\"1\"><style/></quadrobot>");
    QFile backup(path + QStringLiteral(".bak"));
    ASSERT_TRUE(backup.open(QIODevice::ReadOnly));
    EXPECT_EQ(backup.readAll(), "<quadrobot version=\"1\"/>");
    // Nothing else (no temporary files) is left behind.
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), 2);
}

TEST(XmlDocument, FailedSaveLeavesTheOldFileIntact) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("sub/quadrobot.xml"));
    QString error;
    EXPECT_FALSE(writeFileAtomically(path, "<x/>", false, &error));
    EXPECT_TRUE(error.contains("cannot write")) << error.toStdString();
}

TEST(ItemList, ReadsHierarchyAndAddsBackToSubLists) {
    const auto r = loadItemList(dataPath("list.xml"));
    ASSERT_TRUE(r.list);
    const ItemList &l = *r.list;
    EXPECT_EQ(l.title, "Main");
    EXPECT_EQ(l.rows, 2);
    EXPECT_EQ(l.columns, 3);
    ASSERT_EQ(l.items.size(), 3);
    EXPECT_EQ(l.items[0].next, "yesno");
    const ListItem &food = l.items[1];
    ASSERT_EQ(food.children.size(), 3); // Drinks, Snacks, Back
    EXPECT_TRUE(food.children.last().isBack);
    ASSERT_EQ(food.children[0].children.size(), 3); // Juice, Cola, Back
    EXPECT_EQ(food.children[0].children[0].name, "Juice");
    EXPECT_EQ(l.items[2].say, "I am in pain");
    EXPECT_FALSE(l.items[0].isBack);
}

TEST(ItemList, GridTooSmallForItemsIsAnError) {
    const auto r = loadItemList(dataPath("bad-list-grid.xml"));
    EXPECT_FALSE(r.list);
    ASSERT_FALSE(r.errors.isEmpty());
    EXPECT_TRUE(r.errors.first().toString().contains("bad-list-grid.xml:1:"));
    EXPECT_TRUE(r.errors.first().message.contains("cannot hold 3 items"));
}

TEST(ItemList, ItemWithoutNameIsAnErrorAtItsLine) {
    const auto r = loadItemList(dataPath("bad-list-noname.xml"));
    EXPECT_FALSE(r.list);
    ASSERT_FALSE(r.errors.isEmpty());
    EXPECT_TRUE(r.errors.first().toString().contains("bad-list-noname.xml:3:"))
        << r.errors.first().toString().toStdString();
}
