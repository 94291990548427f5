// SPDX-License-Identifier: GPL-3.0-or-later
#include "objectlistmodel.h"

#include <QBuffer>
#include <QColor>

#include <algorithm>

namespace quadrobot::plugins {

ObjectListModel::ObjectListModel(QObject *parent) : QAbstractListModel(parent) {}

int ObjectListModel::rowCount(const QModelIndex &parent) const {
    return parent.isValid() ? 0 : int(m_rows.size());
}

namespace {
QString imageUrl(const QImage &image) {
    if (image.isNull())
        return {};
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return QStringLiteral("data:image/png;base64,") + QString::fromLatin1(png.toBase64());
}
QVector3D toQt(const Eigen::Vector3f &v) { return {v.x(), v.y(), v.z()}; }
} // namespace

QVariant ObjectListModel::data(const QModelIndex &index, int role) const {
    if (!index.isValid() || index.row() < 0 || index.row() >= int(m_rows.size()))
        return {};
    const ObjectEntry &e = m_rows[std::size_t(index.row())];
    const vision::DetectedObject &o = e.object;
    switch (role) {
    case Qt::DisplayRole:
    case NameRole:
        return QString::fromStdString(o.className);
    case IdRole:
        return o.id;
    case ShapeRole:
        return QString::fromLatin1(vision::shapeName(o.shape));
    case ImageRole:
        return imageUrl(e.thumbnail);
    case PoseRole:
        return toQt(o.position);
    case XRole:
        return double(o.position.x());
    case YRole:
        return double(o.position.y());
    case ZRole:
        return double(o.position.z());
    case SizeRole:
        return toQt(o.size);
    case RadiusRole:
        return double(o.radius);
    case ColourRole:
        return QColor(o.colour[0], o.colour[1], o.colour[2]);
    case FitRole:
        return double(o.fitInlierRatio);
    case TablePoseRole:
        return e.tablePosition ? QVariant(toQt(*e.tablePosition)) : QVariant();
    default:
        return {};
    }
}

QHash<int, QByteArray> ObjectListModel::roleNames() const {
    return {{IdRole, "id"},         {NameRole, "name"},     {ShapeRole, "shape"},
            {ImageRole, "image"},   {PoseRole, "pose"},     {XRole, "x"},
            {YRole, "y"},           {ZRole, "z"},           {SizeRole, "size"},
            {RadiusRole, "radius"}, {ColourRole, "colour"}, {FitRole, "fit"},
            {TablePoseRole, "tablePose"}};
}

int ObjectListModel::rowOf(int id) const {
    for (std::size_t i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].object.id == id)
            return int(i);
    return -1;
}

const ObjectEntry *ObjectListModel::entry(int row) const {
    return row >= 0 && row < int(m_rows.size()) ? &m_rows[std::size_t(row)] : nullptr;
}

QVariantMap ObjectListModel::get(int row) const {
    QVariantMap map;
    if (!entry(row))
        return map;
    const auto roles = roleNames();
    for (auto it = roles.begin(); it != roles.end(); ++it)
        if (it.key() != ImageRole) // the picture is for screens, not for logs
            map.insert(QString::fromLatin1(it.value()), data(index(row), it.key()));
    return map;
}

void ObjectListModel::update(std::vector<ObjectEntry> entries) {
    const int before = int(m_rows.size());
    // 1. Rows whose object is gone, from the back so indices stay valid.
    for (int row = int(m_rows.size()) - 1; row >= 0; --row) {
        const int id = m_rows[std::size_t(row)].object.id;
        const bool kept = std::any_of(entries.begin(), entries.end(),
                                      [id](const ObjectEntry &e) { return e.object.id == id; });
        if (!kept) {
            beginRemoveRows({}, row, row);
            m_rows.erase(m_rows.begin() + row);
            endRemoveRows();
        }
    }
    // 2. Known objects change in place; new ones are appended in id order.
    for (auto &e : entries) {
        const int row = rowOf(e.object.id);
        if (row >= 0) {
            m_rows[std::size_t(row)] = std::move(e);
            emit dataChanged(index(row), index(row));
        } else {
            const int at = int(m_rows.size());
            beginInsertRows({}, at, at);
            m_rows.push_back(std::move(e));
            endInsertRows();
        }
    }
    if (int(m_rows.size()) != before)
        emit countChanged();
}

void ObjectListModel::clear() {
    if (m_rows.empty())
        return;
    beginResetModel();
    m_rows.clear();
    endResetModel();
    emit countChanged();
}

void ObjectListModel::setCurrentRow(int row) {
    if (row == m_currentRow)
        return;
    m_currentRow = row;
    emit currentRowChanged(row);
}

void ObjectListModel::setNotice(const QString &notice) {
    if (notice == m_notice)
        return;
    m_notice = notice;
    emit noticeChanged();
}

} // namespace quadrobot::plugins
