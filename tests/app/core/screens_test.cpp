// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/itemselector.h"
#include "quadrobot/core/navigator.h"
#include "quadrobot/core/yesnoselector.h"

#include "qt_test_env.h"
#include "quadrobot/plugin/eventlog.h"
#include "quadrobot/plugin/log.h"

#include <QJsonObject>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <spdlog/sinks/ringbuffer_sink.h>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

ItemList sixteen() {
    ItemList l;
    l.rows = 4;
    l.columns = 4;
    for (int i = 1; i <= 16; ++i) {
        ListItem item;
        item.name = QStringLiteral("Cell %1").arg(i);
        item.next = i == 12 ? QStringLiteral("yesno") : QString();
        l.items.append(item);
    }
    return l;
}

ScreenConfig screenConfig(const char *id, const char *type) {
    ScreenConfig c;
    c.id = QLatin1String(id);
    c.type = QLatin1String(type);
    return c;
}

} // namespace

TEST(ItemSelectorScreen, ForwardIsCircular) {
    ItemSelectorScreen s(screenConfig("main", "ItemSelector"), sixteen());
    EXPECT_EQ(s.rows(), 4);
    EXPECT_EQ(s.columns(), 4);
    EXPECT_EQ(s.currentIndex(), 0);
    for (int i = 0; i < 15; ++i)
        s.moveForward();
    EXPECT_EQ(s.currentIndex(), 15);
    s.moveForward();
    EXPECT_EQ(s.currentIndex(), 0);
    s.moveBackward();
    EXPECT_EQ(s.currentIndex(), 15);
}

TEST(ItemSelectorScreen, SelectingCellTwelveAsksForItsNextScreen) {
    ItemSelectorScreen s(screenConfig("main", "ItemSelector"), sixteen());
    QSignalSpy nav(&s, &Screen::navigateTo);
    for (int i = 0; i < 11; ++i)
        s.moveForward();
    EXPECT_EQ(s.currentName(), "Cell 12");
    s.selectCurrent();
    ASSERT_EQ(nav.size(), 1);
    EXPECT_EQ(nav.first().first().toString(), "yesno");
}

TEST(ItemSelectorScreen, SubListsOpenAndBackReturnsToTheParent) {
    ItemList l;
    ListItem food;
    food.name = QStringLiteral("Food");
    for (const char *n : {"Drinks", "Snacks"}) {
        ListItem c;
        c.name = QLatin1String(n);
        food.children.append(c);
    }
    ListItem back;
    back.name = QStringLiteral("Back");
    back.isBack = true;
    food.children.append(back);
    ListItem water;
    water.name = QStringLiteral("Water");
    l.items = {water, food};
    ItemSelectorScreen s(screenConfig("main", "ItemSelector"), l);
    s.moveForward();
    s.selectCurrent(); // Food
    EXPECT_EQ(s.count(), 3);
    EXPECT_EQ(s.currentName(), "Drinks");
    EXPECT_EQ(s.path(), QStringList{"Food"});
    s.moveBackward(); // circular: Back
    EXPECT_EQ(s.currentName(), "Back");
    s.selectCurrent();
    EXPECT_EQ(s.count(), 2);
    EXPECT_EQ(s.currentName(), "Food"); // the patient lands where they left
}

TEST(ItemSelectorScreen, GridIsComputedWhenNotConfigured) {
    EXPECT_EQ(ItemSelectorScreen::gridFor(16, 0, 0), std::make_pair(4, 4));
    EXPECT_EQ(ItemSelectorScreen::gridFor(5, 0, 0), std::make_pair(2, 3));
    EXPECT_EQ(ItemSelectorScreen::gridFor(7, 0, 2), std::make_pair(4, 2));
    EXPECT_EQ(ItemSelectorScreen::gridFor(6, 2, 3), std::make_pair(2, 3));
}

TEST(YesNoScreen, AnswerIsShownUntilTheNextCommandThenTheNextQuestion) {
    ScreenConfig c = screenConfig("yesno", "YesNoSelector");
    c.properties.insert(QStringLiteral("questions"), QStringLiteral("Pain?|Thirsty?"));
    YesNoScreen s(c);
    QList<QJsonObject> answers;
    const int obs = EventLog::addObserver([&](const QJsonObject &e) {
        if (e.value("type").toString() == "answer")
            answers.append(e);
    });
    EXPECT_EQ(s.question(), "Pain?");
    s.moveForward();
    EXPECT_EQ(s.currentName(), "No");
    s.moveForward();
    EXPECT_EQ(s.currentName(), "Yes");
    s.selectCurrent();
    EXPECT_TRUE(s.answered());
    EXPECT_EQ(s.answer(), "Yes");
    s.moveForward(); // returns to the question, does not move
    EXPECT_FALSE(s.answered());
    EXPECT_EQ(s.question(), "Thirsty?");
    EXPECT_EQ(s.currentName(), "Yes");
    s.moveForward();
    s.selectCurrent();
    EXPECT_EQ(s.answer(), "No");
    EventLog::removeObserver(obs);
    ASSERT_EQ(answers.size(), 2);
    EXPECT_EQ(answers[0].value("question").toString(), "Pain?");
    EXPECT_EQ(answers[0].value("answer").toString(), "Yes");
    EXPECT_EQ(answers[1].value("question").toString(), "Thirsty?");
    EXPECT_EQ(answers[1].value("answer").toString(), "No");
}

TEST(YesNoScreen, WithNextItReturnsToThatScreenAfterTheAnswer) {
    ScreenConfig c = screenConfig("confirm", "YesNoSelector");
    c.properties.insert(QStringLiteral("next"), QStringLiteral("main"));
    YesNoScreen s(c);
    QSignalSpy nav(&s, &Screen::navigateTo);
    s.selectCurrent();
    EXPECT_TRUE(nav.isEmpty());
    s.selectCurrent(); // dismisses, does not answer again
    ASSERT_EQ(nav.size(), 1);
    EXPECT_EQ(nav.first().first().toString(), "main");
}

TEST(Navigator, ShowsScreensRecordsThemAndReportsUnknownOnes) {
    testing_env::ensureApp();
    AppConfig app;
    app.screens = {screenConfig("yesno", "YesNoSelector"), screenConfig("odd", "Hologram")};
    Navigator nav(nullptr);
    const QStringList problems = nav.createScreens(app);
    ASSERT_EQ(problems.size(), 1);
    EXPECT_TRUE(problems.first().contains("unknown type \"Hologram\""));
    QList<QJsonObject> shown;
    const int obs = EventLog::addObserver([&](const QJsonObject &e) {
        if (e.value("type").toString() == "screen_shown")
            shown.append(e);
    });
    EXPECT_TRUE(nav.show(QStringLiteral("yesno")));
    QString error;
    EXPECT_FALSE(nav.show(QStringLiteral("nowhere"), &error));
    EXPECT_TRUE(error.contains("no screen \"nowhere\""));
    EventLog::removeObserver(obs);
    ASSERT_EQ(shown.size(), 1);
    EXPECT_EQ(shown.first().value("screen_type").toString(), "YesNoSelector");
    EXPECT_EQ(nav.current()->screenId(), "yesno");
}

TEST(LoadScreenList, NamesTheMissingAttributeAndLogsListWarnings) {
    ScreenConfig c = screenConfig("menu", "ItemSelector");
    AppConfig app;
    app.baseDir = QStringLiteral(QUADROBOT_SOURCE_DIR "/tests/app/core/data");
    QString error;
    EXPECT_FALSE(loadScreenList(c, app, &error));
    EXPECT_TRUE(error.contains("ItemSelector \"menu\" needs list=")) << error.toStdString();

    // A list whose image is missing loads, and the warning reaches the session log.
    QTemporaryDir dir;
    QFile list(dir.filePath(QStringLiteral("list.xml")));
    ASSERT_TRUE(list.open(QIODevice::WriteOnly));
    list.write("<list>\n  <item name=\"Water\" image=\"nowhere.svg\"/>\n</list>\n");
    list.close();
    auto capture = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(16);
    const auto previous = log::sinks();
    log::setSinks({capture});
    c.properties.insert(QStringLiteral("list"), list.fileName());
    const auto loaded = loadScreenList(c, app, &error);
    log::setSinks(previous);
    ASSERT_TRUE(loaded);
    EXPECT_EQ(loaded->items.size(), 1);
    const auto lines = capture->last_formatted();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines.front().find("list.xml:2:"), std::string::npos) << lines.front();
    EXPECT_NE(lines.front().find("nowhere.svg"), std::string::npos) << lines.front();
}
