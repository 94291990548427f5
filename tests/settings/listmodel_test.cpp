// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/listmodel.h"

#include "quadrobot/core/config.h"
#include "quadrobot/settings/configmodel.h"
#include "qt_test_env.h"
#include "settings_test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

QStringList names(const QList<ListItem> &items) {
    QStringList out;
    for (const auto &i : items)
        out.append(i.name);
    return out;
}

} // namespace

TEST(ListModel, RoundTripsTheShippedListsUnchanged) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("main.xml"));
    QFile::copy(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/lists/main.xml"), path);
    ConfigError error;
    auto original = XmlDocument::load(path, &error);
    ASSERT_TRUE(original);
    ListModel model;
    ASSERT_TRUE(model.load(path, &error)) << error.toString().toStdString();
    EXPECT_EQ(model.rowCount(), 16);
    QString message;
    ASSERT_EQ(model.save(false, &message), ListModel::SaveResult::Saved) << message.toStdString();
    auto reread = XmlDocument::load(path, &error);
    ASSERT_TRUE(reread);
    EXPECT_TRUE(sameDocument(*original, *reread));
}

// Every list the product ships (main grid, body map), with the images beside it, as a profile
// copied from config/ has them: the tree and what the app loads are unchanged by a save.
TEST(ListModel, RoundTripsEveryShippedList) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    copyShippedConfig(dir.path());
    const QDir lists(dir.filePath(QStringLiteral("lists")));
    const QStringList files = lists.entryList({QStringLiteral("*.xml")}, QDir::Files);
    ASSERT_GE(files.size(), 2);
    for (const QString &name : files) {
        const QString path = lists.filePath(name);
        const ListLoadResult before = loadItemList(path);
        ASSERT_TRUE(before.list) << name.toStdString();
        ConfigError error;
        auto original = XmlDocument::load(path, &error);
        ASSERT_TRUE(original);
        ListModel model;
        ASSERT_TRUE(model.load(path, &error)) << error.toString().toStdString();
        bool hasErrors = true;
        const QStringList problems = model.validate(&hasErrors);
        EXPECT_FALSE(hasErrors) << problems.join('\n').toStdString();
        EXPECT_TRUE(problems.isEmpty()) << name.toStdString() << ": " << problems.join('\n').toStdString();
        QString message;
        ASSERT_EQ(model.save(false, &message), ListModel::SaveResult::Saved) << message.toStdString();
        auto reread = XmlDocument::load(path, &error);
        ASSERT_TRUE(reread);
        EXPECT_TRUE(sameDocument(*original, *reread)) << name.toStdString();
        const ListLoadResult after = loadItemList(path);
        ASSERT_TRUE(after.list);
        EXPECT_EQ(names(after.list->items), names(before.list->items)) << name.toStdString();
        EXPECT_EQ(after.list->background, before.list->background);
    }
}

// Build a hierarchical list by keyboard-sized operations and check what the app will load.
TEST(ListModel, BuildsHierarchicalListsAndReorders) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("needs.xml"));
    writeAll(path, "<list rows=\"2\" columns=\"2\">\n"
                   "  <!-- keep me -->\n"
                   "  <item name=\"Water\" next=\"confirm\" x=\"10\"/>\n"
                   "  <item name=\"Food\"/>\n"
                   "</list>\n");
    ListModel model;
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error));
    QModelIndex drinks = model.insertItem({}, -1, QStringLiteral("Drinks"));
    QModelIndex tea = model.insertItem({}, -1, QStringLiteral("Tea"));
    ASSERT_EQ(model.rowCount(), 4);
    tea = model.indent(tea); // Tea becomes a sub-item of Drinks
    EXPECT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.rowCount(model.index(2, 0)), 1);
    EXPECT_EQ(tea.parent(), model.index(2, 0));
    QModelIndex coffee = model.insertItem(model.index(2, 0), 0, QStringLiteral("Coffee"));
    EXPECT_EQ(coffee.row(), 0);
    coffee = model.moveItem(coffee, +1); // after Tea
    EXPECT_EQ(coffee.row(), 1);
    drinks = model.index(2, 0);
    drinks = model.moveItem(drinks, -2); // to the top
    EXPECT_EQ(drinks.row(), 0);
    model.setData(model.index(1, ListModel::Next), QStringLiteral("yesno"));
    model.setData(model.index(2, ListModel::Image), QStringLiteral("food.png"));

    QString message;
    // food.png does not exist: a warning, not an error (the name is shown instead).
    bool hasErrors = true;
    const QStringList problems = model.validate(&hasErrors);
    EXPECT_FALSE(hasErrors) << problems.join(QLatin1Char('\n')).toStdString();
    ASSERT_EQ(model.save(false, &message), ListModel::SaveResult::Saved) << message.toStdString();

    const ListLoadResult loaded = loadItemList(path);
    ASSERT_TRUE(loaded.list);
    EXPECT_EQ(names(loaded.list->items),
              (QStringList{QStringLiteral("Drinks"), QStringLiteral("Water"), QStringLiteral("Food")}));
    EXPECT_EQ(names(loaded.list->items[0].children),
              (QStringList{QStringLiteral("Tea"), QStringLiteral("Coffee"), QStringLiteral("Back")}));
    EXPECT_EQ(loaded.list->items[1].next, QStringLiteral("yesno"));
    EXPECT_EQ(loaded.list->items[1].properties.value(QStringLiteral("x")), QStringLiteral("10"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.readAll().contains("keep me"));

    // Outdent Coffee back to the top level, right after Drinks.
    QModelIndex c = model.index(1, 0, model.index(0, 0));
    c = model.outdent(c);
    EXPECT_EQ(c.row(), 1);
    EXPECT_FALSE(c.parent().isValid());
}

TEST(ListModel, RefusesAListTheAppCouldNotShow) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("small.xml"));
    writeAll(path, "<list rows=\"1\" columns=\"2\"><item name=\"A\"/><item name=\"B\"/></list>");
    ListModel model;
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error));
    model.insertItem({}, -1, QStringLiteral("C")); // 3 items cannot fit 1x2
    bool hasErrors = false;
    const QStringList problems = model.validate(&hasErrors);
    ASSERT_TRUE(hasErrors);
    // Positions are those of the list as it will be saved (line 1 is the XML declaration).
    EXPECT_TRUE(problems.first().startsWith(QStringLiteral("small.xml:2:")))
        << problems.first().toStdString();
    EXPECT_TRUE(problems.first().contains(QStringLiteral("cannot hold 3 items")));
    QString message;
    EXPECT_EQ(model.save(false, &message), ListModel::SaveResult::Invalid);
    // An empty name is refused too.
    model.setListAttribute(QStringLiteral("columns"), QStringLiteral("3"));
    model.setData(model.index(0, ListModel::Name), QString());
    model.validate(&hasErrors);
    EXPECT_TRUE(hasErrors);
}
