// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/settings/xmlmerge.h"

#include <QDialog>

class QLabel;
class QPushButton;
class QTableWidget;

namespace quadrobot::settings {

/// Asks the person, field by field, which version to keep where a file was changed both in
/// Settings and on disk (XmlMerge conflicts; issue 7). One row per conflict: the field, the
/// value in Settings, the value on disk. Keyboard: Up/Down choose the row, Left or M takes
/// "yours", Right or T takes "on disk", Space switches; Ctrl+Return (or Alt+M) merges once
/// every row is decided, Escape cancels and nothing changes.
class MergeDialog : public QDialog {
    Q_OBJECT
public:
    /// \a merge is decided in place (XmlMerge::choose) and must outlive the dialog.
    MergeDialog(const QString &fileName, XmlMerge *merge, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }
    QPushButton *mergeButton() const { return m_merge; }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void choose(int row, XmlMerge::Side side);
    void showRow(int row);
    void updateState();

    XmlMerge *m_xmlMerge;
    QTableWidget *m_table = nullptr;
    QLabel *m_remaining = nullptr;
    QPushButton *m_merge = nullptr;
};

} // namespace quadrobot::settings
