// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/configmodel.h"

#include "quadrobot/core/plugincatalog.h"
#include "qt_test_env.h"
#include "settings_test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

bool hasError(const QList<FieldError> &errors, const QString &field, bool warning = false) {
    for (const auto &e : errors) {
        if (e.field == field && e.warning == warning)
            return true;
    }
    return false;
}

QString describe(const QList<FieldError> &errors) {
    QString s;
    for (const auto &e : errors)
        s += e.field + (e.warning ? QStringLiteral(" (warning): ") : QStringLiteral(": ")) +
             e.message + QLatin1Char('\n');
    return s;
}

const char *kWithUnknowns = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- a therapist's note before the root -->
<quadrobot version="1" vendor="clinic">
    <!-- switches for Ana -->
    <handlers>
        <handler plugin="KeySwitch" id="keys" colour="blue">
            <param name="selectKeys" value="Space"/>
            <!-- the old value was Return -->
            <param name="debounce">200</param>
            <calibration date="2026-11-01">kept as it is</calibration>
        </handler>
    </handlers>
    <future><thing a="1" b="2"/></future>
    <screens start="yesno">
        <screen id="yesno" type="YesNoSelector" dwell="900" scanDelay="1500"/>
    </screens>
</quadrobot>
)";

class ConfigModelTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing_env::ensureApp();
        ASSERT_TRUE(m_dir.isValid());
        m_catalog = std::make_unique<PluginCatalog>(QStringList{QStringLiteral(QUADROBOT_PLUGIN_DIR)});
        m_catalog->scan();
    }
    QTemporaryDir m_dir;
    std::unique_ptr<PluginCatalog> m_catalog;
};

} // namespace

// Every shipped configuration: load -> save -> load gives the same tree and the same typed
// configuration, and the second save is byte-identical to the first.
TEST_F(ConfigModelTest, RoundTripsEveryShippedConfiguration) {
    const QString root = copyShippedConfig(m_dir.path());
    int checked = 0;
    for (const QString &name : QDir(root).entryList({QStringLiteral("*.xml")}, QDir::Files)) {
        const QString path = QDir(root).filePath(name);
        ConfigError error;
        auto original = XmlDocument::load(path, &error);
        ASSERT_TRUE(original) << error.toString().toStdString();

        ConfigModel model(m_catalog.get());
        ASSERT_TRUE(model.load(path, &error)) << error.toString().toStdString();
        const auto problems = model.validate();
        for (const auto &p : problems)
            EXPECT_TRUE(p.warning) << name.toStdString() << ": " << p.message.toStdString();
        QString message;
        // Force a write although nothing changed: that is the round trip under test.
        ASSERT_EQ(model.save(&message), ConfigModel::SaveResult::Saved) << message.toStdString();
        const QByteArray first = readAll(path);
        EXPECT_TRUE(QFile::exists(path + QStringLiteral(".bak")));

        auto reread = XmlDocument::load(path, &error);
        ASSERT_TRUE(reread) << error.toString().toStdString();
        EXPECT_TRUE(sameDocument(*original, *reread)) << name.toStdString();
        EXPECT_EQ(loadAppConfig(path).config.has_value(), true);

        ConfigModel again(m_catalog.get());
        ASSERT_TRUE(again.load(path, &error));
        ASSERT_EQ(again.save(&message), ConfigModel::SaveResult::Saved);
        EXPECT_EQ(readAll(path), first) << name.toStdString();
        ++checked;
    }
    EXPECT_GE(checked, 2);
}

TEST_F(ConfigModelTest, KeepsUnknownElementsAttributesAndCommentsThroughEdits) {
    const QString path = m_dir.filePath(QStringLiteral("ana.xml"));
    writeAll(path, kWithUnknowns);
    ConfigModel model(m_catalog.get());
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error)) << error.toString().toStdString();
    model.setHandlerParam(0, QStringLiteral("debounce"), QStringLiteral("250"));
    model.setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"), QStringLiteral("60"));
    QString message;
    ASSERT_EQ(model.save(&message), ConfigModel::SaveResult::Saved) << message.toStdString();

    const QString saved = QString::fromUtf8(readAll(path));
    for (const char *kept : {"a therapist's note before the root", "vendor=\"clinic\"",
                             "switches for Ana", "colour=\"blue\"", "the old value was Return",
                             "<calibration date=\"2026-11-01\">kept as it is</calibration>",
                             "<thing a=\"1\" b=\"2\"/>", "dwell=\"900\"", "scanDelay=\"1500\""})
        EXPECT_TRUE(saved.contains(QString::fromUtf8(kept))) << kept << "\n" << saved.toStdString();
    // The text form of <param> stays a text form, with the new value.
    EXPECT_TRUE(saved.contains(QStringLiteral("<param name=\"debounce\">250</param>")))
        << saved.toStdString();
    const auto loaded = loadAppConfig(path);
    ASSERT_TRUE(loaded.config);
    EXPECT_EQ(loaded.config->style.fontSize, 60);
    EXPECT_EQ(loaded.config->handlers.at(0).params.value(QStringLiteral("debounce")),
              QStringLiteral("250"));
}

TEST_F(ConfigModelTest, EditsHandlersFuserAndScreens) {
    const QString path = QDir(copyShippedConfig(m_dir.path())).filePath(QStringLiteral("quadrobot.xml"));
    ConfigModel model(m_catalog.get());
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error));
    ASSERT_EQ(model.handlerCount(), 2);
    const int added = model.addHandler(QStringLiteral("AutoScroll"));
    EXPECT_EQ(model.handler(added).id, QStringLiteral("autoscroll2")); // ids stay unique
    model.setHandlerParam(added, QStringLiteral("interval"), QStringLiteral("3000"));
    model.setHandlerEnabled(0, false);
    ASSERT_TRUE(model.moveHandler(added, 0));
    model.removeHandler(2); // the original autoscroll, now third
    model.setAttribute(QStringLiteral("screens"), QStringLiteral("start"), QStringLiteral("yesno"));
    const int screen = model.addScreen(QStringLiteral("painmap"), QStringLiteral("CustomList"));
    model.setScreenAttribute(screen, QStringLiteral("dwellTime"), QStringLiteral("1200"));
    EXPECT_TRUE(model.isModified());
    QString message;
    ASSERT_EQ(model.save(&message), ConfigModel::SaveResult::Saved) << message.toStdString();
    EXPECT_FALSE(model.isModified());

    const auto loaded = loadAppConfig(path);
    ASSERT_TRUE(loaded.config) << (loaded.errors.isEmpty() ? std::string()
                                                            : loaded.errors[0].toString().toStdString());
    const AppConfig &c = *loaded.config;
    ASSERT_EQ(c.handlers.size(), 2);
    EXPECT_EQ(c.handlers[0].id, QStringLiteral("autoscroll2"));
    EXPECT_EQ(c.handlers[0].params.value(QStringLiteral("interval")), QStringLiteral("3000"));
    EXPECT_EQ(c.handlers[1].id, QStringLiteral("keyboard"));
    EXPECT_FALSE(c.handlers[1].enabled);
    EXPECT_EQ(c.startScreen, QStringLiteral("yesno"));
    ASSERT_TRUE(c.screen(QStringLiteral("painmap")));
    EXPECT_EQ(c.screen(QStringLiteral("painmap"))->properties.value(QStringLiteral("dwellTime")),
              QStringLiteral("1200"));
}

// One test per kind of field: the error names the field the page shows it next to.
TEST_F(ConfigModelTest, ReportsValidationErrorsPerField) {
    const QString path = QDir(copyShippedConfig(m_dir.path())).filePath(QStringLiteral("quadrobot.xml"));
    ConfigModel model(m_catalog.get());
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error));
    for (const auto &e : model.validate())
        ASSERT_TRUE(e.warning) << "the shipped file must start valid: " << e.message.toStdString();

    struct Case {
        const char *section;
        const char *key;
        const char *value;
        const char *field;
    };
    const Case cases[] = {
        {"style", "fontSize", "4", "style.fontSize"},              // integer out of range
        {"style", "fontSize", "big", "style.fontSize"},            // not a number
        {"style", "highlightColor", "#12345", "style.highlightColor"}, // colour
        {"style", "fullScreen", "maybe", "style.fullScreen"},      // boolean
        {"style", "theme", "neon", "style.theme"},                 // choice
        {"logging", "level", "loud", "logging.level"},
        {"logging", "viewer", "warning,shouting", "logging.viewer"},
        {"screens", "start", "nowhere", "screens.start"},          // reference to a screen id
    };
    for (const Case &c : cases) {
        const QString section = QString::fromLatin1(c.section);
        const QString key = QString::fromLatin1(c.key);
        const QString before = model.attribute(section, key);
        model.setAttribute(section, key, QString::fromLatin1(c.value));
        const auto errors = model.validate();
        EXPECT_TRUE(hasError(errors, QString::fromLatin1(c.field)))
            << c.field << "=" << c.value << "\n" << describe(errors).toStdString();
        QString message;
        EXPECT_EQ(model.save(&message), ConfigModel::SaveResult::Invalid) << c.field;
        model.setAttribute(section, key, before);
    }

    // Plugin parameters are checked against the plugin's metadata (type and range).
    model.setHandlerParam(1, QStringLiteral("interval"), QStringLiteral("50"));
    auto errors = model.validate();
    EXPECT_TRUE(hasError(errors, QStringLiteral("handler:1.param:interval")))
        << describe(errors).toStdString();
    EXPECT_TRUE(describe(errors).contains(QStringLiteral("below the minimum")));
    model.setHandlerParam(1, QStringLiteral("interval"), QStringLiteral("fast"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("handler:1.param:interval")));
    model.setHandlerParam(1, QStringLiteral("interval"), QStringLiteral("1500"));
    model.setHandlerParam(0, QStringLiteral("forwardButton"), QStringLiteral("thumb"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("handler:0.param:forwardButton")));
    model.unsetHandlerParam(0, QStringLiteral("forwardButton"));

    // Two instances with the same id.
    model.setHandlerId(1, QStringLiteral("keyboard"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("handler:1.id")))
        << describe(model.validate()).toStdString();
    model.setHandlerId(1, QStringLiteral("autoscroll"));

    // A screen whose list would not load, and a duplicate screen id.
    model.setScreenAttribute(0, QStringLiteral("list"), QStringLiteral("lists/missing.xml"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("screen:0.list")));
    model.setScreenAttribute(0, QStringLiteral("list"), QStringLiteral("lists/main.xml"));
    const QString originalId = model.screenAttribute(2, QStringLiteral("id"));
    model.setScreenAttribute(2, QStringLiteral("id"), QStringLiteral("main"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("screen:2.id")))
        << describe(model.validate()).toStdString();
    model.setScreenAttribute(2, QStringLiteral("id"), originalId);

    // A fuser that is not a fuser; an unknown plugin is only a warning (not installed here).
    model.setFuserPlugin(QStringLiteral("AutoScroll"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("fuser.plugin")));
    model.setFuserPlugin(QStringLiteral("NaiveFuser"));
    model.addHandler(QStringLiteral("EyeTribeNotHere"));
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("handler:2.plugin"), true));
    model.removeHandler(2);

    for (const auto &e : model.validate())
        EXPECT_TRUE(e.warning) << e.field.toStdString() << ": " << e.message.toStdString();
    QString message;
    EXPECT_EQ(model.save(&message), ConfigModel::SaveResult::Saved) << message.toStdString();
}

TEST_F(ConfigModelTest, InvalidSaveLeavesTheFileUntouched) {
    const QString path = QDir(copyShippedConfig(m_dir.path())).filePath(QStringLiteral("quadrobot.xml"));
    const QByteArray before = readAll(path);
    ConfigModel model(m_catalog.get());
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error));
    // Removing every handler would leave the patient without any input.
    model.removeHandler(1);
    model.removeHandler(0);
    QString message;
    EXPECT_EQ(model.save(&message), ConfigModel::SaveResult::Invalid);
    EXPECT_TRUE(hasError(model.validate(), QStringLiteral("handlers")))
        << describe(model.validate()).toStdString();
    EXPECT_EQ(readAll(path), before);
    EXPECT_FALSE(QFile::exists(path + QStringLiteral(".bak")));
}

TEST_F(ConfigModelTest, RefusesToOverwriteAChangeOnDiskAndOffersReload) {
    const QString path = QDir(copyShippedConfig(m_dir.path())).filePath(QStringLiteral("quadrobot.xml"));
    ConfigModel model(m_catalog.get());
    ConfigError error;
    ASSERT_TRUE(model.load(path, &error));
    model.setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"), QStringLiteral("80"));

    // Another editor changes the file meanwhile (same size, so only the content differs).
    QByteArray other = readAll(path);
    other.replace("fontSize=\"44\"", "fontSize=\"48\"");
    writeAll(path, other);
    EXPECT_TRUE(model.changedOnDisk());
    QString message;
    EXPECT_EQ(model.save(&message), ConfigModel::SaveResult::ChangedOnDisk);
    EXPECT_EQ(readAll(path), other); // nothing silently overwritten

    // Reload: the other editor's value, our unsaved edit dropped.
    ASSERT_TRUE(model.reload(&error));
    EXPECT_EQ(model.attribute(QStringLiteral("style"), QStringLiteral("fontSize")),
              QStringLiteral("48"));
    EXPECT_FALSE(model.changedOnDisk());

    // Or keep mine, explicitly.
    model.setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"), QStringLiteral("80"));
    other.replace("fontSize=\"48\"", "fontSize=\"52\"");
    writeAll(path, other);
    EXPECT_EQ(model.save(&message), ConfigModel::SaveResult::ChangedOnDisk);
    EXPECT_EQ(model.saveOverwriting(&message), ConfigModel::SaveResult::Saved);
    EXPECT_EQ(loadAppConfig(path).config->style.fontSize, 80);
    // The version it replaced is the backup.
    EXPECT_TRUE(readAll(path + QStringLiteral(".bak")).contains("fontSize=\"52\""));
}

TEST_F(ConfigModelTest, SyntaxErrorNamesFileLineColumnAndKeepsPreviousDocument) {
    const QString good = QDir(copyShippedConfig(m_dir.path())).filePath(QStringLiteral("quadrobot.xml"));
    const QString bad = m_dir.filePath(QStringLiteral("broken.xml"));
    writeAll(bad, "<quadrobot version=\"1\">\n  <handlers>\n</quadrobot>\n");
    ConfigModel model(m_catalog.get());
    ConfigError error;
    ASSERT_TRUE(model.load(good, &error));
    EXPECT_FALSE(model.load(bad, &error));
    EXPECT_TRUE(error.toString().startsWith(QStringLiteral("broken.xml:3:"))) << error.toString().toStdString();
    EXPECT_EQ(model.path(), good);
    EXPECT_EQ(model.handlerCount(), 2);
}
