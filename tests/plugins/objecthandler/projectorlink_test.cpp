// SPDX-License-Identifier: GPL-3.0-or-later
// ObjectHandler + projector (issue 11): without a calibration the list keeps working and
// says the projector is not calibrated; with one, the ObjectSelector's current item is the
// highlighted object.
#include "objecthandler.h"
#include "objectlistmodel.h"

#include "quadrobot/core/objectselector.h"
#include "quadrobot/vision/procam_calibration.h"
#include "quadrobot/vision/rgbd_source.h"

#include "../../vision/objects/synthetic_scene.h"
#include "../../vision/procam/xvfb_display.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::plugins;
using quadrobot::vision::testing::SyntheticScene;

namespace {

void ensureApp() {
    static int argc = 1;
    static char name[] = "projectorlink_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QGuiApplication(argc, argv);
}

// One rendered frame with a can and a box on a table.
QString writeScene(const QTemporaryDir &dir) {
    SyntheticScene s;
    s.cylinders.push_back({-0.2F, 0.1F, 0.04F, 0.12F});
    s.boxes.push_back({0.2F, 0.1F, 0.08F, 0.08F, 0.1F, 10.0F});
    std::string error;
    const QString path = dir.path() + QStringLiteral("/frame_000.pcd");
    EXPECT_TRUE(vision::savePcd(path.toStdString(), s.render(1), &error)) << error;
    return path;
}

std::unique_ptr<ObjectSelectorScreen> selectorOver(QAbstractItemModel *model) {
    ScreenConfig config;
    config.id = QStringLiteral("objects");
    config.type = QStringLiteral("ObjectSelector");
    auto screen = std::make_unique<ObjectSelectorScreen>(config);
    screen->setModel(model);
    screen->enter();
    return screen;
}

} // namespace

TEST(ObjectHandlerProjector, MissingCalibrationKeepsTheListAndSaysSo) {
    ensureApp();
    QTemporaryDir dir;
    ObjectHandler::Params p;
    p.source = writeScene(dir);
    p.periodMs = 50;
    p.projector.calibration = dir.path() + QStringLiteral("/procam.yml"); // never written
    ObjectHandler handler(p);
    handler.setInstanceId(QStringLiteral("objects"));
    handler.start();
    auto screen = selectorOver(handler.objects());
    ASSERT_TRUE(QTest::qWaitFor([&] { return screen->count() == 2; }, 60000));
    // The list works: two items with names, the patient can move and select.
    EXPECT_FALSE(screen->itemName(0).isEmpty());
    screen->moveForward();
    EXPECT_EQ(screen->currentIndex(), 1);
    // ...and the screen says why the table is not lit.
    EXPECT_FALSE(handler.projector().active());
    EXPECT_TRUE(handler.projectorStatus().startsWith(QStringLiteral("Projector not calibrated")))
        << handler.projectorStatus().toStdString();
    EXPECT_TRUE(handler.projectorStatus().contains(QStringLiteral("no such file")));
    EXPECT_TRUE(handler.projectorStatus().contains(QStringLiteral("listed on the screen")));
    EXPECT_EQ(handler.model().notice(), handler.projectorStatus());
    EXPECT_EQ(handler.objects()->property("notice").toString(), handler.projectorStatus());
    handler.stop();
}

TEST(ObjectHandlerProjector, NoCalibrationConfiguredIsNotAnAlarm) {
    ensureApp();
    QTemporaryDir dir;
    ObjectHandler::Params p;
    p.source = writeScene(dir);
    ObjectHandler handler(p);
    handler.start();
    EXPECT_TRUE(handler.projectorStatus().contains(QStringLiteral("no calibration file")));
    handler.stop();
}

TEST(ObjectHandlerProjector, CurrentItemIsTheHighlightedObject) {
    ensureApp();
    quadrobot::testing::XvfbDisplay display;
    if (display.name().empty())
        GTEST_SKIP() << "no X display and no Xvfb for the projector window";
    QTemporaryDir dir;
    const QString calibration = dir.path() + QStringLiteral("/procam.yml");
    std::string error;
    ASSERT_TRUE(vision::saveCalibration(calibration.toStdString(),
                                        vision::ProcamSimulator::defaultParams().truth, &error))
        << error;
    ObjectHandler::Params p;
    p.source = writeScene(dir);
    p.periodMs = 50;
    p.projector.calibration = calibration;
    p.projector.monitor = 0; // Xvfb's only screen
    ObjectHandler handler(p);
    handler.start();
    ASSERT_TRUE(handler.projector().active()) << handler.projectorStatus().toStdString();
    EXPECT_TRUE(handler.projectorStatus().startsWith(QStringLiteral("Projector highlights on")));
    EXPECT_TRUE(handler.model().notice().isEmpty());
    auto screen = selectorOver(handler.objects());
    ASSERT_TRUE(QTest::qWaitFor([&] { return screen->count() == 2; }, 60000));
    const int id0 = handler.model().entry(0)->object.id;
    const int id1 = handler.model().entry(1)->object.id;
    EXPECT_EQ(handler.projector().currentId(), id0);
    screen->moveForward();
    EXPECT_EQ(handler.projector().currentId(), id1);
    screen->moveForward(); // circular
    EXPECT_EQ(handler.projector().currentId(), id0);
    handler.stop();
}
