// SPDX-License-Identifier: GPL-3.0-or-later
// The configurations shipped in config/ start without a single problem, and every item of
// the main menu leads to a screen that exists (body map, keyboard, confirmation...).
#include "quadrobot/core/application.h"

#include "qt_test_env.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

void expectTargetsExist(const QList<ListItem> &items, const QStringList &screens) {
    for (const ListItem &item : items) {
        if (!item.next.isEmpty()) {
            EXPECT_TRUE(screens.contains(item.next)) << item.name.toStdString() << " -> "
                                                     << item.next.toStdString();
        }
        expectTargetsExist(item.children, screens);
    }
}

class ShippedConfiguration : public testing::TestWithParam<const char *> {};

} // namespace

TEST_P(ShippedConfiguration, StartsCleanlyAndEveryMenuItemLeadsSomewhere) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    Application::Options o;
    o.configPath = QStringLiteral(QUADROBOT_SOURCE_DIR "/config/") + QLatin1String(GetParam());
    o.logDir = dir.path();
    o.pluginDirs = {QStringLiteral(QUADROBOT_PLUGIN_DIR)};
    Application app(o);
    QString fatal;
    ASSERT_TRUE(app.start(&fatal)) << fatal.toStdString();
    EXPECT_FALSE(app.usingSafeConfig());
    EXPECT_TRUE(app.problems().isEmpty()) << app.problems().join('\n').toStdString();
    const QStringList screens = app.navigator()->screenIds();
    for (const char *id : {"main", "confirm", "body", "keyboard"})
        EXPECT_TRUE(screens.contains(QLatin1String(id))) << id;
    const auto list = loadItemList(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/lists/main.xml"));
    ASSERT_TRUE(list.list);
    EXPECT_EQ(list.list->items.at(11).name, "Call nurse") << "cell 12 of the thesis task";
    expectTargetsExist(list.list->items, screens);
    const auto body = loadItemList(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/lists/bodymap.xml"));
    ASSERT_TRUE(body.list);
    expectTargetsExist(body.list->items, screens);
}

INSTANTIATE_TEST_SUITE_P(Config, ShippedConfiguration, testing::Values("quadrobot.xml", "demo.xml"));
