// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/settings/layoutmodel.h"

#include <QPointer>
#include <QSet>
#include <QWidget>

namespace quadrobot::settings {

/// The keyboard layout editor's key grid (issue 7, thesis 3.5.16): the rows and keys of a
/// LayoutModel drawn as the TextInput screen draws them — every key of a row equally wide,
/// Delete, Clear and Exit in the app's red — with the key being edited in the patient's
/// yellow highlight and keys with a problem framed in dark red.
///
/// Keyboard: arrows choose the key (Home/End: first/last of the row); Ctrl+Left/Right move
/// it within its row, Ctrl+Up/Down into the row above/below; Ctrl+Shift+Up/Down move the
/// whole row; Insert adds a key after the current one, Ctrl+Insert a new row below; Delete
/// removes the key (a row without keys goes too). Mouse: click chooses a key; dragging a key
/// onto another one puts it there.
class KeyboardCanvas : public QWidget {
    Q_OBJECT
public:
    explicit KeyboardCanvas(QWidget *parent = nullptr);

    void setModel(LayoutModel *model);
    LayoutModel *model() const { return m_model; }
    int currentRow() const { return m_row; }
    int currentColumn() const { return m_column; }
    /// Chooses a key (clamped to the layout) and emits currentChanged.
    void setCurrent(int row, int column);
    /// Keys to frame as having a problem (row, column), and whether the app appends Delete.
    void setProblems(const QSet<QPair<int, int>> &keys, bool deleteAdded);
    /// Where key (row, column) is drawn, in widget pixels (for the tests and the mouse).
    QRect keyRect(int row, int column) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void currentChanged(int row, int column);
    /// A new key was inserted: the page puts the focus on its characters.
    void keyInserted(int row, int column);

protected:
    void paintEvent(QPaintEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    /// Keys drawn in \a row: the model's, plus the Delete key the app appends to the last
    /// row of a layout that has none (drawn dashed).
    int shownKeys(int row) const;
    QPair<int, int> keyAt(QPoint point) const;
    void clampCurrent();

    QPointer<LayoutModel> m_model;
    int m_row = 0;
    int m_column = 0;
    QSet<QPair<int, int>> m_problemKeys;
    bool m_deleteAdded = false;
    QPair<int, int> m_pressed{-1, -1};
};

} // namespace quadrobot::settings
