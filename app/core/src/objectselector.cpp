// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/objectselector.h"

#include "quadrobot/core/itemselector.h"
#include "quadrobot/plugin/eventlog.h"

#include <QJsonObject>
#include <QUrl>

namespace quadrobot {

ObjectSelectorScreen::ObjectSelectorScreen(const ScreenConfig &config, QObject *parent)
    : Screen(config, parent) {
    connect(this, &Screen::currentIndexChanged, this, &ObjectSelectorScreen::publishCurrentRow);
}

void ObjectSelectorScreen::publishCurrentRow() {
    QAbstractItemModel *model = m_model.data();
    if (model && model->metaObject()->indexOfProperty("currentRow") >= 0)
        model->setProperty("currentRow", count() > 0 ? currentIndex() : -1);
}

void ObjectSelectorScreen::setModel(QAbstractItemModel *model) {
    if (QAbstractItemModel *old = m_model.data())
        disconnect(old, nullptr, this, nullptr);
    m_model = model;
    if (model) {
        connect(model, &QAbstractItemModel::rowsInserted, this, &ObjectSelectorScreen::modelRowsChanged);
        connect(model, &QAbstractItemModel::rowsRemoved, this, &ObjectSelectorScreen::modelRowsChanged);
        connect(model, &QAbstractItemModel::modelReset, this, &ObjectSelectorScreen::modelRowsChanged);
        connect(model, &QAbstractItemModel::layoutChanged, this, &ObjectSelectorScreen::modelRowsChanged);
        connect(model, &QAbstractItemModel::dataChanged, this,
                &ObjectSelectorScreen::currentIndexChanged);
    }
    emit modelChanged();
    modelRowsChanged();
    publishCurrentRow();
}

void ObjectSelectorScreen::modelRowsChanged() {
    const auto [r, c] = ItemSelectorScreen::gridFor(count(), 0, 0);
    m_rows = r;
    m_columns = c;
    emit countChanged();
    emit layoutChanged();
    // Objects come and go while the patient looks: keep the highlight inside the list.
    if (currentIndex() >= count())
        resetCurrent(std::max(0, count() - 1));
    publishCurrentRow(); // the first objects arrive while the highlight already sits on 0
}

int ObjectSelectorScreen::roleOf(const QByteArray &name) const {
    const QAbstractItemModel *model = m_model.data();
    if (!model)
        return -1;
    const auto roles = model->roleNames();
    for (auto it = roles.begin(); it != roles.end(); ++it) {
        if (it.value() == name)
            return it.key();
    }
    return name == "name" ? Qt::DisplayRole : -1;
}

QString ObjectSelectorScreen::title() const {
    return config().properties.value(QStringLiteral("title"));
}

int ObjectSelectorScreen::count() const {
    const QAbstractItemModel *model = m_model.data();
    return model ? model->rowCount() : 0;
}

QString ObjectSelectorScreen::itemName(int index) const {
    const QAbstractItemModel *model = m_model.data();
    if (!model || index < 0 || index >= model->rowCount())
        return {};
    return model->data(model->index(index, 0), roleOf("name")).toString();
}

QUrl ObjectSelectorScreen::viewSource() const {
    return QUrl(QStringLiteral("qrc:/qml/ObjectSelector.qml"));
}

void ObjectSelectorScreen::shown() { resetCurrent(0); }

QList<int> ObjectSelectorScreen::scanRowStarts() const {
    QList<int> starts;
    for (int i = 0; i < count(); i += std::max(1, m_columns))
        starts.append(i);
    return starts;
}

void ObjectSelectorScreen::activate(int index) {
    const QString name = itemName(index);
    EventLog::record(QStringLiteral("object_selected"),
                     {{QStringLiteral("screen"), screenId()},
                      {QStringLiteral("row"), index},
                      {QStringLiteral("item"), name}});
    emit objectSelected(index, name);
    const QString next = config().properties.value(QStringLiteral("next"));
    if (!next.isEmpty())
        emit navigateTo(next);
}

namespace {
const bool kRegistered = ScreenRegistry::registerType(
    QStringLiteral("ObjectSelector"),
    [](const ScreenConfig &config, const AppConfig &, QString *) -> std::unique_ptr<Screen> {
        return std::make_unique<ObjectSelectorScreen>(config);
    });
} // namespace

} // namespace quadrobot
