// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/profilespage.h"

#include "quadrobot/settings/fieldeditors.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace quadrobot::settings {

ProfilesPage::ProfilesPage(ProfileStore *store, QString templateDir, QWidget *parent)
    : QWidget(parent), m_store(store), m_templateDir(std::move(templateDir)) {
    auto *layout = new QVBoxLayout(this);
    m_where = new QLabel(this);
    m_where->setWordWrap(true);
    m_where->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_where);
    auto *listLabel = new QLabel(tr("&Patients' profiles:"), this);
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("profiles"));
    listLabel->setBuddy(m_list);
    layout->addWidget(listLabel);
    layout->addWidget(m_list, 1);
    auto *form = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("profileName"));
    m_name->setPlaceholderText(tr("name for New, Copy or Import, e.g. Ana Petraitė"));
    form->addRow(tr("&Name:"), m_name);
    layout->addLayout(form);
    auto *buttons = new QHBoxLayout;
    auto *create = new QPushButton(tr("&New profile"), this);
    create->setObjectName(QStringLiteral("newProfile"));
    auto *copy = new QPushButton(tr("&Copy selected"), this);
    copy->setObjectName(QStringLiteral("copyProfile"));
    auto *use = new QPushButton(tr("&Use and edit selected"), this);
    use->setObjectName(QStringLiteral("useProfile"));
    auto *exportButton = new QPushButton(tr("E&xport…"), this);
    auto *importButton = new QPushButton(tr("&Import…"), this);
    for (auto *b : {create, copy, use, exportButton, importButton})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    m_message = new FieldMessage(this);
    m_message->setObjectName(QStringLiteral("profileMessage"));
    layout->addWidget(m_message);

    connect(create, &QPushButton::clicked, this, [this] { createProfile(m_name->text().trimmed()); });
    connect(copy, &QPushButton::clicked, this, [this] { copyProfile(m_name->text().trimmed()); });
    connect(use, &QPushButton::clicked, this, [this] { switchTo(selected()); });
    connect(m_list, &QListWidget::itemActivated, this, [this] { switchTo(selected()); });
    connect(exportButton, &QPushButton::clicked, this, [this] {
        if (selected().isEmpty())
            return;
        const QString f = QFileDialog::getSaveFileName(
            this, tr("Export profile"), selected() + QStringLiteral(".quadrobot-profile.json"),
            tr("Quadrobot profiles (*.json)"));
        if (!f.isEmpty())
            exportTo(f);
    });
    connect(importButton, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Import profile"), QString(),
                                                       tr("Quadrobot profiles (*.json)"));
        if (!f.isEmpty())
            importFrom(f, m_name->text().trimmed());
    });
    refresh();
}

void ProfilesPage::refresh() {
    const QString keep = selected();
    m_list->clear();
    const QString current = m_store->current();
    for (const QString &p : m_store->profiles()) {
        auto *item = new QListWidgetItem(p == current ? tr("%1   (current)").arg(p) : p, m_list);
        item->setData(Qt::UserRole, p);
    }
    m_where->setText(tr("Profiles are kept in %1. The app starts with the current one: "
                        "quadrobot --config \"%1/<name>/quadrobot.xml\".")
                         .arg(m_store->root()));
    select(keep.isEmpty() ? current : keep);
}

QString ProfilesPage::selected() const {
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(Qt::UserRole).toString() : QString();
}

void ProfilesPage::select(const QString &name) {
    for (int i = 0; i < m_list->count(); ++i) {
        if (m_list->item(i)->data(Qt::UserRole).toString() == name)
            m_list->setCurrentRow(i);
    }
}

void ProfilesPage::report(bool ok, const QString &message) {
    m_lastMessage = message;
    // Success uses the same label in the normal text colour.
    if (ok) {
        m_message->setStyleSheet({});
        m_message->setText(message);
        m_message->show();
    } else {
        m_message->setMessage(message, false);
    }
}

QString ProfilesPage::lastMessage() const { return m_lastMessage; }

bool ProfilesPage::createProfile(const QString &name) {
    QString error;
    const bool ok = m_store->create(name, m_templateDir, &error);
    refresh();
    if (ok)
        select(name);
    report(ok, ok ? tr("Created \"%1\" from the standard configuration.").arg(name) : error);
    return ok;
}

bool ProfilesPage::copyProfile(const QString &to) {
    QString error;
    const QString from = selected();
    const bool ok = m_store->copy(from, to, &error);
    refresh();
    if (ok)
        select(to);
    report(ok, ok ? tr("Copied \"%1\" to \"%2\".").arg(from, to) : error);
    return ok;
}

bool ProfilesPage::switchTo(const QString &name) {
    QString error;
    const bool ok = m_store->setCurrent(name, &error);
    refresh();
    report(ok, ok ? tr("\"%1\" is now the current profile.").arg(name) : error);
    if (ok)
        emit profileChosen(m_store->configPath(name));
    return ok;
}

bool ProfilesPage::exportTo(const QString &bundlePath) {
    QString error;
    const bool ok = m_store->exportProfile(selected(), bundlePath, &error);
    report(ok, ok ? tr("Exported \"%1\" to %2.").arg(selected(), bundlePath) : error);
    return ok;
}

QString ProfilesPage::importFrom(const QString &bundlePath, const QString &name) {
    QString error;
    const QString imported = m_store->importProfile(bundlePath, name, &error);
    refresh();
    if (!imported.isEmpty())
        select(imported);
    report(!imported.isEmpty(),
           imported.isEmpty() ? error : tr("Imported \"%1\".").arg(imported));
    return imported;
}

} // namespace quadrobot::settings
