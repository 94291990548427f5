// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/tabletop_detector.h"

#include <QAbstractListModel>
#include <QImage>
#include <QVector3D>

#include <optional>
#include <vector>

namespace quadrobot::plugins {

/// One row of the object list: a tracked object plus a small picture of it.
struct ObjectEntry {
    vision::DetectedObject object;
    QImage thumbnail; ///< the object's pixels cut from the colour image (may be null)
    /// The object's centre in the table frame (TableFrame), m; none while no table plane
    /// is known.
    std::optional<Eigen::Vector3f> tablePosition;
};

/// The current tabletop objects for the ObjectSelector screen (thesis 3.5.14) and the
/// caregiver view. Rows are keyed by track id: an update changes rows in place, removes
/// rows whose object is gone and appends new ones, so the patient's current row stays on
/// the same object while the list refreshes at camera rate.
///
/// Roles (QML names): id (int), name (class or shape, QString), shape (QString),
/// image (data: URL of the thumbnail, or ""), pose (QVector3D, m, camera frame: x right,
/// y down, z forward), x, y, z (double, m), size (QVector3D, m), radius (double, m),
/// colour (QColor), fit (double 0..1), tablePose (QVector3D, m, table frame - see
/// TableFrame; an invalid QVariant while no table plane is known).
class ObjectListModel : public QAbstractListModel {
    Q_OBJECT
    Q_PROPERTY(int count READ rowCount NOTIFY countChanged)
    /// The row the screen shows as current (written by the ObjectSelector screen; the
    /// projector highlights its object). -1: none.
    Q_PROPERTY(int currentRow READ currentRow WRITE setCurrentRow NOTIFY currentRowChanged)
    /// A sentence for the screen about the list's state, e.g. "Projector not calibrated".
    Q_PROPERTY(QString notice READ notice NOTIFY noticeChanged)
public:
    enum Role {
        IdRole = Qt::UserRole + 1,
        NameRole,
        ShapeRole,
        ImageRole,
        PoseRole,
        XRole,
        YRole,
        ZRole,
        SizeRole,
        RadiusRole,
        ColourRole,
        FitRole,
        TablePoseRole,
    };

    explicit ObjectListModel(QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QHash<int, QByteArray> roleNames() const override;

    /// Replaces the list by \a entries (matched to rows by id; see class comment).
    void update(std::vector<ObjectEntry> entries);
    void clear();

    /// Row of track \a id, or -1.
    int rowOf(int id) const;
    const ObjectEntry *entry(int row) const;
    /// The row as a map with the role names as keys (for logs and external systems).
    Q_INVOKABLE QVariantMap get(int row) const;

    int currentRow() const { return m_currentRow; }
    void setCurrentRow(int row);
    QString notice() const { return m_notice; }
    void setNotice(const QString &notice);

signals:
    void countChanged();
    void currentRowChanged(int row);
    void noticeChanged();

private:
    std::vector<ObjectEntry> m_rows;
    int m_currentRow = -1;
    QString m_notice;
};

} // namespace quadrobot::plugins
