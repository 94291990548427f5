// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/keyboardcanvas.h"

#include "quadrobot/settings/patientcolours.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cstdlib>

namespace quadrobot::settings {
namespace {

using namespace patientcolours;
// The editor's own marks: the dark red of the field messages (8:1 on the light keys) and a
// white dashed frame while the grid has the keyboard focus (visible on the dark background).
const QColor kProblem(0xa0, 0x00, 0x00);
// Gap between keys and rows, as the QML keyboard's 4 px margins on each side.
constexpr int kGapPx = 8;
// A key smaller than this cannot show a two-letter label at a readable size.
constexpr int kMinKeyPx = 36;

bool isDestructive(const LayoutKey &k) {
    return k.action == QLatin1String("delete") || k.action == QLatin1String("clear") ||
           k.action == QLatin1String("exit");
}

} // namespace

KeyboardCanvas::KeyboardCanvas(QWidget *parent) : QWidget(parent) {
    setObjectName(QStringLiteral("keyboardCanvas"));
    setAccessibleName(tr("Keyboard keys"));
    setFocusPolicy(Qt::StrongFocus);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void KeyboardCanvas::setModel(LayoutModel *model) {
    if (m_model)
        disconnect(m_model, nullptr, this, nullptr);
    m_model = model;
    m_problemKeys.clear();
    m_deleteAdded = false;
    if (m_model)
        connect(m_model, &LayoutModel::changed, this, [this] {
            clampCurrent();
            update();
        });
    m_row = 0;
    m_column = 0;
    clampCurrent();
    update();
    emit currentChanged(m_row, m_column);
}

void KeyboardCanvas::clampCurrent() {
    const int rows = m_model ? m_model->rowCount() : 0;
    m_row = rows ? std::clamp(m_row, 0, rows - 1) : 0;
    const int keys = m_model ? m_model->keyCount(m_row) : 0;
    m_column = keys ? std::clamp(m_column, 0, keys - 1) : 0;
}

void KeyboardCanvas::setCurrent(int row, int column) {
    m_row = row;
    m_column = column;
    clampCurrent();
    update();
    emit currentChanged(m_row, m_column);
}

void KeyboardCanvas::setProblems(const QSet<QPair<int, int>> &keys, bool deleteAdded) {
    m_problemKeys = keys;
    m_deleteAdded = deleteAdded;
    update();
}

int KeyboardCanvas::shownKeys(int row) const {
    if (!m_model)
        return 0;
    const bool last = row == m_model->rowCount() - 1;
    return m_model->keyCount(row) + (last && m_deleteAdded ? 1 : 0);
}

QRect KeyboardCanvas::keyRect(int row, int column) const {
    const int rows = m_model ? m_model->rowCount() : 0;
    const int keys = shownKeys(row);
    if (row < 0 || row >= rows || column < 0 || column >= keys)
        return {};
    // As qml/TextInput.qml: rows share the height, the keys of a row share its width.
    const QRect area = rect().adjusted(kGapPx / 2, kGapPx / 2, -kGapPx / 2, -kGapPx / 2);
    const double h = double(area.height()) / rows;
    const double w = double(area.width()) / keys;
    return QRectF(area.left() + column * w, area.top() + row * h, w, h)
        .adjusted(kGapPx / 2, kGapPx / 2, -kGapPx / 2, -kGapPx / 2)
        .toRect();
}

QSize KeyboardCanvas::sizeHint() const { return {720, 300}; }

QSize KeyboardCanvas::minimumSizeHint() const {
    int widest = 1;
    const int rows = m_model ? std::max(1, m_model->rowCount()) : 4;
    for (int r = 0; m_model && r < m_model->rowCount(); ++r)
        widest = std::max(widest, shownKeys(r));
    return {widest * (kMinKeyPx + kGapPx) + kGapPx, rows * (kMinKeyPx + kGapPx) + kGapPx};
}

void KeyboardCanvas::paintEvent(QPaintEvent *) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), kBackground);
    if (!m_model || m_model->rowCount() == 0) {
        p.setPen(kCell);
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("No keys yet: Ctrl+Insert adds a row."));
        return;
    }
    for (int r = 0; r < m_model->rowCount(); ++r) {
        for (int c = 0; c < shownKeys(r); ++c) {
            const QRect box = keyRect(r, c);
            const bool added = c >= m_model->keyCount(r);
            const LayoutKey k = added ? LayoutKey{QStringLiteral("delete"), {}, {}}
                                      : m_model->key(r, c);
            const bool current = !added && r == m_row && c == m_column;
            const bool problem = m_problemKeys.contains({r, c});
            QColor fill = isDestructive(k) ? kDestructiveCell : kCell;
            QPen border(isDestructive(k) ? kDestructiveBorder : QColor(0x5b, 0x65, 0x70),
                        isDestructive(k) ? 4 : 2);
            if (current) {
                fill = kCurrentCell;
                // The app's 12 px highlight scaled to the smaller keys of the editor.
                border = QPen(kHighlight, std::clamp(box.height() / 8, 4, 10));
            }
            if (added) {
                border.setStyle(Qt::DashLine);
                fill = kBackground;
            }
            p.setPen(border);
            p.setBrush(fill);
            const double inset = border.widthF() / 2;
            p.drawRoundedRect(QRectF(box).adjusted(inset, inset, -inset, -inset), 8, 8);
            if (problem) {
                p.setPen(QPen(kProblem, 4, Qt::DashLine));
                p.setBrush(Qt::NoBrush);
                p.drawRoundedRect(QRectF(box).adjusted(-3, -3, 3, 3), 10, 10);
            }
            QString label = k.shownLabel();
            if (label.isEmpty())
                label = tr("(empty)");
            if (added)
                label = tr("Delete\n(added)");
            QFont f = font();
            f.setBold(current);
            // As the app's Text.Fit: as large as the key allows, never below the form's text.
            int px = std::max(12, box.height() / 3);
            f.setPixelSize(px);
            const QRect textBox = box.adjusted(6, 4, -6, -4);
            while (px > 12 && QFontMetrics(f).boundingRect(textBox, Qt::AlignCenter, label)
                                      .width() > textBox.width()) {
                f.setPixelSize(--px);
            }
            p.setFont(f);
            p.setPen(added ? kCell : kCellText);
            p.drawText(textBox, Qt::AlignCenter, label);
        }
    }
    if (hasFocus()) {
        p.setPen(QPen(Qt::white, 2, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(rect().adjusted(1, 1, -2, -2));
    }
}

void KeyboardCanvas::keyPressEvent(QKeyEvent *event) {
    if (!m_model) {
        QWidget::keyPressEvent(event);
        return;
    }
    const auto mods = event->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier);
    const bool ctrl = mods == Qt::ControlModifier;
    const bool ctrlShift = mods == (Qt::ControlModifier | Qt::ShiftModifier);
    const bool none = mods == Qt::NoModifier;
    const int rows = m_model->rowCount();
    auto moveTo = [this](QPair<int, int> at) { setCurrent(at.first, at.second); };
    switch (event->key()) {
    case Qt::Key_Left:
    case Qt::Key_Right: {
        const int d = event->key() == Qt::Key_Left ? -1 : 1;
        if (none)
            setCurrent(m_row, m_column + d);
        else if (ctrl)
            moveTo(m_model->moveKey(m_row, m_column, m_row, m_column + d));
        else
            break;
        return;
    }
    case Qt::Key_Up:
    case Qt::Key_Down: {
        const int d = event->key() == Qt::Key_Up ? -1 : 1;
        if (m_row + d < 0 || m_row + d >= rows) {
            event->accept();
            return;
        }
        if (none) {
            // The key drawn nearest above or below: rows may have different key counts.
            const QRect here = keyRect(m_row, m_column);
            const int next = m_row + d;
            int best = 0;
            for (int c = 0; c < m_model->keyCount(next); ++c) {
                if (std::abs(keyRect(next, c).center().x() - here.center().x()) <
                    std::abs(keyRect(next, best).center().x() - here.center().x()))
                    best = c;
            }
            setCurrent(next, best);
        } else if (ctrl) {
            moveTo(m_model->moveKey(m_row, m_column, m_row + d, m_column));
        } else if (ctrlShift) {
            setCurrent(m_model->moveRow(m_row, d), m_column);
        } else {
            break;
        }
        return;
    }
    case Qt::Key_Home:
    case Qt::Key_End:
        if (!none)
            break;
        setCurrent(m_row, event->key() == Qt::Key_Home ? 0 : m_model->keyCount(m_row) - 1);
        return;
    case Qt::Key_Insert:
        if (none && rows > 0) {
            const int c = m_model->insertKey(m_row, m_column + 1, {});
            setCurrent(m_row, c);
            emit keyInserted(m_row, c);
        } else if (ctrl || rows == 0) {
            const int r = m_model->insertRow(rows ? m_row + 1 : 0, {});
            setCurrent(r, 0);
            emit keyInserted(r, 0);
        } else {
            break;
        }
        return;
    case Qt::Key_Delete:
        if (!none)
            break;
        m_model->removeKey(m_row, m_column);
        setCurrent(m_row, m_column);
        return;
    default:
        break;
    }
    QWidget::keyPressEvent(event);
}

QPair<int, int> KeyboardCanvas::keyAt(QPoint point) const {
    for (int r = 0; m_model && r < m_model->rowCount(); ++r) {
        for (int c = 0; c < m_model->keyCount(r); ++c) {
            if (keyRect(r, c).adjusted(-kGapPx / 2, -kGapPx / 2, kGapPx / 2, kGapPx / 2)
                    .contains(point))
                return {r, c};
        }
    }
    return {-1, -1};
}

void KeyboardCanvas::mousePressEvent(QMouseEvent *event) {
    setFocus(Qt::MouseFocusReason);
    m_pressed = keyAt(event->position().toPoint());
    if (m_pressed.first >= 0)
        setCurrent(m_pressed.first, m_pressed.second);
}

void KeyboardCanvas::mouseReleaseEvent(QMouseEvent *event) {
    const auto from = m_pressed;
    m_pressed = {-1, -1};
    if (!m_model || from.first < 0)
        return;
    const QPoint at = event->position().toPoint();
    auto to = keyAt(at);
    if (to.first < 0) {
        // Released past the last key of a row: to its end.
        for (int r = 0; r < m_model->rowCount(); ++r) {
            const QRect last = keyRect(r, m_model->keyCount(r) - 1);
            if (at.y() >= last.top() && at.y() <= last.bottom() && at.x() > last.right())
                to = {r, m_model->keyCount(r)};
        }
    }
    if (to.first < 0 || to == from)
        return;
    const auto now = m_model->moveKey(from.first, from.second, to.first, to.second);
    setCurrent(now.first, now.second);
}

} // namespace quadrobot::settings
