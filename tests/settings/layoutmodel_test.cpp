// SPDX-License-Identifier: GPL-3.0-or-later
// The keyboard layout model: what it writes is what the app's loadKeyboardLayout() reads.
#include "quadrobot/settings/layoutmodel.h"

#include "quadrobot/core/keyboardlayout.h"
#include "quadrobot/settings/configmodel.h"

#include "qt_test_env.h"
#include "settings_test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

/// Labels row by row, as the patient sees them.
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

class LayoutModelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing_env::ensureApp();
        ASSERT_TRUE(m_dir.isValid());
    }
    QString copyShipped(const QString &name) {
        const QString to = m_dir.filePath(QStringLiteral("layouts/") + name);
        writeAll(to, readAll(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/layouts/") + name));
        return to;
    }
    QTemporaryDir m_dir;
};

} // namespace

TEST_F(LayoutModelTest, EveryShippedLayoutRoundTripsAndKeepsItsComments) {
    QDirIterator it(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/layouts"), {QStringLiteral("*.xml")});
    int files = 0;
    while (it.hasNext()) {
        const QString name = QFileInfo(it.next()).fileName();
        const QString path = copyShipped(name);
        const auto before = loadKeyboardLayout(path);
        ASSERT_TRUE(before.layout) << name.toStdString();
        LayoutModel model;
        ConfigError error;
        ASSERT_TRUE(model.load(path, &error)) << error.toString().toStdString();
        // An edit and its undo, so save() really writes.
        model.setLayoutAttribute(QStringLiteral("name"), QStringLiteral("x"));
        model.setLayoutAttribute(QStringLiteral("name"), before.layout->name);
        QString message;
        ASSERT_EQ(model.save(false, &message), LayoutModel::SaveResult::Saved)
            << message.toStdString();
        const auto after = loadKeyboardLayout(path);
        ASSERT_TRUE(after.layout) << name.toStdString();
        EXPECT_EQ(labels(*after.layout), labels(*before.layout)) << name.toStdString();
        EXPECT_EQ(after.layout->multitap, before.layout->multitap);
        EXPECT_EQ(after.layout->multitapTimeoutMs, before.layout->multitapTimeoutMs);
        EXPECT_TRUE(readAll(path).contains("<!--")) << "comment lost in " << name.toStdString();
        EXPECT_TRUE(QFile::exists(path + QStringLiteral(".bak")));
        // A second save of the same tree is byte-identical.
        const QByteArray first = readAll(path);
        LayoutModel again;
        ASSERT_TRUE(again.load(path, &error));
        again.setLayoutAttribute(QStringLiteral("name"), QStringLiteral("y"));
        again.setLayoutAttribute(QStringLiteral("name"), before.layout->name);
        ASSERT_EQ(again.save(false, &message), LayoutModel::SaveResult::Saved);
        EXPECT_EQ(readAll(path), first) << name.toStdString();
        ++files;
    }
    EXPECT_GE(files, 3);
}

TEST_F(LayoutModelTest, ALayoutBuiltFromScratchIsWhatTheAppLoads) {
    const QString path = m_dir.filePath(QStringLiteral("layouts/abc.xml"));
    LayoutModel model;
    model.create(path);
    // The new layout starts with the five special keys in one row.
    ASSERT_EQ(model.rowCount(), 1);
    EXPECT_EQ(model.keyCount(0), 5);
    model.setLayoutAttribute(QStringLiteral("multitap"), QStringLiteral("true"));
    model.setLayoutAttribute(QStringLiteral("multitapTimeout"), QStringLiteral("900"));
    EXPECT_EQ(model.insertRow(0, {{}, QStringLiteral("abc"), QStringLiteral("ABC")}), 0);
    EXPECT_EQ(model.insertKey(0, 5, {{}, QStringLiteral("def"), {}}), 1);
    model.insertKey(0, 0, {QStringLiteral("space"), {}, QStringLiteral("Gap")});
    QString message;
    ASSERT_EQ(model.save(false, &message), LayoutModel::SaveResult::Saved) << message.toStdString();

    const auto loaded = loadKeyboardLayout(path);
    ASSERT_TRUE(loaded.layout);
    EXPECT_TRUE(loaded.layout->multitap);
    EXPECT_EQ(loaded.layout->multitapTimeoutMs, 900);
    EXPECT_EQ(labels(*loaded.layout),
              (QList<QStringList>{{QStringLiteral("Gap"), QStringLiteral("ABC"), QStringLiteral("def")},
                                  {QStringLiteral("Space"), QStringLiteral("Delete"),
                                   QStringLiteral("Clear"), QStringLiteral("Exit"),
                                   QStringLiteral("Speak")}}));
    EXPECT_EQ(loaded.layout->rows[0][1].chars, QStringLiteral("abc"));
    EXPECT_EQ(loaded.layout->rows[0][0].action, KeyboardKey::Action::Space);
    EXPECT_FALSE(model.isModified());
}

TEST_F(LayoutModelTest, KeysAndRowsMoveAndAnEmptiedRowGoes) {
    LayoutModel model;
    ConfigError error;
    ASSERT_TRUE(model.load(copyShipped(QStringLiteral("t9.xml")), &error));
    ASSERT_EQ(model.rowCount(), 4);
    // "abc 2" one place left: first in its row.
    EXPECT_EQ(model.moveKey(0, 1, 0, 0), qMakePair(0, 0));
    EXPECT_EQ(model.key(0, 0).label, QStringLiteral("abc 2"));
    // The last row's Exit into the row above, at its end.
    EXPECT_EQ(model.moveKey(3, 3, 2, 9), qMakePair(2, 3));
    EXPECT_EQ(model.key(2, 3).action, QStringLiteral("exit"));
    // A whole row down.
    EXPECT_EQ(model.moveRow(0, 1), 1);
    EXPECT_EQ(model.key(1, 0).label, QStringLiteral("abc 2"));
    EXPECT_EQ(model.key(0, 0).label, QStringLiteral("ghi 4"));
    // Moving every key out of a row removes the row.
    for (int i = 0; i < 3; ++i)
        model.moveKey(0, 0, 1, 0);
    EXPECT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.keyCount(0), 6);
    EXPECT_TRUE(model.isModified());
}

TEST_F(LayoutModelTest, OptionalKeysAndTheDeleteTheAppAdds) {
    LayoutModel model;
    ConfigError error;
    const QString path = copyShipped(QStringLiteral("qwerty.xml"));
    ASSERT_TRUE(model.load(path, &error));
    EXPECT_TRUE(model.hasAction(QStringLiteral("clear")));
    model.setActionPresent(QStringLiteral("clear"), false);
    model.setActionPresent(QStringLiteral("delete"), false);
    model.setActionPresent(QStringLiteral("exit"), false);
    EXPECT_FALSE(model.hasAction(QStringLiteral("clear")));
    LayoutCheck check = model.check();
    ASSERT_TRUE(check.layout);
    EXPECT_FALSE(check.hasErrors());
    // The loader puts a Delete key at the end of the last row; the editor says so, and that
    // no Exit leaves the patient on the keyboard.
    EXPECT_TRUE(check.deleteAdded);
    EXPECT_EQ(check.layout->rows.last().last().action, KeyboardKey::Action::Delete);
    QStringList notes;
    for (const auto &p : check.problems)
        notes.append(p.message);
    EXPECT_TRUE(notes.join('\n').contains(QStringLiteral("no Exit key"))) << notes.join('\n').toStdString();
    EXPECT_TRUE(notes.join('\n').contains(QStringLiteral("adds one")));
    model.setActionPresent(QStringLiteral("exit"), true);
    QString message;
    ASSERT_EQ(model.save(false, &message), LayoutModel::SaveResult::Saved);
    const auto loaded = loadKeyboardLayout(path);
    ASSERT_TRUE(loaded.layout);
    QStringList last;
    for (const auto &k : loaded.layout->rows.last())
        last.append(k.label);
    EXPECT_EQ(last, (QStringList{QStringLiteral("Space"), QStringLiteral("Speak"),
                                 QStringLiteral("Exit"), QStringLiteral("Delete")}));
}

TEST_F(LayoutModelTest, AnErrorNamesFileLineColumnAndItsKeyAndNothingIsWritten) {
    LayoutModel model;
    ConfigError error;
    const QString path = copyShipped(QStringLiteral("t9.xml"));
    const QByteArray original = readAll(path);
    ASSERT_TRUE(model.load(path, &error));
    model.setKeyAttribute(1, 2, QStringLiteral("chars"), QString()); // "mno 6" loses its group
    const LayoutCheck check = model.check();
    ASSERT_TRUE(check.hasErrors());
    EXPECT_FALSE(check.layout);
    const LayoutProblem &p = check.problems.first();
    EXPECT_EQ(p.row, 1);
    EXPECT_EQ(p.column, 2);
    // file:line:column of the key in the form the file will have on disk.
    EXPECT_TRUE(QRegularExpression(QStringLiteral("t9\\.xml:\\d+:\\d+: a text <key> needs chars"))
                    .match(p.message)
                    .hasMatch())
        << p.message.toStdString();
    QString message;
    EXPECT_EQ(model.save(false, &message), LayoutModel::SaveResult::Invalid);
    EXPECT_TRUE(message.contains(QStringLiteral("needs chars")));
    EXPECT_EQ(readAll(path), original);
    EXPECT_FALSE(QFile::exists(path + QStringLiteral(".bak")));

    // A layout-wide value out of range: the layout itself is named.
    model.setKeyAttribute(1, 2, QStringLiteral("chars"), QStringLiteral("mno6"));
    model.setLayoutAttribute(QStringLiteral("multitapTimeout"), QStringLiteral("50"));
    const LayoutCheck timeout = model.check();
    ASSERT_TRUE(timeout.hasErrors());
    EXPECT_EQ(timeout.problems.first().row, -1);
    EXPECT_TRUE(timeout.problems.first().message.contains(QStringLiteral("multitapTimeout=\"50\"")));
}

TEST_F(LayoutModelTest, ACharacterInTwoMultiTapGroupsIsANote) {
    LayoutModel model;
    ConfigError error;
    ASSERT_TRUE(model.load(copyShipped(QStringLiteral("t9.xml")), &error));
    model.setKeyAttribute(0, 2, QStringLiteral("chars"), QStringLiteral("cdef3")); // c twice
    const LayoutCheck check = model.check();
    EXPECT_FALSE(check.hasErrors());
    ASSERT_FALSE(check.problems.isEmpty());
    const auto it = std::find_if(check.problems.begin(), check.problems.end(),
                                 [](const LayoutProblem &p) { return p.row == 0; });
    ASSERT_NE(it, check.problems.end());
    EXPECT_TRUE(it->warning);
    EXPECT_EQ(it->column, 2);
    EXPECT_TRUE(it->message.contains(QStringLiteral("\"c\" is in two groups"))) << it->message.toStdString();
}

TEST_F(LayoutModelTest, AChangeOnDiskIsNeverOverwrittenSilently) {
    LayoutModel model;
    ConfigError error;
    const QString path = copyShipped(QStringLiteral("qwerty.xml"));
    ASSERT_TRUE(model.load(path, &error));
    model.setLayoutAttribute(QStringLiteral("name"), QStringLiteral("Mine"));
    QByteArray other = readAll(path);
    other.replace("name=\"QWERTY\"", "name=\"Theirs\"");
    writeAll(path, other);
    QString message;
    EXPECT_EQ(model.save(false, &message), LayoutModel::SaveResult::ChangedOnDisk);
    EXPECT_EQ(readAll(path), other);
    EXPECT_EQ(model.save(true, &message), LayoutModel::SaveResult::Saved);
    EXPECT_EQ(loadKeyboardLayout(path).layout->name, QStringLiteral("Mine"));
    EXPECT_EQ(readAll(path + QStringLiteral(".bak")), other);
}

TEST_F(LayoutModelTest, TheConfigurationRefusesATextInputWhoseLayoutDoesNotLoad) {
    copyShippedConfig(m_dir.path());
    ConfigModel config;
    ConfigError error;
    ASSERT_TRUE(config.load(m_dir.filePath(QStringLiteral("quadrobot.xml")), &error));
    const int keyboard = int(config.screenIds().indexOf(QStringLiteral("keyboard")));
    ASSERT_GE(keyboard, 0);
    auto layoutErrors = [&] {
        return ConfigModel::forField(config.validate(),
                                     QStringLiteral("screen:%1.layout").arg(keyboard));
    };
    EXPECT_TRUE(layoutErrors().isEmpty());
    config.setScreenAttribute(keyboard, QStringLiteral("layout"), QStringLiteral("layouts/none.xml"));
    ASSERT_EQ(layoutErrors().size(), 1);
    EXPECT_TRUE(layoutErrors().first().message.contains(QStringLiteral("none.xml")));
    writeAll(m_dir.filePath(QStringLiteral("layouts/none.xml")), "<layout><row/></layout>\n");
    ASSERT_EQ(layoutErrors().size(), 1);
    EXPECT_TRUE(QRegularExpression(QStringLiteral("none\\.xml:1:\\d+: the layout has no <row>"))
                    .match(layoutErrors().first().message)
                    .hasMatch())
        << layoutErrors().first().message.toStdString();
    config.removeScreenAttribute(keyboard, QStringLiteral("layout"));
    ASSERT_EQ(layoutErrors().size(), 1);
    EXPECT_TRUE(layoutErrors().first().message.contains(QStringLiteral("needs layout")));
    QString message;
    EXPECT_EQ(config.save(&message), ConfigModel::SaveResult::Invalid);
}
