// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/itemselector.h"

#include "quadrobot/plugin/eventlog.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QUrl>

#include <QVariantMap>

#include <algorithm>
#include <cmath>

namespace quadrobot {

void ItemListModel::setItems(QList<ListItem> items) {
    beginResetModel();
    m_items = std::move(items);
    endResetModel();
}

int ItemListModel::rowCount(const QModelIndex &parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_items.size());
}

QVariant ItemListModel::data(const QModelIndex &index, int role) const {
    if (!index.isValid() || index.row() >= m_items.size())
        return {};
    const ListItem &item = m_items.at(index.row());
    auto number = [&](const char *key) { return item.properties.value(QLatin1String(key)).toDouble(); };
    switch (role) {
    case Qt::DisplayRole:
    case NameRole:
        return item.name;
    case ImageRole:
        if (item.image.isEmpty())
            return QString();
        return item.image.startsWith(QLatin1String("qrc:"))
                   ? item.image
                   : QUrl::fromLocalFile(item.image).toString();
    case IsBackRole:
        return item.isBack;
    case HasChildrenRole:
        return !item.children.isEmpty();
    case NextRole:
        return item.next;
    case XRole:
        return number("x");
    case YRole:
        return number("y");
    case WidthRole:
        return number("width");
    case HeightRole:
        return number("height");
    default:
        return {};
    }
}

QHash<int, QByteArray> ItemListModel::roleNames() const {
    return {{NameRole, "name"},       {ImageRole, "image"},   {IsBackRole, "isBack"},
            {HasChildrenRole, "hasChildren"}, {NextRole, "next"}, {XRole, "itemX"},
            {YRole, "itemY"},          {WidthRole, "itemWidth"}, {HeightRole, "itemHeight"}};
}

ItemSelectorScreen::ItemSelectorScreen(const ScreenConfig &config, ItemList list, QObject *parent)
    : Screen(config, parent), m_list(std::move(list)) {
    bool ok = false;
    if (const int r = config.properties.value(QStringLiteral("rows")).toInt(&ok); ok && r > 0)
        m_list.rows = r;
    if (const int c = config.properties.value(QStringLiteral("columns")).toInt(&ok); ok && c > 0)
        m_list.columns = c;
    showLevel();
}

std::pair<int, int> ItemSelectorScreen::gridFor(int n, int rows, int columns) {
    n = std::max(n, 1);
    if (rows > 0 && columns > 0 && rows * columns >= n)
        return {rows, columns};
    if (columns > 0)
        return {(n + columns - 1) / columns, columns};
    if (rows > 0)
        return {rows, (n + rows - 1) / rows};
    // As square as possible, wider than tall: screens are landscape.
    const int c = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    return {(n + c - 1) / c, c};
}

void ItemSelectorScreen::showLevel() {
    const QList<ListItem> *items = &m_list.items;
    for (int i : m_stack)
        items = &items->at(i).children;
    m_model.setItems(*items);
    // Only the top level uses the configured grid; a sub-list gets the size that fits it.
    const auto [r, c] = m_stack.isEmpty()
                            ? gridFor(static_cast<int>(items->size()), m_list.rows, m_list.columns)
                            : gridFor(static_cast<int>(items->size()), 0, 0);
    m_rows = r;
    m_columns = c;
    emit countChanged();
    emit layoutChanged();
    resetCurrent(0);
}

QString ItemSelectorScreen::title() const {
    const QStringList p = path();
    return p.isEmpty() ? m_list.title : p.last();
}

QStringList ItemSelectorScreen::path() const {
    QStringList p;
    const QList<ListItem> *items = &m_list.items;
    for (int i : m_stack) {
        p.append(items->at(i).name);
        items = &items->at(i).children;
    }
    return p;
}

QString ItemSelectorScreen::itemName(int index) const {
    const auto &items = m_model.items();
    return index >= 0 && index < items.size() ? items.at(index).name : QString();
}

QUrl ItemSelectorScreen::viewSource() const { return QUrl(QStringLiteral("qrc:/qml/ItemSelector.qml")); }

void ItemSelectorScreen::shown() {
    // Coming back to a menu starts at its top level, first item: predictable for the patient.
    if (!m_stack.isEmpty()) {
        m_stack.clear();
        showLevel();
    } else {
        resetCurrent(0);
    }
}

QList<int> ItemSelectorScreen::scanRowStarts() const {
    QList<int> starts;
    for (int i = 0; i < count(); i += std::max(1, m_columns))
        starts.append(i);
    return starts;
}

int ItemSelectorScreen::itemDwellMs(int index, int base) const {
    const auto &items = m_model.items();
    if (index < 0 || index >= items.size())
        return base;
    bool ok = false;
    const int own = items.at(index).properties.value(QStringLiteral("dwell")).toInt(&ok);
    return ok && own > 0 ? own : base;
}

QVariant ItemSelectorScreen::saveState() const {
    QVariantList stack;
    for (int i : m_stack)
        stack.append(i);
    return QVariantMap{{QStringLiteral("stack"), stack}, {QStringLiteral("current"), currentIndex()}};
}

void ItemSelectorScreen::restoreState(const QVariant &state) {
    const QVariantMap m = state.toMap();
    m_stack.clear();
    for (const QVariant &v : m.value(QStringLiteral("stack")).toList())
        m_stack.append(v.toInt());
    showLevel();
    resetCurrent(std::clamp(m.value(QStringLiteral("current")).toInt(), 0, std::max(0, count() - 1)));
}

QJsonObject ItemSelectorScreen::eventContext() const {
    QJsonObject f;
    const QStringList p = path();
    if (!p.isEmpty())
        f.insert(QStringLiteral("list_path"), QJsonArray::fromStringList(p));
    return f;
}

void ItemSelectorScreen::activate(int index) {
    const ListItem item = m_model.items().at(index);
    if (item.isBack) {
        const int parent = m_stack.takeLast();
        showLevel();
        setCurrentIndex(parent);
        return;
    }
    if (!item.children.isEmpty()) {
        m_stack.append(index);
        showLevel();
        return;
    }
    if (!item.next.isEmpty())
        emit navigateTo(item.next);
}

namespace {

const bool kRegistered = ScreenRegistry::registerType(
    QStringLiteral("ItemSelector"),
    [](const ScreenConfig &config, const AppConfig &app, QString *error) -> std::unique_ptr<Screen> {
        auto list = loadScreenList(config, app, error);
        if (!list)
            return nullptr;
        return std::make_unique<ItemSelectorScreen>(config, *list);
    });

} // namespace

} // namespace quadrobot
