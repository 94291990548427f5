// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/mergedialog.h"

#include "quadrobot/settings/patientcolours.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QTableWidget>
#include <QVBoxLayout>

namespace quadrobot::settings {
namespace {

enum Column { kField, kMine, kTheirs, kUse, kColumns };

// The chosen version is drawn like the patient's current cell (pale yellow, bold) so the
// choice is visible from a distance; #a00000 (8:1 on white) marks rows still undecided, as the
// other pages mark problems.
const QColor kUndecided(0xa0, 0x00, 0x00);

} // namespace

MergeDialog::MergeDialog(const QString &fileName, XmlMerge *merge, QWidget *parent)
    : QDialog(parent), m_xmlMerge(merge) {
    setObjectName(QStringLiteral("mergeDialog"));
    setWindowTitle(tr("Merge %1").arg(fileName));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(this);
    intro->setWordWrap(true);
    intro->setText(
        tr("<b>%1 was changed by another program while you were editing it.</b><br>"
           "%2 change(s) on disk and %3 of yours combine on their own. The fields below were "
           "changed on both sides: choose one version of each — <b>Left</b> or <b>M</b> keeps "
           "yours, <b>Right</b> or <b>T</b> takes the one on disk, <b>Space</b> switches. "
           "The result is checked before it is saved; the file on disk is kept as %1.bak.")
            .arg(fileName.toHtmlEscaped())
            .arg(merge->theirChanges())
            .arg(merge->myChanges()));
    layout->addWidget(intro);

    m_table = new QTableWidget(int(merge->conflicts().size()), kColumns, this);
    m_table->setObjectName(QStringLiteral("mergeConflicts"));
    m_table->setHorizontalHeaderLabels(
        {tr("Field"), tr("Your version"), tr("On disk"), tr("Use")});
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setWordWrap(true);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(kField, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(kMine, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(kTheirs, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(kUse, QHeaderView::ResizeToContents);
    for (int row = 0; row < m_table->rowCount(); ++row) {
        const auto &c = merge->conflicts()[row];
        auto *field = new QTableWidgetItem(c.field);
        if (!c.where.isEmpty())
            field->setToolTip(tr("On disk at %1").arg(c.where));
        m_table->setItem(row, kField, field);
        m_table->setItem(row, kMine, new QTableWidgetItem(c.mine));
        m_table->setItem(row, kTheirs, new QTableWidgetItem(c.theirs));
        m_table->setItem(row, kUse, new QTableWidgetItem);
        showRow(row);
    }
    m_table->installEventFilter(this);
    layout->addWidget(m_table, 1);

    m_remaining = new QLabel(this);
    m_remaining->setObjectName(QStringLiteral("mergeRemaining"));
    layout->addWidget(m_remaining);

    auto *buttons = new QDialogButtonBox(this);
    m_merge = buttons->addButton(tr("&Merge and save"), QDialogButtonBox::AcceptRole);
    m_merge->setObjectName(QStringLiteral("mergeAccept"));
    auto *cancel = buttons->addButton(QDialogButtonBox::Cancel);
    cancel->setObjectName(QStringLiteral("mergeCancel"));
    // Buttons take the focus only by Tab: Return in the table must not merge by accident.
    m_merge->setAutoDefault(false);
    cancel->setAutoDefault(false);
    connect(m_merge, &QPushButton::clicked, this, &QDialog::accept);
    connect(cancel, &QPushButton::clicked, this, &QDialog::reject);
    layout->addWidget(buttons);
    auto *acceptKey = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return), this);
    connect(acceptKey, &QShortcut::activated, this, [this] {
        if (m_merge->isEnabled())
            accept();
    });

    if (m_table->rowCount())
        m_table->setCurrentCell(0, kField);
    m_table->setFocus(Qt::OtherFocusReason);
    updateState();
    resize(1100, 560);
}

bool MergeDialog::eventFilter(QObject *watched, QEvent *event) {
    if (watched == m_table && event->type() == QEvent::KeyPress) {
        const auto *key = static_cast<QKeyEvent *>(event);
        const int row = m_table->currentRow();
        if (row >= 0 && key->modifiers() == Qt::NoModifier) {
            switch (key->key()) {
            case Qt::Key_Left:
            case Qt::Key_M:
                choose(row, XmlMerge::Side::Mine);
                return true;
            case Qt::Key_Right:
            case Qt::Key_T:
                choose(row, XmlMerge::Side::Theirs);
                return true;
            case Qt::Key_Space:
                choose(row, m_xmlMerge->conflicts()[row].choice == XmlMerge::Side::Mine
                                ? XmlMerge::Side::Theirs
                                : XmlMerge::Side::Mine);
                return true;
            default:
                break;
            }
        }
    }
    return QDialog::eventFilter(watched, event);
}

void MergeDialog::choose(int row, XmlMerge::Side side) {
    m_xmlMerge->choose(row, side);
    showRow(row);
    updateState();
}

void MergeDialog::showRow(int row) {
    const auto side = m_xmlMerge->conflicts()[row].choice;
    for (int column : {kMine, kTheirs}) {
        QTableWidgetItem *item = m_table->item(row, column);
        const bool chosen = (column == kMine && side == XmlMerge::Side::Mine) ||
                            (column == kTheirs && side == XmlMerge::Side::Theirs);
        QFont font = item->font();
        font.setBold(chosen);
        item->setFont(font);
        item->setBackground(chosen ? QBrush(patientcolours::kCurrentCell) : QBrush());
        item->setForeground(chosen ? QBrush(patientcolours::kCellText) : QBrush());
    }
    QTableWidgetItem *use = m_table->item(row, kUse);
    switch (side) {
    case XmlMerge::Side::Mine:
        use->setText(tr("✔ yours"));
        use->setForeground(QBrush());
        break;
    case XmlMerge::Side::Theirs:
        use->setText(tr("✔ on disk"));
        use->setForeground(QBrush());
        break;
    case XmlMerge::Side::Undecided:
        use->setText(tr("choose"));
        use->setForeground(kUndecided);
        break;
    }
    m_table->resizeRowToContents(row);
}

void MergeDialog::updateState() {
    int open = 0;
    for (const auto &c : m_xmlMerge->conflicts())
        open += c.choice == XmlMerge::Side::Undecided ? 1 : 0;
    m_merge->setEnabled(open == 0);
    m_remaining->setStyleSheet(open ? QStringLiteral("color: #a00000; font-weight: bold;")
                                    : QString());
    m_remaining->setText(open ? tr("%n field(s) still to choose.", nullptr, open)
                              : tr("Every field is decided: Ctrl+Return merges and saves."));
}

} // namespace quadrobot::settings
