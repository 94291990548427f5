// SPDX-License-Identifier: GPL-3.0-or-later
// Qt Quick Test runner: the screens' QML views bound to their real C++ screen objects.
#include "quadrobot/core/itemselector.h"
#include "quadrobot/core/yesnoselector.h"

#include <QQmlContext>
#include <QQmlEngine>
#include <QtQuickTest>

namespace {

/// Lets a QML test build screen objects (JavaScript-owned) with known content.
class ScreenFactory : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// n items "Cell 1".."Cell n"; cell 12 leads to "yesno", cell 2 opens a sub-list.
    Q_INVOKABLE QObject *itemSelector(int n, int rows, int columns) {
        quadrobot::ItemList list;
        list.rows = rows;
        list.columns = columns;
        for (int i = 1; i <= n; ++i) {
            quadrobot::ListItem item;
            item.name = QStringLiteral("Cell %1").arg(i);
            if (i == 12)
                item.next = QStringLiteral("yesno");
            if (i == 2) {
                for (const char *name : {"Juice", "Cola"}) {
                    quadrobot::ListItem child;
                    child.name = QLatin1String(name);
                    item.children.append(child);
                }
                quadrobot::ListItem back;
                back.name = QStringLiteral("Back");
                back.isBack = true;
                item.children.append(back);
            }
            list.items.append(item);
        }
        quadrobot::ScreenConfig config;
        config.id = QStringLiteral("main");
        config.type = QStringLiteral("ItemSelector");
        return new quadrobot::ItemSelectorScreen(config, list);
    }

    Q_INVOKABLE QObject *yesNo(const QString &questions) {
        quadrobot::ScreenConfig config;
        config.id = QStringLiteral("yesno");
        config.type = QStringLiteral("YesNoSelector");
        config.properties.insert(QStringLiteral("questions"), questions);
        return new quadrobot::YesNoScreen(config);
    }
};

class Setup : public QObject {
    Q_OBJECT
public slots:
    void qmlEngineAvailable(QQmlEngine *engine) {
        engine->rootContext()->setContextProperty(QStringLiteral("screens"),
                                                  new ScreenFactory(engine));
    }
};

} // namespace

QUICK_TEST_MAIN_WITH_SETUP(quadrobot_qml, Setup)

#include "tst_main.moc"
