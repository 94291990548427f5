// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/screen.h"

#include <QAbstractItemModel>
#include <QPointer>

namespace quadrobot {

/// Thesis 3.5.14: an ItemSelector over a model fed at run time (the ObjectHandler's list of
/// detected objects). Any QAbstractItemModel with the roles "name" (and optionally "image")
/// works; the grid follows the model as rows come and go. A model with a writable int
/// property `currentRow` is told the current row (the ObjectHandler's projector highlights
/// that object); a QString property `notice` is shown under the grid.
///   <screen id="objects" type="ObjectSelector" next="confirm"/>
class ObjectSelectorScreen : public Screen {
    Q_OBJECT
    Q_PROPERTY(QObject *model READ modelObject NOTIFY modelChanged)
    Q_PROPERTY(int rows READ rows NOTIFY layoutChanged)
    Q_PROPERTY(int columns READ columns NOTIFY layoutChanged)
    Q_PROPERTY(QString title READ title CONSTANT)
public:
    explicit ObjectSelectorScreen(const ScreenConfig &config, QObject *parent = nullptr);

    /// The model to present (not owned; nullptr: no objects).
    void setModel(QAbstractItemModel *model);
    QAbstractItemModel *model() const { return m_model; }
    QObject *modelObject() const { return m_model; }
    int rows() const { return m_rows; }
    int columns() const { return m_columns; }
    QString title() const;

    int count() const override;
    QString itemName(int index) const override;
    QUrl viewSource() const override;
    void shown() override;
    QList<int> scanRowStarts() const override;

signals:
    void modelChanged();
    void layoutChanged();
    /// The patient chose model row \a row (for the projector highlight, a robot arm...).
    void objectSelected(int row, const QString &name);

protected:
    void activate(int index) override;

private:
    void modelRowsChanged();
    void publishCurrentRow();
    int roleOf(const QByteArray &name) const;

    QPointer<QAbstractItemModel> m_model;
    int m_rows = 1;
    int m_columns = 1;
};

} // namespace quadrobot
