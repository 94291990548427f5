// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/accessmethods.h"
#include "quadrobot/core/config.h"

#include <QObject>
#include <QPointF>
#include <QString>
#include <QUrl>

#include <functional>
#include <map>
#include <memory>
#include <optional>

namespace quadrobot {

/// A screen's logic (thesis 3.5.12-3.5.17). The fuser is connected to its slots while it is
/// current; its QML view (viewSource()) only presents the properties. Navigation is a
/// circular list: forward past the last item returns to the first.
class Screen : public QObject {
    Q_OBJECT
    Q_PROPERTY(QString screenId READ screenId CONSTANT)
    Q_PROPERTY(QString screenType READ screenType CONSTANT)
    Q_PROPERTY(int currentIndex READ currentIndex WRITE setCurrentIndex NOTIFY currentIndexChanged)
    Q_PROPERTY(int count READ count NOTIFY countChanged)
    Q_PROPERTY(QString currentName READ currentName NOTIFY currentIndexChanged)
    /// Dwell, scanning and undo state for the view (AccessMethods).
    Q_PROPERTY(QObject *access READ accessObject CONSTANT)
public:
    explicit Screen(const ScreenConfig &config, QObject *parent = nullptr);
    ~Screen() override;

    QString screenId() const { return m_config.id; }
    QString screenType() const { return m_config.type; }
    const ScreenConfig &config() const { return m_config; }

    int currentIndex() const { return m_current; }
    /// Makes \a index current (clamped to the items) and records item_current.
    Q_INVOKABLE void setCurrentIndex(int index);
    virtual int count() const = 0;
    /// Display name of an item, used in events and spoken labels.
    virtual QString itemName(int index) const = 0;
    QString currentName() const { return itemName(m_current); }

    /// The QML file that presents this screen.
    virtual QUrl viewSource() const = 0;

    /// Called when the screen becomes current.
    virtual void shown() {}
    /// What the Navigator calls: resets the access methods, then shown().
    void enter();

    AccessMethods *access() const { return m_access.get(); }
    QObject *accessObject() const { return m_access.get(); }
    /// The view reports the item under the pointer (-1: none) at \a point (screen pixels):
    /// it becomes current, and with dwell on it is selected after the dwell time.
    Q_INVOKABLE void pointerOver(int index, QPointF point);

    /// First index of every scan row, ascending (row/column scanning); empty: no rows.
    virtual QList<int> scanRowStarts() const { return {}; }
    /// Dwell time of item \a index in ms given the screen's \a base time.
    virtual int itemDwellMs(int index, int base) const;
    /// State before a selection, for undo; restoreState() puts it back.
    virtual QVariant saveState() const { return currentIndex(); }
    virtual void restoreState(const QVariant &state) { resetCurrent(state.toInt()); }

public slots:
    virtual void moveForward();
    virtual void moveBackward();
    virtual void selectCurrent();
    /// Screen coordinates in pixels; the view finds the item under the point (cursorMoved).
    virtual void cursorCoordinates(QPointF point);

signals:
    void currentIndexChanged();
    void countChanged();
    /// The view maps the point to an item and calls setCurrentIndex().
    void cursorMoved(QPointF point);
    /// Asks the navigator to show another screen ("@back" for the previous one).
    void navigateTo(const QString &screenId);
    void itemSelected(int index, const QString &name);

protected:
    /// What selecting item \a index does (after item_selected has been recorded).
    virtual void activate(int index) = 0;
    /// Resets the current index without an item_current event (e.g. a new list).
    void resetCurrent(int index);
    /// Extra fields for item events (list path, question...).
    virtual QJsonObject eventContext() const;

private:
    ScreenConfig m_config;
    int m_current = 0;
    std::unique_ptr<AccessMethods> m_access;
    bool m_navigated = false; ///< navigateTo was emitted during the last activate()
};

/// The item list named by a screen's `list` attribute (resolved against the configuration
/// folder), for screen types that show a list. Warnings (a missing image, an unknown element)
/// are logged; nullopt and *error (every problem, one per line, with file:line:column) when the
/// attribute is missing or the list is unusable.
std::optional<ItemList> loadScreenList(const ScreenConfig &config, const AppConfig &app,
                                       QString *error);

/// Screen types by name. Each screen registers itself from its own .cpp file, so a new type
/// needs no change here (QUADROBOT_REGISTER_SCREEN).
class ScreenRegistry {
public:
    using Factory = std::function<std::unique_ptr<Screen>(const ScreenConfig &, const AppConfig &,
                                                          QString *error)>;
    static bool registerType(const QString &type, Factory factory);
    static QStringList types();
    /// nullptr and *error when the type is unknown or the screen's files are unusable.
    static std::unique_ptr<Screen> create(const ScreenConfig &config, const AppConfig &app,
                                          QString *error);
};

} // namespace quadrobot
