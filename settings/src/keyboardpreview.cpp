// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/keyboardpreview.h"

#include "quadrobot/core/textinput.h"
#include "quadrobot/settings/patientcolours.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace quadrobot::settings {
namespace {

using namespace patientcolours;
constexpr int kGapPx = 6;

} // namespace

KeyboardPreview::KeyboardPreview(QWidget *parent) : QWidget(parent) {
    setObjectName(QStringLiteral("keyboardPreview"));
    setAccessibleName(tr("Try the keyboard"));
    setFocusPolicy(Qt::StrongFocus);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

KeyboardPreview::~KeyboardPreview() = default;

void KeyboardPreview::setLayout(const std::optional<KeyboardLayout> &layout,
                                const QMap<QString, QString> &screenProperties,
                                const QString &problem) {
    m_screen.reset();
    m_problem = problem;
    if (layout) {
        ScreenConfig config;
        config.id = QStringLiteral("layout-preview");
        config.type = QStringLiteral("TextInput");
        config.properties = screenProperties;
        // Without a word predictor the row of predictions is empty and every index is a key.
        config.properties.insert(QStringLiteral("predictions"), QStringLiteral("0"));
        m_screen = std::make_unique<TextInputScreen>(config, *layout);
        auto repaint = [this] { update(); };
        connect(m_screen.get(), &Screen::currentIndexChanged, this, repaint);
        connect(m_screen.get(), &TextInputScreen::textChanged, this, repaint);
        connect(m_screen.get(), &TextInputScreen::keysChanged, this, repaint);
        m_screen->enter();
    }
    update();
}

QString KeyboardPreview::typedText() const { return m_screen ? m_screen->text() : QString(); }

QSize KeyboardPreview::sizeHint() const { return {480, 260}; }

QRect KeyboardPreview::textRect() const {
    const int line = fontMetrics().lineSpacing();
    return QRect(kGapPx, kGapPx, width() - 2 * kGapPx, line * 2);
}

QRect KeyboardPreview::keyRect(int index) const {
    if (!m_screen)
        return {};
    const QVariantList rows = m_screen->keyRows();
    const QRect area(kGapPx, textRect().bottom() + kGapPx, width() - 2 * kGapPx,
                     height() - textRect().bottom() - 2 * kGapPx);
    const double h = double(area.height()) / std::max<qsizetype>(1, rows.size());
    for (qsizetype r = 0; r < rows.size(); ++r) {
        const QVariantList keys = rows.at(r).toList();
        const double w = double(area.width()) / std::max<qsizetype>(1, keys.size());
        for (qsizetype c = 0; c < keys.size(); ++c) {
            if (keys.at(c).toMap().value(QStringLiteral("index")).toInt() == index)
                return QRectF(area.left() + c * w, area.top() + r * h, w, h)
                    .adjusted(kGapPx / 2, kGapPx / 2, -kGapPx / 2, -kGapPx / 2)
                    .toRect();
        }
    }
    return {};
}

void KeyboardPreview::paintEvent(QPaintEvent *) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), kBackground);
    if (!m_screen) {
        p.setPen(kText);
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("The app could not load this layout:\n%1").arg(m_problem));
        return;
    }
    // The typed text with the pending multi-tap letter underlined, as the app marks it.
    const QString text = m_screen->text();
    const int pending = m_screen->pendingLength();
    QFont big = font();
    big.setPixelSize(textRect().height() * 2 / 3);
    p.setFont(big);
    p.setPen(kText);
    const QString shown = text.isEmpty() ? tr("(type here: Right/Left move, Space selects)")
                                         : text + QStringLiteral("|");
    if (text.isEmpty()) {
        QFont hint = font();
        p.setFont(hint);
    }
    p.drawText(textRect(), Qt::AlignLeft | Qt::AlignVCenter, shown);
    if (pending && !text.isEmpty()) {
        const QFontMetrics fm(big);
        const int x0 = textRect().left() + fm.horizontalAdvance(text.left(text.size() - pending));
        const int x1 = textRect().left() + fm.horizontalAdvance(text);
        p.fillRect(QRect(x0, textRect().bottom() - 3, x1 - x0, 3), kHighlight);
    }
    for (const QVariant &row : m_screen->keyRows()) {
        for (const QVariant &v : row.toList()) {
            const QVariantMap k = v.toMap();
            const int index = k.value(QStringLiteral("index")).toInt();
            const QRect box = keyRect(index);
            const bool current = index == m_screen->currentIndex();
            const bool destructive = k.value(QStringLiteral("destructive")).toBool();
            QPen border(destructive ? kDestructiveBorder : QColor(0x5b, 0x65, 0x70),
                        destructive ? 3 : 1);
            if (current)
                border = QPen(kHighlight, std::clamp(box.height() / 8, 3, 8));
            p.setPen(border);
            p.setBrush(current ? kCurrentCell : destructive ? kDestructiveCell : kCell);
            const double inset = border.widthF() / 2;
            p.drawRoundedRect(QRectF(box).adjusted(inset, inset, -inset, -inset), 6, 6);
            const QString label = k.value(QStringLiteral("label")).toString();
            QFont f = font();
            f.setBold(current);
            int px = std::max(10, box.height() / 3);
            f.setPixelSize(px);
            const QRect textBox = box.adjusted(4, 2, -4, -2);
            while (px > 10 && QFontMetrics(f).horizontalAdvance(label) > textBox.width())
                f.setPixelSize(--px);
            p.setFont(f);
            p.setPen(kCellText);
            p.drawText(textBox, Qt::AlignCenter, label);
        }
    }
    if (hasFocus()) {
        p.setPen(QPen(Qt::white, 2, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(rect().adjusted(1, 1, -2, -2));
    }
}

void KeyboardPreview::keyPressEvent(QKeyEvent *event) {
    if (!m_screen || event->modifiers() != Qt::NoModifier) {
        QWidget::keyPressEvent(event);
        return;
    }
    switch (event->key()) {
    case Qt::Key_Right:
    case Qt::Key_Down:
        m_screen->moveForward();
        break;
    case Qt::Key_Left:
    case Qt::Key_Up:
        m_screen->moveBackward();
        break;
    case Qt::Key_Space:
    case Qt::Key_Return:
    case Qt::Key_Enter:
        m_screen->selectCurrent();
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    update();
}

void KeyboardPreview::mousePressEvent(QMouseEvent *event) {
    setFocus(Qt::MouseFocusReason);
    if (!m_screen)
        return;
    for (int i = 0; i < m_screen->count(); ++i) {
        if (keyRect(i).contains(event->position().toPoint())) {
            m_screen->setCurrentIndex(i);
            m_screen->selectCurrent();
            return;
        }
    }
}

} // namespace quadrobot::settings
