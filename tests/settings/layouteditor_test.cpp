// SPDX-License-Identifier: GPL-3.0-or-later
// The keyboard layout editor (page 7) driven by the keyboard alone, as a therapist who cannot
// use a mouse would: keys go to the focused widget, Tab is the only way between fields. The
// saved files are then read back the way the app reads them.
#include "quadrobot/core/config.h"
#include "quadrobot/core/keyboardlayout.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/core/textinput.h"
#include "quadrobot/settings/fieldeditors.h"
#include "quadrobot/settings/keyboardcanvas.h"
#include "quadrobot/settings/keyboardpreview.h"
#include "quadrobot/settings/layouteditorpage.h"
#include "quadrobot/settings/mainwindow.h"
#include "quadrobot/settings/profilestore.h"
#include "settings_test_support.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QKeyEvent>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

QList<QStringList> labels(const QVariantList &keyRows) {
    QList<QStringList> out;
    for (const QVariant &row : keyRows) {
        QStringList r;
        for (const QVariant &k : row.toList())
            r.append(k.toMap().value(QStringLiteral("label")).toString());
        out.append(r);
    }
    return out;
}

QList<QStringList> labels(const KeyboardLayout &layout) {
    QList<QStringList> out;
    for (const auto &row : layout.rows) {
        QStringList r;
        for (const auto &k : row)
            r.append(k.label);
        out.append(r);
    }
    return out;
}

/// The same window set-up as pages_test.cpp: a copy of the shipped configuration, the real
/// plugins, the window at 14 pt.
class LayoutEditorTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureWidgetsApp(14);
        ASSERT_TRUE(m_dir.isValid());
        m_config = copyShippedConfig(m_dir.filePath(QStringLiteral("edit")));
        m_path = QDir(m_config).filePath(QStringLiteral("quadrobot.xml"));
        m_catalog = std::make_unique<PluginCatalog>(QStringList{QStringLiteral(QUADROBOT_PLUGIN_DIR)});
        m_catalog->scan();
        m_store = std::make_unique<ProfileStore>(m_dir.filePath(QStringLiteral("profiles")));
        m_window = std::make_unique<MainWindow>(m_catalog.get(), m_store.get(), m_config);
        ASSERT_TRUE(m_window->openConfig(m_path)) << m_window->statusText().toStdString();
        m_window->show();
        QApplication::setActiveWindow(m_window.get());
        ASSERT_TRUE(QTest::qWaitForWindowActive(m_window.get()));
        m_t9 = QDir(m_config).filePath(QStringLiteral("layouts/t9.xml"));
        m_t9Original = readAll(m_t9);
    }
    void TearDown() override { m_window.reset(); }

    void press(Qt::Key key, Qt::KeyboardModifiers mods = Qt::NoModifier) {
        QWidget *target = QApplication::focusWidget();
        QTest::keyClick(target ? target : m_window.get(), key, mods);
        QApplication::processEvents();
    }
    /// Typed text; letters beyond ASCII (ä, ą) arrive as a keyboard layout delivers them: a
    /// key event carrying the text, with no Qt key code.
    void type(const QString &text) {
        for (const QChar c : text) {
            QWidget *w = QApplication::focusWidget();
            if (c.unicode() < 0x80) {
                QTest::keyClick(w, c.toLatin1());
            } else {
                QKeyEvent down(QEvent::KeyPress, Qt::Key_unknown, Qt::NoModifier, QString(c));
                QKeyEvent up(QEvent::KeyRelease, Qt::Key_unknown, Qt::NoModifier, QString(c));
                QApplication::sendEvent(w, &down);
                QApplication::sendEvent(w, &up);
            }
        }
        QApplication::processEvents();
    }
    bool tabTo(const QString &name) {
        for (int i = 0; i < 120; ++i) {
            QWidget *f = QApplication::focusWidget();
            if (f && f->objectName() == name)
                return true;
            press(Qt::Key_Tab);
        }
        return false;
    }
    void shot(const QString &name) {
        QApplication::processEvents();
        const QString dir = QStringLiteral(QUADROBOT_BINARY_DIR "/settings-screenshots");
        QDir().mkpath(dir);
        EXPECT_TRUE(m_window->grab().save(dir + QStringLiteral("/settings-%1.png").arg(name)));
    }
    template <typename T>
    T *find(const QString &name) {
        return m_window->findChild<T *>(name);
    }
    LayoutEditorPage *page() const { return m_window->layoutPage(); }

    QTemporaryDir m_dir;
    QString m_config;
    QString m_path;
    QString m_t9;
    QByteArray m_t9Original;
    std::unique_ptr<PluginCatalog> m_catalog;
    std::unique_ptr<ProfileStore> m_store;
    std::unique_ptr<MainWindow> m_window;
};

} // namespace

TEST_F(LayoutEditorTest, ATherapistMakesALayoutByKeyboardAndTheAppLoadsIt) {
    press(Qt::Key_7, Qt::ControlModifier);
    auto *files = qobject_cast<QComboBox *>(QApplication::focusWidget());
    ASSERT_TRUE(files);
    ASSERT_EQ(files->objectName(), QStringLiteral("layoutFile"));
    EXPECT_EQ(files->currentText(), QStringLiteral("layouts/t9.xml")); // the keyboard screen's

    // A copy of T9 under a new name, written at once; the name field takes the typing.
    ASSERT_TRUE(tabTo(QStringLiteral("newLayoutName")));
    type(QStringLiteral("t9-big"));
    press(Qt::Key_Return);
    const QString big = QDir(m_config).filePath(QStringLiteral("layouts/t9-big.xml"));
    ASSERT_TRUE(QFile::exists(big));
    EXPECT_EQ(files->currentText(), QStringLiteral("layouts/t9-big.xml"));
    ASSERT_EQ(QApplication::focusWidget()->objectName(), QStringLiteral("layout.name"));
    type(QStringLiteral("T9 large"));

    ASSERT_TRUE(tabTo(QStringLiteral("layout.multitapTimeout")));
    press(Qt::Key_Up); // 1500 -> 1600 ms
    EXPECT_EQ(qobject_cast<QSpinBox *>(QApplication::focusWidget())->value(), 1600);
    ASSERT_TRUE(tabTo(QStringLiteral("special.clear")));
    press(Qt::Key_Space); // no Clear key on this keyboard
    EXPECT_FALSE(page()->currentModel()->hasAction(QStringLiteral("clear")));

    // A new T9 group after "def 3", then into the row below, then that row one down.
    ASSERT_TRUE(tabTo(QStringLiteral("keyboardCanvas")));
    KeyboardCanvas *canvas = page()->canvas();
    press(Qt::Key_End);
    EXPECT_EQ(canvas->currentColumn(), 2);
    press(Qt::Key_Insert);
    ASSERT_EQ(QApplication::focusWidget()->objectName(), QStringLiteral("key.chars"));
    type(QStringLiteral("äöü"));
    ASSERT_TRUE(tabTo(QStringLiteral("key.label")));
    type(QStringLiteral("ÄÖÜ"));
    EXPECT_EQ(find<QLabel>(QStringLiteral("key.taps"))->text(),
              QStringLiteral("Taps give ä → ö → ü, then ä again"));
    ASSERT_TRUE(tabTo(QStringLiteral("keyboardCanvas")));
    EXPECT_EQ(canvas->currentRow(), 0);
    EXPECT_EQ(canvas->currentColumn(), 3);
    press(Qt::Key_Down, Qt::ControlModifier);
    press(Qt::Key_Down, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(canvas->currentRow(), 2);
    EXPECT_EQ(canvas->currentColumn(), 3);

    // The keyboard screen uses it, with Delete following the last key.
    ASSERT_TRUE(tabTo(QStringLiteral("layoutScreen")));
    EXPECT_EQ(qobject_cast<QComboBox *>(QApplication::focusWidget())->currentText(),
              QStringLiteral("keyboard"));
    ASSERT_TRUE(tabTo(QStringLiteral("assignLayout")));
    press(Qt::Key_Space);
    const int keyboard = int(m_window->model()->screenIds().indexOf(QStringLiteral("keyboard")));
    EXPECT_EQ(m_window->model()->screenAttribute(keyboard, QStringLiteral("layout")),
              QStringLiteral("layouts/t9-big.xml"));
    EXPECT_TRUE(find<QLabel>(QStringLiteral("layoutAssignment"))->text().contains(
        QStringLiteral("uses this layout")));
    ASSERT_TRUE(tabTo(QStringLiteral("screen.deleteAfterLastKey")));
    press(Qt::Key_Space);

    // Try it as the patient: forward to "abc 2", two taps give "b", Delete is next.
    ASSERT_TRUE(tabTo(QStringLiteral("keyboardPreview")));
    KeyboardPreview *preview = page()->preview();
    ASSERT_TRUE(preview->screen());
    EXPECT_EQ(labels(preview->screen()->keyRows()).value(2),
              (QStringList{QStringLiteral("ghi 4"), QStringLiteral("jkl 5"), QStringLiteral("mno 6"),
                           QStringLiteral("ÄÖÜ")}));
    press(Qt::Key_Right);
    press(Qt::Key_Space);
    press(Qt::Key_Space);
    EXPECT_EQ(preview->typedText(), QStringLiteral("b"));
    press(Qt::Key_Right);
    EXPECT_EQ(preview->screen()->itemName(preview->screen()->currentIndex()),
              QStringLiteral("Delete"));
    shot(QStringLiteral("keyboards"));
    press(Qt::Key_Space);
    EXPECT_EQ(preview->typedText(), QString());

    press(Qt::Key_S, Qt::ControlModifier);
    ASSERT_TRUE(m_window->statusText().startsWith(QStringLiteral("Saved")))
        << m_window->statusText().toStdString();
    EXPECT_TRUE(page()->modifiedLayouts().isEmpty());
    EXPECT_TRUE(QFile::exists(big + QStringLiteral(".bak")));
    EXPECT_EQ(readAll(m_t9), m_t9Original); // the copy's source is untouched

    // What the app loads: the configuration, then the keyboard screen from its registry.
    const auto loaded = loadAppConfig(m_path);
    ASSERT_TRUE(loaded.config) << m_window->statusText().toStdString();
    const ScreenConfig *sc = loaded.config->screen(QStringLiteral("keyboard"));
    ASSERT_TRUE(sc);
    EXPECT_EQ(sc->properties.value(QStringLiteral("layout")), QStringLiteral("layouts/t9-big.xml"));
    EXPECT_EQ(sc->properties.value(QStringLiteral("deleteAfterLastKey")), QStringLiteral("true"));
    const auto layout = loadKeyboardLayout(sc->path(QStringLiteral("layout"), loaded.config->baseDir));
    ASSERT_TRUE(layout.layout);
    EXPECT_EQ(layout.layout->name, QStringLiteral("T9 large"));
    EXPECT_TRUE(layout.layout->multitap);
    EXPECT_EQ(layout.layout->multitapTimeoutMs, 1600);
    EXPECT_EQ(labels(*layout.layout),
              (QList<QStringList>{
                  {QStringLiteral(".,?! 1"), QStringLiteral("abc 2"), QStringLiteral("def 3")},
                  {QStringLiteral("pqrs 7"), QStringLiteral("tuv 8"), QStringLiteral("wxyz 9")},
                  {QStringLiteral("ghi 4"), QStringLiteral("jkl 5"), QStringLiteral("mno 6"),
                   QStringLiteral("ÄÖÜ")},
                  {QStringLiteral("Space"), QStringLiteral("Delete"), QStringLiteral("Exit"),
                   QStringLiteral("Speak")}}));
    EXPECT_EQ(layout.layout->rows[2][3].chars, QStringLiteral("äöü"));
    QString error;
    auto screen = ScreenRegistry::create(*sc, *loaded.config, &error);
    ASSERT_TRUE(screen) << error.toStdString();
    auto *textInput = qobject_cast<TextInputScreen *>(screen.get());
    ASSERT_TRUE(textInput);
    EXPECT_EQ(textInput->layoutName(), QStringLiteral("T9 large"));
    EXPECT_EQ(textInput->multitapTimeoutMs(), 1600);
}

TEST_F(LayoutEditorTest, AProblemIsShownOnTheKeyWithFileLineColumnAndNothingIsSaved) {
    press(Qt::Key_7, Qt::ControlModifier);
    ASSERT_TRUE(tabTo(QStringLiteral("keyboardCanvas")));
    press(Qt::Key_Down); // "ghi 4"
    KeyboardCanvas *canvas = page()->canvas();
    ASSERT_EQ(canvas->currentRow(), 1);
    ASSERT_EQ(canvas->currentColumn(), 0);
    ASSERT_TRUE(tabTo(QStringLiteral("key.chars")));
    press(Qt::Key_A, Qt::ControlModifier);
    press(Qt::Key_Backspace); // a text key with nothing to type
    auto *message = find<FieldMessage>(QStringLiteral("key.message"));
    ASSERT_TRUE(message);
    EXPECT_TRUE(message->isVisible());
    EXPECT_TRUE(QRegularExpression(QStringLiteral("^Problem: .*t9\\.xml:\\d+:\\d+: a text <key> "
                                                  "needs chars"))
                    .match(message->text())
                    .hasMatch())
        << message->text().toStdString();
    EXPECT_FALSE(page()->preview()->screen()); // the app could not load it either
    EXPECT_TRUE(m_window->statusText().contains(QStringLiteral("needs chars")))
        << m_window->statusText().toStdString(); // and the window's status line says so
    shot(QStringLiteral("keyboards-error"));
    press(Qt::Key_S, Qt::ControlModifier);
    EXPECT_TRUE(m_window->statusText().startsWith(QStringLiteral("Layout not saved")))
        << m_window->statusText().toStdString();
    EXPECT_EQ(readAll(m_t9), m_t9Original);
    EXPECT_FALSE(QFile::exists(m_t9 + QStringLiteral(".bak")));

    // Typed back: valid again, and saved.
    type(QStringLiteral("ghi4"));
    EXPECT_FALSE(message->isVisible());
    EXPECT_TRUE(page()->preview()->screen());
    press(Qt::Key_S, Qt::ControlModifier);
    EXPECT_TRUE(m_window->statusText().startsWith(QStringLiteral("Saved")))
        << m_window->statusText().toStdString();
    const auto layout = loadKeyboardLayout(m_t9);
    ASSERT_TRUE(layout.layout);
    EXPECT_EQ(layout.layout->rows[1][0].chars, QStringLiteral("ghi4"));
}

TEST_F(LayoutEditorTest, AKeyDraggedWithTheMouseLandsWhereItIsDropped) {
    m_window->tabs()->setCurrentWidget(page());
    KeyboardCanvas *canvas = page()->canvas();
    QApplication::processEvents();
    // "abc 2" (row 0) dropped on "jkl 5" (row 1, column 1).
    QTest::mousePress(canvas, Qt::LeftButton, {}, canvas->keyRect(0, 1).center());
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, canvas->keyRect(1, 1).center());
    LayoutModel *model = page()->currentModel();
    EXPECT_EQ(model->key(1, 1).label, QStringLiteral("abc 2"));
    EXPECT_EQ(model->key(1, 2).label, QStringLiteral("jkl 5"));
    EXPECT_EQ(model->keyCount(0), 2);
    EXPECT_EQ(canvas->currentRow(), 1);
    EXPECT_EQ(canvas->currentColumn(), 1);
    EXPECT_TRUE(m_window->windowTitle().contains(QStringLiteral("unsaved")));
}
