// SPDX-License-Identifier: GPL-3.0-or-later
// The QML calibration view bound to a CalibrationController, against the fake server: the
// dot appears where the server is asked to sample, and the result quality is shown.
#include "calibrationcontroller.h"

#include "faketrackerserver.h"
#include "qtapp.h"

#include <QGuiApplication>
#include <QQmlComponent>
#include <QQmlEngine>
#include <QQuickItem>

#include <gtest/gtest.h>

using namespace quadrobot::eyetribe;
using namespace quadrobot::testing;

namespace {
void ensureGuiApp() {
    if (QCoreApplication::instance())
        return;
    static int argc = 1;
    static char name[] = "calibrationview_test";
    static char *argv[] = {name, nullptr};
    // Never destroyed: a static QGuiApplication torn down after main() trips over Qt's
    // already-destroyed thread storage.
    new QGuiApplication(argc, argv);
}
} // namespace

TEST(EyeTribeCalibrationView, ShowsEachPointAndTheResult) {
    ensureGuiApp();
    FakeTrackerServer server;
    ASSERT_TRUE(server.listen());
    TrackerClient::Params p;
    p.host = QStringLiteral("127.0.0.1");
    p.port = server.port();
    TrackerClient client(p);
    client.start();
    ASSERT_TRUE(waitUntil([&] { return client.isReady(); }));

    CalibrationController controller(client, {60, 60});
    QQmlEngine engine;
    QQmlComponent component(&engine, QUrl::fromLocalFile(QStringLiteral(
                                         QUADROBOT_SOURCE_DIR "/plugins/eyetribe/qml/"
                                                              "EyeTribeCalibration.qml")));
    ASSERT_TRUE(component.isReady()) << component.errorString().toStdString();
    std::unique_ptr<QObject> view(component.createWithInitialProperties(
        {{QStringLiteral("controller"), QVariant::fromValue(&controller)}}));
    ASSERT_NE(view, nullptr) << component.errorString().toStdString();
    auto *dot = view->findChild<QQuickItem *>(QStringLiteral("calibrationDot"));
    auto *message = view->findChild<QObject *>(QStringLiteral("calibrationMessage"));
    ASSERT_NE(dot, nullptr);
    ASSERT_NE(message, nullptr);
    EXPECT_FALSE(dot->isVisible());

    // The view sits at (100, 50) on the 1920x1080 screen being calibrated.
    ASSERT_TRUE(controller.start(3, 3, 1920, 1080, QPointF(100, 50)));
    ASSERT_TRUE(waitUntil([&] { return controller.pointIndex() == 0; }))
        << controller.message().toStdString() << " requests " << server.requests.size();
    EXPECT_TRUE(dot->isVisible());
    EXPECT_DOUBLE_EQ(dot->x() + dot->width() / 2, 192 - 100);
    EXPECT_DOUBLE_EQ(dot->y() + dot->height() / 2, 108 - 50);
    EXPECT_EQ(message->property("text").toString(), QStringLiteral("Look at the dot (1 of 9)"));
    ASSERT_TRUE(waitUntil([&] { return controller.sampling(); }));
    ASSERT_TRUE(waitUntil([&] { return controller.pointIndex() == 4; }, 5000));
    EXPECT_DOUBLE_EQ(dot->x() + dot->width() / 2, 960 - 100);

    ASSERT_TRUE(waitUntil([&] { return !controller.quality().isEmpty(); }, 10000));
    EXPECT_TRUE(controller.succeeded());
    EXPECT_FALSE(dot->isVisible());
    EXPECT_EQ(message->property("text").toString(), QString::fromUtf8("Calibration good (0.62°)"));
    // Pointstart asked for the screen positions, not the window ones.
    int pointstarts = 0;
    for (const auto &r : server.requests) {
        if (r["request"].toString() != "pointstart")
            continue;
        if (pointstarts++ == 0) {
            EXPECT_EQ(r["values"].toObject()["x"].toInt(), 192);
        }
    }
    EXPECT_EQ(pointstarts, 9);
}
