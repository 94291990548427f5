// SPDX-License-Identifier: GPL-3.0-or-later
// ObjectSelector (thesis 3.5.14) over a model the test fills at run time, as the
// ObjectHandler will.
#include "quadrobot/core/objectselector.h"

#include "qt_test_env.h"
#include "quadrobot/plugin/eventlog.h"

#include <QJsonObject>
#include <QSignalSpy>
#include <QStandardItemModel>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {

constexpr int kNameRole = Qt::UserRole + 1;
constexpr int kImageRole = Qt::UserRole + 2;

QStandardItemModel *objectModel(QObject *parent) {
    auto *m = new QStandardItemModel(parent);
    m->setItemRoleNames({{kNameRole, "name"}, {kImageRole, "image"}});
    return m;
}

void addObject(QStandardItemModel *m, const QString &name) {
    auto *item = new QStandardItem;
    item->setData(name, kNameRole);
    item->setData(QString(), kImageRole);
    m->appendRow(item);
}

ScreenConfig objectsConfig() {
    ScreenConfig c;
    c.id = QStringLiteral("objects");
    c.type = QStringLiteral("ObjectSelector");
    c.properties.insert(QStringLiteral("next"), QStringLiteral("confirm"));
    return c;
}

} // namespace

TEST(ObjectSelectorScreen, FollowsTheModelAsObjectsAppearAndDisappear) {
    testing_env::ensureApp();
    QObject owner;
    auto *model = objectModel(&owner);
    ObjectSelectorScreen s(objectsConfig());
    s.setModel(model);
    s.enter();
    EXPECT_EQ(s.count(), 0);
    QSignalSpy counts(&s, &Screen::countChanged);
    for (const char *name : {"cup", "bottle", "book", "phone", "apple"})
        addObject(model, QLatin1String(name));
    EXPECT_EQ(s.count(), 5);
    EXPECT_GE(counts.count(), 5);
    EXPECT_EQ(s.columns(), 3);
    EXPECT_EQ(s.rows(), 2);
    s.moveBackward();
    EXPECT_EQ(s.currentName(), "apple") << "circular";
    model->removeRows(2, 3); // three objects were taken away
    EXPECT_EQ(s.count(), 2);
    EXPECT_EQ(s.currentIndex(), 1) << "the highlight stays on an existing object";
}

TEST(ObjectSelectorScreen, SelectingAnObjectRecordsItAndOpensTheNextScreen) {
    testing_env::ensureApp();
    QObject owner;
    auto *model = objectModel(&owner);
    addObject(model, QStringLiteral("cup"));
    addObject(model, QStringLiteral("bottle"));
    ObjectSelectorScreen s(objectsConfig());
    s.setModel(model);
    s.enter();
    QList<QJsonObject> events;
    const int obs = EventLog::addObserver([&](const QJsonObject &e) {
        if (e.value("type").toString() == QLatin1String("object_selected"))
            events.append(e);
    });
    QSignalSpy chosen(&s, &ObjectSelectorScreen::objectSelected);
    QSignalSpy nav(&s, &Screen::navigateTo);
    s.moveForward();
    s.selectCurrent();
    EventLog::removeObserver(obs);
    ASSERT_EQ(chosen.count(), 1);
    EXPECT_EQ(chosen.at(0).at(0).toInt(), 1);
    EXPECT_EQ(chosen.at(0).at(1).toString(), "bottle");
    ASSERT_EQ(events.size(), 1);
    EXPECT_EQ(events[0].value("item").toString(), "bottle");
    ASSERT_EQ(nav.count(), 1);
    EXPECT_EQ(nav.at(0).at(0).toString(), "confirm");
}

TEST(ObjectSelectorScreen, AModelWithOnlyTheDisplayRoleWorks) {
    testing_env::ensureApp();
    QStandardItemModel model;
    model.appendRow(new QStandardItem(QStringLiteral("spoon")));
    ObjectSelectorScreen s(objectsConfig());
    s.setModel(&model);
    EXPECT_EQ(s.itemName(0), "spoon");
}
