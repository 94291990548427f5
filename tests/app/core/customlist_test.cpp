// SPDX-License-Identifier: GPL-3.0-or-later
// CustomList (thesis 3.5.15): the shipped body map and its validation.
#include "quadrobot/core/customlist.h"

#include "qt_test_env.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {
const QString kBodyMap = QStringLiteral(QUADROBOT_SOURCE_DIR "/config/lists/bodymap.xml");
}

TEST(CustomListScreen, TheShippedBodyMapLoadsAndEveryRegionLiesOnTheDrawing) {
    const auto loaded = loadItemList(kBodyMap);
    ASSERT_TRUE(loaded.list) << loaded.errors.first().toString().toStdString();
    EXPECT_TRUE(QFileInfo::exists(loaded.list->background));
    EXPECT_TRUE(loaded.list->background.endsWith(QStringLiteral("bodymap.svg")));
    EXPECT_TRUE(CustomListScreen::validate(*loaded.list).isEmpty());
    QStringList names;
    for (const ListItem &item : loaded.list->items) {
        names.append(item.name);
        EXPECT_LE(item.properties.value("x").toDouble() + item.properties.value("width").toDouble(),
                  1.0) << item.name.toStdString();
        EXPECT_LE(item.properties.value("y").toDouble() + item.properties.value("height").toDouble(),
                  1.0) << item.name.toStdString();
    }
    for (const char *part : {"Head", "Chest", "Stomach", "Right arm", "Left leg", "Right foot"})
        EXPECT_TRUE(names.contains(QLatin1String(part))) << part;
}

TEST(CustomListScreen, IsCreatedFromTheConfigurationAndPresentsTheBackground) {
    testing_env::ensureApp();
    ScreenConfig c;
    c.id = QStringLiteral("body");
    c.type = QStringLiteral("CustomList");
    c.properties.insert(QStringLiteral("list"), kBodyMap);
    QString error;
    auto screen = ScreenRegistry::create(c, AppConfig{}, &error);
    ASSERT_TRUE(screen) << error.toStdString();
    auto *body = qobject_cast<CustomListScreen *>(screen.get());
    ASSERT_NE(body, nullptr);
    EXPECT_TRUE(body->background().startsWith(QStringLiteral("file://")));
    EXPECT_EQ(body->viewSource().toString(), "qrc:/qml/CustomList.qml");
    EXPECT_EQ(body->title(), "Where does it hurt?");
    body->enter();
    body->moveForward();
    EXPECT_EQ(body->currentName(), "Neck");
}

TEST(CustomListScreen, ARegionWithoutAPositionIsReportedWithItsLine) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.xml"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("<list>\n  <item name=\"Head\" x=\"0.1\" y=\"0.1\" width=\"0.2\" height=\"0.2\"/>\n"
            "  <item name=\"Arm\" x=\"1.7\" y=\"0.1\" width=\"0.2\"/>\n</list>\n");
    f.close();
    ScreenConfig c;
    c.id = QStringLiteral("body");
    c.type = QStringLiteral("CustomList");
    c.properties.insert(QStringLiteral("list"), path);
    QString error;
    EXPECT_FALSE(ScreenRegistry::create(c, AppConfig{}, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("bad.xml:3:"))) << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("\"Arm\" needs x")));
    EXPECT_TRUE(error.contains(QStringLiteral("\"Arm\" needs height")));
}
