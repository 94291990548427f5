// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/mainwindow.h"

#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/settings/devicespage.h"
#include "quadrobot/settings/layouteditorpage.h"
#include "quadrobot/settings/listeditorpage.h"
#include "quadrobot/settings/profilespage.h"
#include "quadrobot/settings/reportpage.h"
#include "quadrobot/settings/profilestore.h"
#include "quadrobot/settings/screenspage.h"
#include "quadrobot/settings/tryitpanel.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QShortcut>
#include <QTabWidget>
#include <QVBoxLayout>

namespace quadrobot::settings {

MainWindow::MainWindow(PluginCatalog *catalog, ProfileStore *profiles, QString templateDir,
                       QWidget *parent)
    : QMainWindow(parent), m_catalog(catalog), m_profiles(profiles),
      m_model(new ConfigModel(catalog, this)) {
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);

    m_file = new QLabel(central);
    m_file->setObjectName(QStringLiteral("configFile"));
    m_file->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_file);

    // The conflict bar: shown when the file changed on disk under unsaved edits.
    m_conflict = new QFrame(central);
    m_conflict->setObjectName(QStringLiteral("conflictBar"));
    m_conflict->setStyleSheet(QStringLiteral("#conflictBar { background: #fff1b8; "
                                             "border: 2px solid #7a4d00; }"));
    auto *cl = new QHBoxLayout(m_conflict);
    m_conflictText = new QLabel(m_conflict);
    m_conflictText->setWordWrap(true);
    // Two full lines are always visible, whatever the font size.
    m_conflictText->setMinimumHeight(2 * m_conflictText->fontMetrics().lineSpacing() + 4);
    auto *reloadButton = new QPushButton(tr("&Reload from disk"), m_conflict);
    reloadButton->setObjectName(QStringLiteral("conflictReload"));
    auto *keepButton = new QPushButton(tr("&Keep my version"), m_conflict);
    keepButton->setObjectName(QStringLiteral("conflictKeep"));
    cl->addWidget(m_conflictText, 1);
    cl->addWidget(reloadButton);
    cl->addWidget(keepButton);
    m_conflict->hide();
    layout->addWidget(m_conflict);

    m_tabs = new QTabWidget(central);
    m_tabs->setObjectName(QStringLiteral("pages"));
    m_devices = new DevicesPage(m_model, catalog, m_tabs);
    m_screens = new ScreensPage(m_model, m_tabs);
    m_lists = new ListEditorPage(m_model, m_tabs);
    m_tryIt = new TryItPanel(m_model, catalog, m_tabs);
    m_profilesPage = new ProfilesPage(profiles, std::move(templateDir), m_tabs);
    m_tabs->addTab(m_devices, tr("1 Devices"));
    m_tabs->addTab(m_screens, tr("2 Screens and style"));
    m_tabs->addTab(m_lists, tr("3 Lists"));
    m_tabs->addTab(m_tryIt, tr("4 Try it"));
    m_tabs->addTab(m_profilesPage, tr("5 Profiles"));
    m_reportPage = new ReportPage(m_model, m_tabs);
    m_tabs->addTab(m_reportPage, tr("6 Report"));
    m_layouts = new LayoutEditorPage(m_model, m_tabs);
    m_tabs->addTab(m_layouts, tr("7 Keyboards"));
    connect(m_layouts, &LayoutEditorPage::modifiedChanged, this, &MainWindow::onModelChanged);
    layout->addWidget(m_tabs, 1);

    auto *bottom = new QHBoxLayout;
    m_status = new QLabel(central);
    m_status->setObjectName(QStringLiteral("statusMessage"));
    m_status->setWordWrap(true);
    auto *saveButton = new QPushButton(tr("Save (Ctrl+S)"), central);
    saveButton->setObjectName(QStringLiteral("save"));
    auto *reloadAll = new QPushButton(tr("Reload (F5)"), central);
    reloadAll->setObjectName(QStringLiteral("reload"));
    bottom->addWidget(m_status, 1);
    bottom->addWidget(reloadAll);
    bottom->addWidget(saveButton);
    layout->addLayout(bottom);
    setCentralWidget(central);

    // Application-wide keys, so they work whichever field has the focus.
    auto key = [this](QKeySequence seq, auto slot) {
        auto *s = new QShortcut(seq, this);
        s->setContext(Qt::WindowShortcut);
        connect(s, &QShortcut::activated, this, slot);
    };
    key(QKeySequence::Save, [this] { save(); });
    key(QKeySequence(Qt::Key_F5), [this] { reload(); });
    for (int i = 0; i < m_tabs->count(); ++i)
        key(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + i)), [this, i] {
            m_tabs->setCurrentIndex(i);
            // The page's first field takes the focus, so the keyboard lands in the page.
            for (QWidget *w : m_tabs->currentWidget()->findChildren<QWidget *>()) {
                if ((w->focusPolicy() & Qt::TabFocus) && w->isVisibleTo(m_tabs)) {
                    w->setFocus(Qt::ShortcutFocusReason);
                    break;
                }
            }
        });
    connect(saveButton, &QPushButton::clicked, this, [this] { save(); });
    connect(reloadAll, &QPushButton::clicked, this, [this] { reload(); });
    connect(reloadButton, &QPushButton::clicked, this, [this] { reload(); });
    connect(keepButton, &QPushButton::clicked, this, [this] { saveOverwriting(); });
    connect(m_model, &ConfigModel::changed, this, &MainWindow::onModelChanged);
    connect(m_profilesPage, &ProfilesPage::profileChosen, this, [this](const QString &path) {
        if (m_model->isModified() && !save())
            return; // keep the unsaved edits on screen with the reason
        m_lists->closeAll();
        m_layouts->closeAll();
        openConfig(path);
    });
    m_watcher = new QFileSystemWatcher(this);
    connect(m_watcher, &QFileSystemWatcher::fileChanged, this, &MainWindow::checkDisk);
    resize(1280, 800);
}

MainWindow::~MainWindow() = default;

QWidget *MainWindow::page(Page page) const { return m_tabs->widget(int(page)); }

bool MainWindow::openConfig(const QString &path) {
    ConfigError error;
    if (!m_model->load(path, &error)) {
        setStatus(tr("Cannot open %1: %2").arg(path, error.toString()), true);
        return false;
    }
    if (!m_watcher->files().isEmpty())
        m_watcher->removePaths(m_watcher->files());
    m_watcher->addPath(path);
    m_conflict->hide();
    m_devices->refresh();
    m_screens->refresh();
    m_lists->refresh();
    m_layouts->refresh();
    m_screenSignature.clear();
    onModelChanged();
    return true;
}

void MainWindow::onModelChanged() {
    const auto errors = m_model->validate();
    m_devices->showErrors(errors);
    m_screens->showErrors(errors);
    // A screen added, removed or renamed, or pointed at another list, changes the lists
    // to edit and the "next screen" choices.
    QStringList signature = m_model->screenIds();
    for (int i = 0; i < m_model->screenCount(); ++i)
        signature.append(m_model->screenAttribute(i, QStringLiteral("list")));
    // The keyboard page lists the layouts the TextInput screens name.
    QStringList layouts;
    for (int i = 0; i < m_model->screenCount(); ++i)
        layouts.append(m_model->screenAttribute(i, QStringLiteral("type")) + QLatin1Char(':') +
                       m_model->screenAttribute(i, QStringLiteral("layout")));
    if (signature != m_screenSignature) {
        m_screenSignature = signature;
        m_lists->refresh();
    }
    if (layouts != m_layoutSignature) {
        m_layoutSignature = layouts;
        m_layouts->refresh();
    } else {
        m_layouts->refreshScreens();
    }
    int bad = 0;
    int notes = 0;
    QString first;
    // A layout that would not save counts as a problem of the whole (Save writes it too).
    for (const QString &problem : m_layouts->problems()) {
        if (!bad)
            first = problem;
        ++bad;
    }
    for (const auto &e : errors) {
        if (e.warning) {
            ++notes;
        } else {
            if (!bad)
                first = e.message;
            ++bad;
        }
    }
    if (bad)
        setStatus(tr("%n problem(s) to fix before saving. First: %1", nullptr, bad).arg(first), true);
    else
        setStatus(notes ? tr("Valid, with %n note(s).", nullptr, notes) : tr("Valid."), false);
    updateTitle();
}

void MainWindow::updateTitle() {
    const bool modified = m_model->isModified() || !m_lists->modifiedLists().isEmpty() ||
                          !m_layouts->modifiedLayouts().isEmpty();
    setWindowTitle(tr("Quadrobot Settings — %1%2")
                       .arg(QFileInfo(m_model->path()).fileName(), modified ? tr(" (unsaved)") : QString()));
    m_file->setText(tr("Editing %1").arg(QDir::toNativeSeparators(m_model->path())));
}

void MainWindow::setStatus(const QString &text, bool problem) {
    // #a00000 on the window background keeps a contrast above 7:1.
    m_status->setStyleSheet(problem ? QStringLiteral("color: #a00000; font-weight: bold;")
                                    : QString());
    m_status->setText(text);
}

QString MainWindow::statusText() const { return m_status->text(); }

bool MainWindow::conflictShown() const { return !m_conflict->isHidden(); }

void MainWindow::checkDisk() {
    // QSaveFile replaces the file, which drops it from the watcher: watch it again.
    if (!m_watcher->files().contains(m_model->path()) && QFileInfo::exists(m_model->path()))
        m_watcher->addPath(m_model->path());
    if (!m_model->changedOnDisk())
        return;
    if (!m_model->isModified()) {
        // Nothing of ours to lose: follow the file.
        openConfig(m_model->path());
        setStatus(tr("%1 was changed by another program; reloaded.")
                      .arg(QFileInfo(m_model->path()).fileName()),
                  false);
        return;
    }
    m_conflictText->setText(tr("%1 was changed by another program. Reload drops your edits; "
                               "Keep saves yours (the other version becomes %1.bak).")
                                .arg(QFileInfo(m_model->path()).fileName()));
    m_conflict->show();
}

bool MainWindow::save() { return saveImpl(false); }

bool MainWindow::saveOverwriting() { return saveImpl(true); }

bool MainWindow::saveImpl(bool overwrite) {
    QString message;
    // Layouts and lists first: a configuration that names one is only saved with a valid one.
    for (LayoutModel *layout : m_layouts->modifiedLayouts()) {
        const auto r = layout->save(overwrite, &message);
        if (r != LayoutModel::SaveResult::Saved) {
            if (r == LayoutModel::SaveResult::ChangedOnDisk) {
                m_conflictText->setText(message);
                m_conflict->show();
            }
            setStatus(message, true);
            updateTitle();
            return false;
        }
    }
    for (ListModel *list : m_lists->modifiedLists()) {
        const auto r = list->save(overwrite, &message);
        if (r != ListModel::SaveResult::Saved) {
            if (r == ListModel::SaveResult::ChangedOnDisk) {
                m_conflictText->setText(message);
                m_conflict->show();
            }
            setStatus(message, true);
            updateTitle();
            return false;
        }
    }
    const auto r = overwrite ? m_model->saveOverwriting(&message) : m_model->save(&message);
    switch (r) {
    case ConfigModel::SaveResult::Saved:
        m_conflict->hide();
        if (!m_watcher->files().contains(m_model->path()))
            m_watcher->addPath(m_model->path());
        setStatus(message, false);
        updateTitle();
        return true;
    case ConfigModel::SaveResult::ChangedOnDisk:
        m_conflictText->setText(tr("%1 was changed by another program. Reload drops your edits; "
                                   "Keep saves yours (the other version becomes %1.bak).")
                                    .arg(QFileInfo(m_model->path()).fileName()));
        m_conflict->show();
        break;
    case ConfigModel::SaveResult::Invalid:
    case ConfigModel::SaveResult::WriteFailed:
        break;
    }
    setStatus(message, true);
    updateTitle();
    return false;
}

bool MainWindow::reload() {
    m_tryIt->stop();
    m_lists->closeAll();
    m_layouts->closeAll();
    const bool ok = openConfig(m_model->path());
    if (ok)
        setStatus(tr("Reloaded %1 from disk.").arg(QFileInfo(m_model->path()).fileName()), false);
    return ok;
}

QStringList MainWindow::saveScreenshots(const QString &dir) {
    static const QStringList kNames{QStringLiteral("devices"), QStringLiteral("screens"),
                                    QStringLiteral("lists"), QStringLiteral("tryit"),
                                    QStringLiteral("profiles"), QStringLiteral("report"),
                                    QStringLiteral("keyboards")};
    QDir().mkpath(dir);
    QStringList written;
    const int keep = m_tabs->currentIndex();
    for (int i = 0; i < m_tabs->count(); ++i) {
        m_tabs->setCurrentIndex(i);
        QApplication::processEvents();
        const QString file = QDir(dir).filePath(QStringLiteral("settings-%1.png").arg(kNames.value(i)));
        if (grab().save(file))
            written.append(file);
    }
    m_tabs->setCurrentIndex(keep);
    return written;
}

void MainWindow::closeEvent(QCloseEvent *event) {
    m_tryIt->stop();
    if (!m_model->isModified() && m_lists->modifiedLists().isEmpty() &&
        m_layouts->modifiedLayouts().isEmpty()) {
        event->accept();
        return;
    }
    const auto answer = QMessageBox::question(
        this, tr("Unsaved changes"), tr("Save the changes before closing?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !save()))
        event->ignore();
    else
        event->accept();
}

} // namespace quadrobot::settings
