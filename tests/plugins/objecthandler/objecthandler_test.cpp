// SPDX-License-Identifier: GPL-3.0-or-later
#include "objecthandler.h"
#include "objectlistmodel.h"
#include "tableframe.h"

#include "quadrobot/plugin/eventlog.h"
#include "quadrobot/vision/rgbd_source.h"

#include "../../vision/objects/synthetic_scene.h"

#include <QAbstractItemModelTester>
#include <QColor>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QImage>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QVector3D>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

using namespace quadrobot;
using namespace quadrobot::plugins;
using quadrobot::vision::testing::SyntheticScene;

namespace {

void ensureApp() {
    static int argc = 1;
    static char name[] = "objecthandler_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QGuiApplication(argc, argv);
}

ObjectEntry entry(int id, vision::ObjectShape shape, float x) {
    ObjectEntry e;
    e.object.id = id;
    e.object.shape = shape;
    e.object.className = vision::shapeName(shape);
    e.object.position = {x, 0.1F, 1.0F};
    e.object.size = {0.08F, 0.08F, 0.12F};
    e.object.colour = {200, 30, 30};
    return e;
}

/// A recorded "sequence" of rendered frames in a temporary folder: a can slides right past
/// a box, 3 cm per frame.
QString writeSequence(const QTemporaryDir &dir, int frames) {
    for (int f = 0; f < frames; ++f) {
        SyntheticScene s;
        s.cylinders.push_back({-0.3F + 0.03F * float(f), 0.1F, 0.04F, 0.12F});
        s.boxes.push_back({0.3F, 0.1F, 0.08F, 0.08F, 0.1F, 10.0F});
        std::string error;
        const auto path = QStringLiteral("%1/frame_%2.pcd").arg(dir.path()).arg(f, 3, 10, QChar('0'));
        EXPECT_TRUE(vision::savePcd(path.toStdString(), s.render(unsigned(f) + 1), &error))
            << error;
    }
    return dir.path();
}

} // namespace

class ObjectHandlerTest : public ::testing::Test {
protected:
    void SetUp() override { ensureApp(); }
};

TEST_F(ObjectHandlerTest, ModelHasTheRolesTheObjectSelectorUses) {
    ObjectListModel model;
    const auto roles = model.roleNames().values();
    for (const char *r : {"id", "name", "image", "shape", "pose", "size", "colour"})
        EXPECT_TRUE(roles.contains(QByteArray(r))) << r;
    model.update({entry(7, vision::ObjectShape::Cylinder, 0.2F)});
    const QModelIndex i = model.index(0);
    EXPECT_EQ(model.data(i, ObjectListModel::IdRole).toInt(), 7);
    EXPECT_EQ(model.data(i, ObjectListModel::NameRole).toString(), "cylinder");
    EXPECT_EQ(model.data(i, ObjectListModel::PoseRole).value<QVector3D>(), QVector3D(0.2F, 0.1F, 1.0F));
    EXPECT_EQ(model.data(i, ObjectListModel::ColourRole).value<QColor>(), QColor(200, 30, 30));
}

TEST_F(ObjectHandlerTest, UpdatesKeepRowsOfObjectsThatStay) {
    ObjectListModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    model.update({entry(1, vision::ObjectShape::Cylinder, 0.0F),
                  entry(2, vision::ObjectShape::Box, 0.2F),
                  entry(3, vision::ObjectShape::Sphere, 0.4F)});
    ASSERT_EQ(model.rowCount(), 3);
    QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
    QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
    QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    // Object 2 is taken away, 3 moved, 4 appears: the patient's row on object 3 must still
    // be object 3 and nothing is reset.
    model.update({entry(1, vision::ObjectShape::Cylinder, 0.0F),
                  entry(3, vision::ObjectShape::Sphere, 0.45F),
                  entry(4, vision::ObjectShape::Box, 0.6F)});
    EXPECT_EQ(reset.size(), 0);
    EXPECT_EQ(removed.size(), 1);
    EXPECT_EQ(inserted.size(), 1);
    EXPECT_EQ(changed.size(), 2);
    ASSERT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.rowOf(3), 1);
    EXPECT_FLOAT_EQ(float(model.data(model.index(1), ObjectListModel::XRole).toDouble()), 0.45F);
    EXPECT_EQ(model.rowOf(4), 2);
    EXPECT_EQ(model.rowOf(2), -1);
}

TEST_F(ObjectHandlerTest, RunsThePipelineOnASequenceWithStableIdsAndPictures) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ObjectHandler::Params p;
    p.source = writeSequence(dir, 5);
    p.loop = false;
    p.periodMs = 0;
    ObjectHandler handler(p);
    handler.setInstanceId(QStringLiteral("objects"));
    QAbstractItemModelTester tester(handler.objects(),
                                    QAbstractItemModelTester::FailureReportingMode::Fatal);
    // Every frame must name the same two ids; collect them per update.
    std::vector<std::vector<int>> idsPerFrame;
    QObject::connect(&handler, &ObjectHandler::objectsUpdated, [&](int) {
        std::vector<int> ids;
        for (int r = 0; r < handler.model().rowCount(); ++r)
            ids.push_back(handler.model().entry(r)->object.id);
        idsPerFrame.push_back(ids);
    });
    handler.start();
    QSignalSpy health(&handler, &IControlHandler::healthChanged);
    ASSERT_TRUE(QTest::qWaitFor([&] { return handler.framesProcessed() >= 6; }, 60000))
        << handler.lastError().toStdString();
    handler.stop();
    ASSERT_EQ(idsPerFrame.size(), 5U);
    for (const auto &ids : idsPerFrame)
        EXPECT_EQ(ids, (std::vector<int>{1, 2}));
    EXPECT_EQ(handler.healthMessage(), "end of recording");
    EXPECT_EQ(handler.health(), DeviceHealth::Connected);
    const QString image = handler.model().data(handler.model().index(0),
                                               ObjectListModel::ImageRole).toString();
    EXPECT_TRUE(image.startsWith("data:image/png;base64,"));
    EXPECT_GT(handler.lastTimings().total, 0.0);
}

TEST_F(ObjectHandlerTest, SelectionIsLoggedAndPublished) {
    QTemporaryDir dir;
    ObjectHandler::Params p;
    p.source = writeSequence(dir, 1);
    p.loop = false;
    p.periodMs = 0;
    ObjectHandler handler(p);
    handler.setInstanceId(QStringLiteral("objects"));
    handler.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return handler.model().rowCount() == 2; }, 60000));
    handler.stop();
    QJsonObject seen;
    const int obs = EventLog::addObserver([&](const QJsonObject &e) {
        if (e.value("type").toString() == "object_selected")
            seen = e;
    });
    QSignalSpy published(&handler, &ObjectHandler::objectSelected);
    EXPECT_FALSE(handler.selectObject(5)); // no such row: ignored, nothing published
    EXPECT_EQ(published.size(), 0);
    ASSERT_TRUE(handler.selectObject(0));
    EventLog::removeObserver(obs);
    ASSERT_EQ(published.size(), 1);
    const QVariantMap sel = published.at(0).at(0).toMap();
    EXPECT_EQ(sel.value("id").toInt(), 1);
    EXPECT_EQ(sel.value("name").toString(), "cylinder");
    EXPECT_EQ(seen.value("id").toInt(), 1);
    EXPECT_NEAR(seen.value("z").toDouble(), sel.value("z").toDouble(), 1e-6);
    EXPECT_GT(seen.value("z").toDouble(), 0.5); // in front of the camera
}

// With the shipped models, the row of the milk carton in PCL's Kinect scene is named after
// its model (SHOT classification inside the plugin's worker), the other rows after shapes.
TEST_F(ObjectHandlerTest, ShippedModelsNameTheMilkCartonRow) {
    ObjectHandler::Params p;
    p.source = QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/pcl/milk_cartoon_all_small_clorox.pcd");
    p.modelFolder = QStringLiteral(QUADROBOT_SOURCE_DIR "/config/models");
    p.loop = false;
    p.periodMs = 0;
    ObjectHandler handler(p);
    handler.setInstanceId(QStringLiteral("objects"));
    handler.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return handler.model().rowCount() > 0; }, 120000));
    handler.stop();
    QStringList names;
    for (int row = 0; row < handler.model().rowCount(); ++row)
        names << handler.model()
                     .data(handler.model().index(row, 0), ObjectListModel::NameRole)
                     .toString();
    EXPECT_EQ(names.count(QStringLiteral("milk_carton")), 1) << names.join(',').toStdString();
    EXPECT_TRUE(names.contains(QStringLiteral("cylinder"))) << names.join(',').toStdString();
    // Each row shows its object's picture, scaled down in the worker (OpenCV) to at most the
    // 160 px a grid cell needs: a picture, not a flat colour box.
    for (int row = 0; row < handler.model().rowCount(); ++row) {
        const QImage &thumb = handler.model().entry(row)->thumbnail;
        ASSERT_FALSE(thumb.isNull()) << names.at(row).toStdString();
        EXPECT_LE(std::max(thumb.width(), thumb.height()), 160) << names.at(row).toStdString();
        QSet<QRgb> colours;
        for (int y = 0; y < thumb.height(); ++y)
            for (int x = 0; x < thumb.width(); ++x)
                colours.insert(thumb.pixel(x, y));
        EXPECT_GT(colours.size(), 10) << names.at(row).toStdString();
    }
}

TEST_F(ObjectHandlerTest, MissingSourceIsReportedAndNothingRuns) {
    ObjectHandler::Params p;
    p.source = QStringLiteral("/nonexistent/scene.pcd");
    ObjectHandler handler(p);
    handler.start();
    EXPECT_EQ(handler.health(), DeviceHealth::Unavailable);
    EXPECT_TRUE(handler.lastError().contains("/nonexistent/scene.pcd"));
    EXPECT_EQ(handler.model().rowCount(), 0);
}

TEST_F(ObjectHandlerTest, FramesWithoutATableClearTheListAfterAFewFrames) {
    QTemporaryDir dir;
    // Two frames with a can, then four of an empty room (no table, one floating ball).
    for (int f = 0; f < 6; ++f) {
        SyntheticScene s;
        if (f < 2) {
            s.cylinders.push_back({0.0F, 0.1F, 0.04F, 0.12F});
        } else {
            s.tableHalfA = s.tableHalfB = 0.0F;
            s.spheres.push_back({0.0F, 0.0F, 0.08F});
        }
        std::string error;
        ASSERT_TRUE(vision::savePcd(QStringLiteral("%1/f%2.pcd").arg(dir.path()).arg(f).toStdString(),
                                    s.render(), &error));
    }
    ObjectHandler::Params p;
    p.source = dir.path();
    p.loop = false;
    p.periodMs = 0;
    ObjectHandler handler(p);
    std::vector<int> counts;
    QObject::connect(&handler, &ObjectHandler::objectsUpdated, [&](int n) { counts.push_back(n); });
    handler.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return handler.framesProcessed() >= 7; }, 60000));
    handler.stop();
    // Kept through three bad frames (tracker coasting), cleared on the fourth.
    EXPECT_EQ(counts, (std::vector<int>{1, 1, 1, 1, 1, 0}));
    EXPECT_TRUE(handler.lastError().contains("no table")) << handler.lastError().toStdString();
}

// The table frame of the arm hand-off against the synthetic scene's own table: scene table
// coordinates (a, b, h) are the frame's (a, b + cos tilt, h) - the origin lies below the
// camera, cos(tilt) metres nearer than the table centre the optical axis meets.
TEST(TableFrame, MatchesTheSyntheticTableExactly) {
    for (const float tilt : {45.0F, 30.0F, 70.0F}) {
        SyntheticScene s;
        s.tiltDeg = tilt;
        const Eigen::Vector3f n = s.up();
        const Eigen::Vector4f plane(n.x(), n.y(), n.z(), -n.dot(s.centre()));
        const auto frame = TableFrame::fromPlane(plane);
        ASSERT_TRUE(frame);
        const float c = std::cos(tilt * float(M_PI) / 180.0F);
        for (const auto &[a, b, h] : {std::tuple{0.0F, 0.0F, 0.0F}, std::tuple{-0.3F, 0.1F, 0.06F},
                                      std::tuple{0.25F, -0.2F, 0.3F}}) {
            const Eigen::Vector3f t = frame->toTable(s.toCamera(a, b, h));
            EXPECT_NEAR(t.x(), a, 1e-5) << tilt;
            EXPECT_NEAR(t.y(), b + c, 1e-5) << tilt;
            EXPECT_NEAR(t.z(), h, 1e-5) << "height above the table, tilt " << tilt;
        }
        // The same plane written the other way round (normal away from the camera).
        const auto flipped = TableFrame::fromPlane(-plane * 2.0F);
        ASSERT_TRUE(flipped);
        EXPECT_TRUE(flipped->axes().isApprox(frame->axes(), 1e-6F));
        EXPECT_TRUE(flipped->origin().isApprox(frame->origin(), 1e-6F));
    }
    // A camera rolled onto its side (its x axis along the normal): x comes from its z axis.
    const auto rolled = TableFrame::fromPlane({-1.0F, 0.0F, 0.0F, 0.8F});
    ASSERT_TRUE(rolled);
    EXPECT_TRUE(rolled->axes().col(2).isApprox(Eigen::Vector3f(-1, 0, 0)));
    EXPECT_TRUE(rolled->axes().col(0).isApprox(Eigen::Vector3f(0, 0, 1)));
    EXPECT_NEAR(rolled->toTable({0.8F, 0.0F, 1.0F}).z(), 0.0F, 1e-6);
    EXPECT_FALSE(TableFrame::fromPlane({0, 0, 0, 1}));
}

// The whole pipeline on a rendered scene: each object's tablePose is where the scene put it
// (centre at half its height above the table); a model without a plane has none.
TEST_F(ObjectHandlerTest, ObjectsCarryTheirTableFramePose) {
    QTemporaryDir dir;
    ObjectHandler::Params p;
    p.source = writeSequence(dir, 1); // can at (-0.3, 0.1) h 0.12; box at (0.3, 0.1) h 0.1
    p.loop = false;
    p.periodMs = 0;
    ObjectHandler handler(p);
    handler.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return handler.model().rowCount() == 2; }, 60000));
    handler.stop();
    const float c = std::cos(45.0F * float(M_PI) / 180.0F);
    const std::map<QString, QVector3D> expected{{"cylinder", {-0.3F, 0.1F + c, 0.06F}},
                                                {"box", {0.3F, 0.1F + c, 0.05F}}};
    for (int row = 0; row < 2; ++row) {
        const QVariantMap o = handler.model().get(row);
        const QString name = o.value("name").toString();
        ASSERT_TRUE(expected.count(name)) << name.toStdString();
        ASSERT_TRUE(o.value("tablePose").isValid()) << name.toStdString();
        const QVector3D t = o.value("tablePose").value<QVector3D>();
        const QVector3D want = expected.at(name);
        std::printf("%s table pose (%.4f, %.4f, %.4f), scene (%.4f, %.4f, %.4f)\n",
                    qPrintable(name), double(t.x()), double(t.y()), double(t.z()),
                    double(want.x()), double(want.y()), double(want.z()));
        // The fits see only the camera-facing side with 1 mm depth noise: 1.5 cm.
        EXPECT_NEAR(t.x(), want.x(), 0.015) << name.toStdString();
        EXPECT_NEAR(t.y(), want.y(), 0.015) << name.toStdString();
        EXPECT_NEAR(t.z(), want.z(), 0.015) << name.toStdString();
    }
    ObjectListModel model;
    model.update({entry(7, vision::ObjectShape::Cylinder, 0.2F)});
    EXPECT_FALSE(model.data(model.index(0), ObjectListModel::TablePoseRole).isValid())
        << "no plane known: no table pose";
    EXPECT_TRUE(model.roleNames().values().contains("tablePose"));
}
