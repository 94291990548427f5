// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/screen.h"

#include <QAbstractListModel>
#include <QList>
#include <QStringList>

namespace quadrobot {

/// The items of one (sub-)list, with named roles for QML.
class ItemListModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Role { NameRole = Qt::UserRole + 1, ImageRole, IsBackRole, HasChildrenRole, NextRole,
                XRole, YRole, WidthRole, HeightRole };
    using QAbstractListModel::QAbstractListModel;

    void setItems(QList<ListItem> items);
    const QList<ListItem> &items() const { return m_items; }

    int rowCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QHash<int, QByteArray> roleNames() const override;

private:
    QList<ListItem> m_items;
};

/// Thesis 3.5.13: a grid of equal cells (name + image). Selecting an item opens its sub-list
/// or its next screen; a sub-list ends with a Back item. Rows/columns come from the list
/// file, the screen config, or are computed to be as square as possible.
class ItemSelectorScreen : public Screen {
    Q_OBJECT
    Q_PROPERTY(QObject *model READ model CONSTANT)
    Q_PROPERTY(int rows READ rows NOTIFY layoutChanged)
    Q_PROPERTY(int columns READ columns NOTIFY layoutChanged)
    Q_PROPERTY(QString title READ title NOTIFY layoutChanged)
    Q_PROPERTY(QStringList path READ path NOTIFY layoutChanged)
public:
    ItemSelectorScreen(const ScreenConfig &config, ItemList list, QObject *parent = nullptr);

    QObject *model() { return &m_model; }
    /// The items shown now (the opened sub-list, or the top level).
    const QList<ListItem> &items() const { return m_model.items(); }
    /// The whole list as loaded.
    const ItemList &list() const { return m_list; }
    int rows() const { return m_rows; }
    int columns() const { return m_columns; }
    QString title() const;
    QStringList path() const;

    int count() const override { return m_model.rowCount(); }
    QString itemName(int index) const override;
    QUrl viewSource() const override;
    void shown() override;
    /// Row scanning: one scan row per grid row.
    QList<int> scanRowStarts() const override;
    /// An item's own dwell="ms" attribute, else the screen's.
    int itemDwellMs(int index, int base) const override;
    /// Undo: the opened sub-list path and the current item.
    QVariant saveState() const override;
    void restoreState(const QVariant &state) override;

    /// The grid size for \a n items: the configured one, or ceil(sqrt(n)) columns.
    static std::pair<int, int> gridFor(int n, int rows, int columns);

signals:
    void layoutChanged();

protected:
    void activate(int index) override;
    QJsonObject eventContext() const override;

private:
    void showLevel();

    ItemList m_list;
    QList<int> m_stack; ///< indices of the opened parent items, outermost first
    ItemListModel m_model;
    int m_rows = 1;
    int m_columns = 1;
};

} // namespace quadrobot
