// SPDX-License-Identifier: GPL-3.0-or-later
// Settings starts the projector calibration (issue 11): the Devices page of an ObjectHandler
// offers "Calibrate the projector", runs the real quadrobot-calibrate of this build by the
// keyboard, shows its output, and on success the calibration parameter names the new file.
#include "quadrobot/core/config.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/settings/calibrationpanel.h"
#include "quadrobot/settings/configmodel.h"
#include "quadrobot/settings/devicespage.h"
#include "settings_test_support.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;
using namespace settings_test;

namespace {

const QString kTool = QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot-calibrate");
const QString kGrayCode = QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/procam/graycode");

QString paramOf(const HandlerEntry &h, const QString &name) {
    for (const auto &p : h.params)
        if (p.first == name)
            return p.second;
    return {};
}

} // namespace

TEST(CalibrationPanel, DevicesPageRunsTheCalibrationAndSetsTheFile) {
    ensureWidgetsApp();
    if (!QFileInfo::exists(kGrayCode + QStringLiteral("/capture_0")))
        GTEST_SKIP() << "no Gray-code captures in " << kGrayCode.toStdString();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString config = dir.filePath(QStringLiteral("quadrobot.xml"));
    ASSERT_TRUE(QFile::copy(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/quadrobot.xml"), config));
    PluginCatalog catalog(QStringList{QStringLiteral(QUADROBOT_PLUGIN_DIR)});
    catalog.scan();
    ASSERT_NE(catalog.find(QStringLiteral("ObjectHandler")), nullptr);
    ConfigModel model(&catalog);
    ConfigError error;
    ASSERT_TRUE(model.load(config, &error));
    const int index = model.addHandler(QStringLiteral("ObjectHandler"));
    DevicesPage page(&model, &catalog);
    page.resize(1000, 1400);
    page.show();
    page.setCurrentHandler(index);
    auto *panel = page.findChild<CalibrationPanel *>();
    ASSERT_NE(panel, nullptr) << "the ObjectHandler's editor offers the calibration";
    panel->setProgram(kTool);
    const QString out = dir.filePath(QStringLiteral("calib/procam.yml")); // folder made on run
    QStringList captures;
    for (int i = 0; i < 3; ++i)
        captures << kGrayCode + QStringLiteral("/capture_%1").arg(i);
    panel->setFields(QStringLiteral("graycode"), captures, QStringLiteral("9x7"),
                     QStringLiteral("75"), QStringLiteral("2048x1536"), out,
                     {QStringLiteral("--graycode-step"), QStringLiteral("2")});
    QSignalSpy done(panel, &CalibrationPanel::finished);
    // By the keyboard: focus the Run button and press Space.
    panel->runButton()->setFocus();
    QTest::keyClick(panel->runButton(), Qt::Key_Space);
    EXPECT_TRUE(panel->running() || !done.isEmpty());
    ASSERT_TRUE(done.wait(120000)) << panel->output().toStdString();
    EXPECT_TRUE(done.front().front().toBool()) << panel->output().toStdString();
    EXPECT_TRUE(panel->output().contains(QStringLiteral("RMS camera"))) << "output shown";
    EXPECT_TRUE(panel->status().startsWith(QStringLiteral("Calibrated")))
        << panel->status().toStdString();
    EXPECT_TRUE(QFileInfo::exists(out));
    EXPECT_EQ(paramOf(model.handler(index), QStringLiteral("calibration")), out);
    EXPECT_TRUE(panel->runButton()->isEnabled());
    panel->grab().save(QStringLiteral(QUADROBOT_BINARY_DIR "/settings_calibration_panel.png"));
}

TEST(CalibrationPanel, FailureSaysWhyAndChangesNothing) {
    ensureWidgetsApp();
    CalibrationPanel panel;
    panel.setProgram(kTool);
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("procam.yml"));
    panel.setFields(QStringLiteral("dots"), {QStringLiteral("/nonexistent/captures")},
                    QStringLiteral("4x11"), QStringLiteral("20"), QStringLiteral("1024x768"), out);
    QSignalSpy calibrated(&panel, &CalibrationPanel::calibrated);
    QSignalSpy done(&panel, &CalibrationPanel::finished);
    panel.run();
    ASSERT_TRUE(done.wait(30000));
    EXPECT_FALSE(done.front().front().toBool());
    EXPECT_TRUE(calibrated.isEmpty());
    EXPECT_EQ(panel.status().toStdString(),
              "Calibration failed (exit 1): quadrobot-calibrate: /nonexistent/captures: not a "
              "folder");
    EXPECT_FALSE(QFileInfo::exists(out));

    panel.setProgram(dir.filePath(QStringLiteral("no-such-tool")));
    done.clear();
    panel.run();
    ASSERT_TRUE(done.wait(10000));
    EXPECT_TRUE(panel.status().startsWith(QStringLiteral("Calibration could not start")))
        << panel.status().toStdString();
    EXPECT_TRUE(panel.runButton()->isEnabled());
}
