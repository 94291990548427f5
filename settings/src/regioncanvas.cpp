// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/regioncanvas.h"

#include "quadrobot/settings/listmodel.h"

#include <QDir>
#include <QFileInfo>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QSvgRenderer>

#include <cmath>

namespace quadrobot::settings {
namespace {

// Corner handle for resizing with the mouse, in widget pixels: a comfortable target.
constexpr double kHandlePx = 14.0;

QString fraction(double v) {
    // Three decimals are 0.1 % of the image: finer than anyone places a region.
    return QString::number(std::round(v * 1000.0) / 1000.0, 'g', 4);
}

} // namespace

RegionCanvas::RegionCanvas(QWidget *parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setObjectName(QStringLiteral("regionCanvas"));
    setAccessibleName(tr("Regions over the background image"));
    setMinimumSize(200, 200);
}

QSize RegionCanvas::sizeHint() const { return {320, 360}; }

void RegionCanvas::setList(ListModel *model) {
    if (m_model)
        disconnect(m_model, nullptr, this, nullptr);
    m_model = model;
    m_row = model && model->rowCount() > 0 ? 0 : -1;
    if (model) {
        connect(model, &QObject::destroyed, this, [this] {
            m_model = nullptr;
            m_row = -1;
        });
        connect(model, &ListModel::modifiedChanged, this, [this] {
            reloadBackground();
            update();
        });
        connect(model, &QAbstractItemModel::dataChanged, this, [this] { update(); });
        connect(model, &QAbstractItemModel::modelReset, this, [this] { update(); });
    }
    reloadBackground();
    update();
}

void RegionCanvas::reloadBackground() {
    const QString value = m_model ? m_model->listAttribute(QStringLiteral("background")) : QString();
    QString path = value;
    if (!value.isEmpty() && !QDir::isAbsolutePath(value) && m_model)
        path = QDir(QFileInfo(m_model->path()).absolutePath()).absoluteFilePath(value);
    if (path == m_backgroundPath)
        return;
    m_backgroundPath = path;
    m_background = {};
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        // Rendered once at a size that stays sharp in the canvas.
        QSvgRenderer svg(path);
        if (svg.isValid()) {
            QSize size = svg.defaultSize();
            size.scale(1024, 1024, Qt::KeepAspectRatio);
            QPixmap pm(size);
            pm.fill(Qt::white);
            QPainter p(&pm);
            svg.render(&p);
            m_background = pm;
        }
    } else if (!path.isEmpty()) {
        m_background.load(path);
    }
}

void RegionCanvas::setCurrent(const QModelIndex &index) {
    if (!index.isValid() || index.parent().isValid() || index.row() == m_row)
        return;
    m_row = index.row();
    update();
}

QModelIndex RegionCanvas::current() const {
    return m_model && m_row >= 0 ? m_model->index(m_row, 0) : QModelIndex();
}

QRectF RegionCanvas::region(int row) const {
    if (!m_model)
        return {};
    const XmlNode *n = m_model->node(m_model->index(row, 0));
    if (!n || !n->hasAttribute(QStringLiteral("x")))
        return {};
    return {n->attribute(QStringLiteral("x")).toDouble(), n->attribute(QStringLiteral("y")).toDouble(),
            n->attribute(QStringLiteral("width")).toDouble(),
            n->attribute(QStringLiteral("height")).toDouble()};
}

void RegionCanvas::setRegion(int row, QRectF r) {
    if (!m_model)
        return;
    // Keep the region inside the image and no smaller than kMinSize.
    r.setWidth(std::clamp(r.width(), kMinSize, 1.0));
    r.setHeight(std::clamp(r.height(), kMinSize, 1.0));
    r.moveLeft(std::clamp(r.left(), 0.0, 1.0 - r.width()));
    r.moveTop(std::clamp(r.top(), 0.0, 1.0 - r.height()));
    const QModelIndex i = m_model->index(row, 0);
    m_model->setItemAttribute(i, QStringLiteral("x"), fraction(r.x()));
    m_model->setItemAttribute(i, QStringLiteral("y"), fraction(r.y()));
    m_model->setItemAttribute(i, QStringLiteral("width"), fraction(r.width()));
    m_model->setItemAttribute(i, QStringLiteral("height"), fraction(r.height()));
    update();
}

QRectF RegionCanvas::imageRect() const {
    QSizeF size = m_background.isNull() ? QSizeF(3, 4) : QSizeF(m_background.size());
    size.scale(QSizeF(width() - 2, height() - 2), Qt::KeepAspectRatio);
    return {QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size};
}

void RegionCanvas::paintEvent(QPaintEvent *) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF img = imageRect();
    if (m_background.isNull()) {
        p.setPen(palette().text().color());
        p.drawRect(img);
        p.drawText(img, Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Set a background image for the list to place its items over it."));
    } else {
        p.drawPixmap(img, m_background, m_background.rect());
    }
    if (!m_model)
        return;
    for (int row = 0; row < m_model->rowCount(); ++row) {
        const QRectF r = region(row);
        if (r.isNull())
            continue;
        const QRectF px(img.x() + r.x() * img.width(), img.y() + r.y() * img.height(),
                        r.width() * img.width(), r.height() * img.height());
        const bool current = row == m_row;
        // The current region as the patient sees it: the yellow highlight; others thin blue.
        p.setPen(QPen(current ? QColor(0xff, 0xd4, 0x00) : QColor(0x00, 0x4a, 0xad),
                      current ? 5 : 2));
        p.setBrush(current ? QColor(255, 212, 0, 60) : QColor(0, 74, 173, 30));
        p.drawRect(px);
        if (current)
            p.fillRect(QRectF(px.bottomRight() - QPointF(kHandlePx, kHandlePx), QSizeF(kHandlePx, kHandlePx)),
                       QColor(0x00, 0x00, 0x00));
        p.setPen(Qt::black);
        p.drawText(px.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                   m_model->index(row, 0).data().toString());
    }
    if (hasFocus()) {
        p.setPen(QPen(palette().highlight().color(), 3, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(rect().adjusted(1, 1, -2, -2));
    }
}

void RegionCanvas::keyPressEvent(QKeyEvent *event) {
    if (!m_model || m_model->rowCount() == 0) {
        QWidget::keyPressEvent(event);
        return;
    }
    const int rows = m_model->rowCount();
    if (event->key() == Qt::Key_PageDown || event->key() == Qt::Key_PageUp) {
        m_row = (m_row + (event->key() == Qt::Key_PageDown ? 1 : rows - 1)) % rows;
        update();
        emit currentChanged(current());
        return;
    }
    if (m_row < 0) {
        QWidget::keyPressEvent(event);
        return;
    }
    QRectF r = region(m_row);
    if (event->key() == Qt::Key_Insert && r.isNull()) {
        // A quarter of the image in the middle: easy to see, then moved into place.
        setRegion(m_row, QRectF(0.375, 0.375, 0.25, 0.25));
        return;
    }
    if (r.isNull()) {
        QWidget::keyPressEvent(event);
        return;
    }
    const bool resize = event->modifiers() & Qt::ShiftModifier;
    double dx = 0;
    double dy = 0;
    switch (event->key()) {
    case Qt::Key_Left: dx = -kStep; break;
    case Qt::Key_Right: dx = kStep; break;
    case Qt::Key_Up: dy = -kStep; break;
    case Qt::Key_Down: dy = kStep; break;
    default: QWidget::keyPressEvent(event); return;
    }
    if (resize)
        r.setSize(r.size() + QSizeF(dx, dy));
    else
        r.translate(dx, dy);
    setRegion(m_row, r);
}

void RegionCanvas::mousePressEvent(QMouseEvent *event) {
    if (!m_model)
        return;
    const QRectF img = imageRect();
    const QPointF f((event->position().x() - img.x()) / img.width(),
                    (event->position().y() - img.y()) / img.height());
    // The topmost (last drawn) region under the pointer.
    for (int row = m_model->rowCount() - 1; row >= 0; --row) {
        const QRectF r = region(row);
        if (r.isNull() || !r.contains(f))
            continue;
        m_row = row;
        emit currentChanged(current());
        const QPointF corner(img.x() + r.right() * img.width(), img.y() + r.bottom() * img.height());
        const QPointF d = corner - event->position();
        m_drag = (d.x() >= 0 && d.x() <= kHandlePx && d.y() >= 0 && d.y() <= kHandlePx) ? Drag::Resize
                                                                                      : Drag::Move;
        m_dragStart = f;
        m_dragRegion = r;
        update();
        return;
    }
}

void RegionCanvas::mouseMoveEvent(QMouseEvent *event) {
    if (m_drag == Drag::None || m_row < 0)
        return;
    const QRectF img = imageRect();
    const QPointF f((event->position().x() - img.x()) / img.width(),
                    (event->position().y() - img.y()) / img.height());
    QRectF r = m_dragRegion;
    if (m_drag == Drag::Move)
        r.translate(f - m_dragStart);
    else
        r.setSize(r.size() + QSizeF(f.x() - m_dragStart.x(), f.y() - m_dragStart.y()));
    setRegion(m_row, r);
}

void RegionCanvas::mouseReleaseEvent(QMouseEvent *) { m_drag = Drag::None; }

} // namespace quadrobot::settings
