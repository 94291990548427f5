// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QModelIndex>
#include <QPixmap>
#include <QRectF>
#include <QWidget>

namespace quadrobot::settings {

class ListModel;

/// The custom list editor (issue 7; thesis 3.5.15, the body map): the top-level items of a
/// list drawn as regions over the list's background image. x, y, width and height are
/// fractions (0..1) of the image, as CustomList reads them.
///
/// Keyboard: PageUp/PageDown choose the region, arrows move it, Shift+arrows resize it, by
/// kStep each; an item without a position gets a default region with Insert. Mouse: drag a
/// region to move it, drag its lower-right corner to resize it.
class RegionCanvas : public QWidget {
    Q_OBJECT
public:
    /// 1 % of the image: fine enough for a hand or a foot on a body map, and a region
    /// still crosses the whole image in 100 presses.
    static constexpr double kStep = 0.01;
    /// The smallest region: 2 % of the image is about the size of a fingertip on the
    /// thesis body map, still selectable by eye-tracker dwell.
    static constexpr double kMinSize = 0.02;

    explicit RegionCanvas(QWidget *parent = nullptr);

    void setList(ListModel *model);
    /// Follows the list editor's current item (top-level items only).
    void setCurrent(const QModelIndex &index);
    QModelIndex current() const;
    /// The region of top-level item \a row in image fractions; null if it has none.
    QRectF region(int row) const;

    QSize sizeHint() const override;

signals:
    void currentChanged(const QModelIndex &index);

protected:
    void paintEvent(QPaintEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    void reloadBackground();
    QRectF imageRect() const; ///< where the image is drawn, in widget pixels
    void setRegion(int row, QRectF r);

    ListModel *m_model = nullptr; ///< not owned; cleared when the model is destroyed
    QPixmap m_background;
    QString m_backgroundPath;
    int m_row = -1;
    enum class Drag { None, Move, Resize } m_drag = Drag::None;
    QPointF m_dragStart;
    QRectF m_dragRegion;
};

} // namespace quadrobot::settings
