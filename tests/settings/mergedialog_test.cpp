// SPDX-License-Identifier: GPL-3.0-or-later
// Merge on a change on disk (issue 7), driven by the keyboard alone: the conflict dialog on its
// own, then the whole window merging the main file and a list and saving the result.
#include "quadrobot/core/config.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/settings/listeditorpage.h"
#include "quadrobot/settings/listmodel.h"
#include "quadrobot/settings/mainwindow.h"
#include "quadrobot/settings/mergedialog.h"
#include "quadrobot/settings/profilestore.h"
#include "settings_test_support.h"

#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

QByteArray replaced(QByteArray text, const char *from, const char *to) {
    EXPECT_TRUE(text.contains(from)) << from;
    return text.replace(from, to);
}

XmlDocument parse(const QByteArray &xml) {
    ConfigError error;
    auto doc = XmlDocument::parse(xml, QStringLiteral("quadrobot.xml"), &error);
    EXPECT_TRUE(doc) << error.toString().toStdString();
    return doc ? std::move(*doc) : XmlDocument{};
}

/// A key to whatever has the focus, as a keyboard delivers it.
void press(Qt::Key key, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    QWidget *target = QApplication::focusWidget();
    ASSERT_TRUE(target);
    QTest::keyClick(target, key, mods);
    QApplication::processEvents();
}

void shot(QWidget *widget, const QString &name) {
    QApplication::processEvents();
    const QString dir = QStringLiteral(QUADROBOT_BINARY_DIR "/settings-screenshots");
    QDir().mkpath(dir);
    EXPECT_TRUE(widget->grab().save(dir + QStringLiteral("/settings-%1.png").arg(name)));
}

const QByteArray kBase = R"(<?xml version="1.0" encoding="UTF-8"?>
<quadrobot version="1">
    <style theme="default" fontSize="44" highlightColor="#ffd400"/>
    <handlers>
        <handler plugin="AutoScroll" id="autoscroll">
            <param name="interval" value="1500"/>
        </handler>
        <handler plugin="KeySwitch" id="keys"/>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="q">
        <screen id="q" type="YesNoSelector"/>
    </screens>
</quadrobot>
)";

TEST(MergeDialog, EveryConflictIsChosenByKeyboardBeforeMergeIsPossible) {
    ensureWidgetsApp(14);
    auto mine = replaced(kBase, "fontSize=\"44\"", "fontSize=\"80\"");
    mine = replaced(mine, "theme=\"default\"", "theme=\"high-contrast\"");
    mine = replaced(mine, "value=\"1500\"", "value=\"1200\"");
    auto theirs = replaced(kBase, "fontSize=\"44\"", "fontSize=\"48\"");
    theirs = replaced(theirs, "theme=\"default\"", "theme=\"dark\"");
    theirs = replaced(theirs, "        <handler plugin=\"AutoScroll\" id=\"autoscroll\">\n"
                              "            <param name=\"interval\" value=\"1500\"/>\n"
                              "        </handler>\n",
                      "");
    theirs = replaced(theirs, "highlightColor=\"#ffd400\"", "highlightColor=\"#00ffff\"");
    XmlMerge merge(parse(kBase), parse(mine), parse(theirs));
    ASSERT_EQ(merge.conflicts().size(), 3);

    MergeDialog dialog(QStringLiteral("quadrobot.xml"), &merge);
    dialog.show();
    QApplication::setActiveWindow(&dialog);
    ASSERT_TRUE(QTest::qWaitForWindowActive(&dialog));
    ASSERT_EQ(QApplication::focusWidget(), dialog.table()); // the keyboard lands in the list
    EXPECT_FALSE(dialog.mergeButton()->isEnabled());
    press(Qt::Key_Return, Qt::ControlModifier);
    EXPECT_TRUE(dialog.isVisible()) << "merged with undecided fields";

    // Row 1 theme: M keeps mine. Row 2 font size: Right takes the disk's. Row 3, auto-scan
    // removed on disk but changed here: Space twice = mine, then the disk's (removed).
    const auto rowOf = [&](const QString &field) {
        for (int i = 0; i < merge.conflicts().size(); ++i)
            if (merge.conflicts()[i].field == field)
                return i;
        return -1;
    };
    ASSERT_EQ(rowOf(QStringLiteral("style › theme")), 0);
    ASSERT_EQ(rowOf(QStringLiteral("style › fontSize")), 1);
    ASSERT_EQ(rowOf(QStringLiteral("handlers › handler \"autoscroll\"")), 2);
    press(Qt::Key_M);
    EXPECT_EQ(merge.conflicts()[0].choice, XmlMerge::Side::Mine);
    press(Qt::Key_Down);
    press(Qt::Key_Right);
    EXPECT_EQ(merge.conflicts()[1].choice, XmlMerge::Side::Theirs);
    EXPECT_FALSE(dialog.mergeButton()->isEnabled());
    press(Qt::Key_Down);
    press(Qt::Key_Space);
    EXPECT_EQ(merge.conflicts()[2].choice, XmlMerge::Side::Mine);
    EXPECT_TRUE(dialog.table()->item(2, 1)->font().bold()); // the chosen version stands out
    press(Qt::Key_Space);
    EXPECT_EQ(merge.conflicts()[2].choice, XmlMerge::Side::Theirs);
    EXPECT_TRUE(dialog.table()->item(2, 3)->text().contains(QStringLiteral("on disk")));
    EXPECT_TRUE(dialog.mergeButton()->isEnabled());
    shot(&dialog, QStringLiteral("merge"));
    press(Qt::Key_Return, Qt::ControlModifier);
    EXPECT_EQ(dialog.result(), QDialog::Accepted);

    const auto result = merge.result();
    ASSERT_TRUE(result);
    const auto config = validateAppConfig(cloneDocument(*result), QStringLiteral("merged.xml"));
    ASSERT_TRUE(config.config) << config.errors.value(0).toString().toStdString();
    EXPECT_EQ(config.config->style.theme, QStringLiteral("high-contrast")); // mine
    EXPECT_EQ(config.config->style.fontSize, 48);                            // theirs
    EXPECT_EQ(config.config->style.highlightColor, QStringLiteral("#00ffff")); // disk only
    ASSERT_EQ(config.config->handlers.size(), 1);                             // removed
    EXPECT_EQ(config.config->handlers[0].id, QStringLiteral("keys"));
}

TEST(MergeDialog, EscapeCancels) {
    ensureWidgetsApp(14);
    XmlMerge merge(parse(kBase), parse(replaced(kBase, "\"44\"", "\"50\"")),
                   parse(replaced(kBase, "\"44\"", "\"52\"")));
    MergeDialog dialog(QStringLiteral("quadrobot.xml"), &merge);
    dialog.show();
    QApplication::setActiveWindow(&dialog);
    ASSERT_TRUE(QTest::qWaitForWindowActive(&dialog));
    press(Qt::Key_Escape);
    EXPECT_EQ(dialog.result(), QDialog::Rejected);
    EXPECT_FALSE(merge.result());
}

class MergeWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureWidgetsApp(14);
        ASSERT_TRUE(m_dir.isValid());
        m_config = copyShippedConfig(m_dir.filePath(QStringLiteral("edit")));
        m_path = QDir(m_config).filePath(QStringLiteral("quadrobot.xml"));
        m_list = QDir(m_config).filePath(QStringLiteral("lists/main.xml"));
        m_catalog = std::make_unique<PluginCatalog>(
            QStringList{QStringLiteral(QUADROBOT_PLUGIN_DIR)});
        m_catalog->scan();
        m_store = std::make_unique<ProfileStore>(m_dir.filePath(QStringLiteral("profiles")));
        m_window = std::make_unique<MainWindow>(m_catalog.get(), m_store.get(), m_config);
        ASSERT_TRUE(m_window->openConfig(m_path)) << m_window->statusText().toStdString();
        m_window->show();
        QApplication::setActiveWindow(m_window.get());
        ASSERT_TRUE(QTest::qWaitForWindowActive(m_window.get()));
    }
    void TearDown() override { m_window.reset(); }

    /// Answers the merge dialog when it opens (it is modal): \a keys to the focused widget.
    void answerDialog(QList<Qt::Key> keys, int attempts = 0) {
        QTimer::singleShot(20, m_window.get(), [this, keys, attempts] {
            auto *dialog = qobject_cast<MergeDialog *>(QApplication::activeModalWidget());
            QWidget *focus = QApplication::focusWidget();
            if (!dialog || !focus || !dialog->isAncestorOf(focus)) {
                if (dialog)
                    QApplication::setActiveWindow(dialog);
                if (attempts > 500) { // 10 s: never hang the suite on a dialog
                    ADD_FAILURE() << "the merge dialog never took the keyboard focus";
                    if (dialog)
                        dialog->reject();
                    return;
                }
                answerDialog(keys, attempts + 1); // not open (or not focused) yet
                return;
            }
            m_dialogShown = true;
            for (Qt::Key k : keys)
                press(k);
            press(Qt::Key_Return, Qt::ControlModifier);
            if (dialog->isVisible()) {
                ADD_FAILURE() << "Ctrl+Return did not merge";
                dialog->reject();
            }
        });
    }

    /// Presses Tab until the widget named \a name has the focus (false: not reachable).
    bool tabTo(const QString &name) {
        for (int i = 0; i < 120; ++i) {
            QWidget *f = QApplication::focusWidget();
            if (f && f->objectName() == name)
                return true;
            press(Qt::Key_Tab);
        }
        return false;
    }

    QTemporaryDir m_dir;
    QString m_config;
    QString m_path;
    QString m_list;
    bool m_dialogShown = false;
    std::unique_ptr<PluginCatalog> m_catalog;
    std::unique_ptr<ProfileStore> m_store;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(MergeWindowTest, MergeCombinesTheMainFileAndAListThenSavesWithBackups) {
    ConfigModel *model = m_window->model();
    // The therapist's edits: a larger font (also changed on disk), slower scan, a list title.
    model->setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"), QStringLiteral("80"));
    model->setHandlerParam(1, QStringLiteral("interval"), QStringLiteral("2000"));
    QString error;
    ASSERT_TRUE(m_window->listPage()->openList(m_list, &error)) << error.toStdString();
    ListModel *list = m_window->listPage()->currentModel();
    ASSERT_TRUE(list);
    list->setListAttribute(QStringLiteral("title"), QStringLiteral("What do you need?"));

    // Meanwhile another editor changes both files.
    auto theirs = replaced(readAll(m_path), "fontSize=\"44\"", "fontSize=\"48\"");
    theirs = replaced(theirs, "highlightColor=\"#ffd400\"", "highlightColor=\"#ff8800\"");
    writeAll(m_path, theirs);
    const auto theirList = replaced(readAll(m_list), "name=\"Glasses\"", "name=\"Spectacles\"");
    writeAll(m_list, theirList);

    press(Qt::Key_S, Qt::ControlModifier);
    ASSERT_TRUE(m_window->conflictShown());
    EXPECT_EQ(readAll(m_path), theirs) << "saved over the change on disk";
    // The one conflict (font size): T takes the disk's 48.
    answerDialog({Qt::Key_T});
    ASSERT_TRUE(tabTo(QStringLiteral("conflictMerge"))); // the bar's "Merge both…"
    press(Qt::Key_Space);
    EXPECT_TRUE(m_dialogShown);
    EXPECT_FALSE(m_window->conflictShown()) << m_window->statusText().toStdString();
    EXPECT_TRUE(m_window->statusText().contains(QStringLiteral("Merged")))
        << m_window->statusText().toStdString();
    EXPECT_FALSE(model->isModified());

    // The app's own loaders read both sides' changes.
    const auto loaded = loadAppConfig(m_path);
    ASSERT_TRUE(loaded.config) << loaded.errors.value(0).toString().toStdString();
    EXPECT_EQ(loaded.config->style.fontSize, 48);
    EXPECT_EQ(loaded.config->style.highlightColor, QStringLiteral("#ff8800"));
    EXPECT_EQ(loaded.config->handlers[1].params.value(QStringLiteral("interval")),
              QStringLiteral("2000"));
    const auto items = loadItemList(m_list);
    ASSERT_TRUE(items.list) << items.errors.value(0).toString().toStdString();
    EXPECT_EQ(items.list->title, QStringLiteral("What do you need?"));
    EXPECT_EQ(items.list->items[7].name, QStringLiteral("Spectacles"));
    // The versions on disk that were merged are the backups; comments are still there.
    EXPECT_EQ(readAll(m_path + QStringLiteral(".bak")), theirs);
    EXPECT_EQ(readAll(m_list + QStringLiteral(".bak")), theirList);
    EXPECT_TRUE(readAll(m_path).contains("Quadrobot default configuration"));
}

TEST_F(MergeWindowTest, AnInvalidMergeIsNotSaved) {
    ConfigModel *model = m_window->model();
    model->setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"), QStringLiteral("80"));
    // On disk the start screen now names a screen that Settings' version does not have after
    // the therapist removed... simply one that does not exist: the merge takes it (no
    // conflict), and validation must stop the save.
    const auto theirs = replaced(readAll(m_path), "start=\"main\"", "start=\"nowhere\"");
    writeAll(m_path, theirs);
    press(Qt::Key_S, Qt::ControlModifier);
    ASSERT_TRUE(m_window->conflictShown());
    EXPECT_FALSE(m_window->merge());
    EXPECT_EQ(readAll(m_path), theirs);
    EXPECT_FALSE(QFile::exists(m_path + QStringLiteral(".bak")));
    EXPECT_TRUE(model->isModified());
    EXPECT_EQ(model->attribute(QStringLiteral("screens"), QStringLiteral("start")),
              QStringLiteral("nowhere"));
    EXPECT_EQ(model->attribute(QStringLiteral("style"), QStringLiteral("fontSize")),
              QStringLiteral("80"));
    EXPECT_TRUE(m_window->statusText().contains(QStringLiteral("nowhere")))
        << m_window->statusText().toStdString();
    // Fixed in the form, it saves over the version it merged with.
    model->setAttribute(QStringLiteral("screens"), QStringLiteral("start"), QStringLiteral("main"));
    EXPECT_TRUE(m_window->save()) << m_window->statusText().toStdString();
}

} // namespace
