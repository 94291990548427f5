// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/rgbd_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace quadrobot::vision;

namespace {
const std::filesystem::path kPclData = std::filesystem::path(QUADROBOT_SHARED_DATA_DIR) / "pcl";
}

TEST(PcdSource, LoadsAnOrganisedKinectFrameWithColour) {
    std::string error;
    const auto frame = loadPcd(kPclData / "milk_cartoon_all_small_clorox.pcd", &error);
    ASSERT_TRUE(frame) << error;
    EXPECT_EQ(frame->width, 640);
    EXPECT_EQ(frame->height, 480);
    EXPECT_TRUE(frame->isOrganised());
    EXPECT_FALSE(frame->hasLabels);
    const std::size_t valid = frame->validCount();
    EXPECT_GT(valid, 200000U);
    EXPECT_LT(valid, 307200U); // a real Kinect frame has holes
    // Colour is there: not every valid point is black.
    std::size_t coloured = 0;
    for (const auto &p : frame->points)
        coloured += p.isValid() && (p.r + p.g + p.b) > 0;
    EXPECT_GT(coloured, valid / 2);
}

TEST(PcdSource, LoadsOsdLabels) {
    std::string error;
    const auto frame = loadPcd(kPclData / "osd" / "test43.pcd", &error);
    ASSERT_TRUE(frame) << error;
    EXPECT_TRUE(frame->hasLabels);
    std::size_t table = 0, objects = 0;
    for (const auto &p : frame->points) {
        table += p.label >= 1 && p.label <= 9;
        objects += p.label >= 20;
        if (p.label == 0) { // label 0 is exactly the NaN points (README-mOSD.md)
            EXPECT_FALSE(p.isValid());
        }
    }
    EXPECT_GT(table, 10000U);
    EXPECT_GT(objects, 1000U);
}

TEST(PcdSource, MissingAndBrokenFilesAreReportedWithThePath) {
    std::string error;
    EXPECT_FALSE(loadPcd("/nonexistent/x.pcd", &error));
    EXPECT_NE(error.find("/nonexistent/x.pcd"), std::string::npos);
    // A real PCD cut short: the header promises 13704 compressed points that are not there.
    const auto broken = std::filesystem::temp_directory_path() / "quadrobot_broken.pcd";
    {
        std::ifstream in(kPclData / "milk.pcd", std::ios::binary);
        std::string head(2000, '\0');
        in.read(head.data(), std::streamsize(head.size()));
        std::ofstream out(broken, std::ios::binary);
        out.write(head.data(), std::streamsize(head.size()));
    }
    error.clear();
    EXPECT_FALSE(loadPcd(broken, &error));
    EXPECT_NE(error.find(broken.string()), std::string::npos);
    std::filesystem::remove(broken);
}

TEST(PcdSource, SaveAndLoadRoundTrip) {
    RgbdFrame frame;
    frame.width = 2;
    frame.height = 2;
    frame.points = {{0.1F, 0.2F, 0.9F, 10, 20, 30, 21},
                    {NAN, NAN, NAN, 0, 0, 0, 0},
                    {-0.1F, 0.0F, 1.0F, 255, 0, 0, 1},
                    {0.0F, 0.1F, 1.1F, 0, 255, 0, 31}};
    const auto path = std::filesystem::temp_directory_path() / "quadrobot_roundtrip.pcd";
    std::string error;
    ASSERT_TRUE(savePcd(path, frame, &error)) << error;
    const auto back = loadPcd(path, &error);
    ASSERT_TRUE(back) << error;
    ASSERT_EQ(back->points.size(), 4U);
    EXPECT_TRUE(back->isOrganised());
    EXPECT_FLOAT_EQ(back->points[0].z, 0.9F);
    EXPECT_EQ(back->points[0].g, 20);
    EXPECT_EQ(back->points[3].label, 31U);
    EXPECT_FALSE(back->points[1].isValid());
    std::filesystem::remove(path);
}

TEST(PcdSequence, TimestampsComeFromGrabberFileNames) {
    const auto t = timestampFromFileName("frame_20121214T142255.814212.pcd");
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 1355494975.814212, 1e-4); // 2012-12-14 14:22:55.814212 UTC
    EXPECT_FALSE(timestampFromFileName("test31.pcd"));
}

TEST(PcdSequence, PlaysTheGrabberSequenceInOrderThenEnds) {
    PcdSequenceSource seq(kPclData / "grabber_sequence", false);
    ASSERT_EQ(seq.size(), 3U);
    std::string error;
    double last = 0;
    for (int i = 0; i < 3; ++i) {
        const auto frame = seq.grab(&error);
        ASSERT_TRUE(frame) << error;
        EXPECT_EQ(frame->width, 640);
        EXPECT_GT(frame->timestamp, last);
        if (i > 0) { // the grabber ran at ~4 fps while saving
            EXPECT_NEAR(frame->timestamp - last, 0.26, 0.02);
        }
        last = frame->timestamp;
    }
    EXPECT_FALSE(seq.grab(&error));
    EXPECT_EQ(error, "end of sequence");
}

TEST(PcdSequence, LoopingKeepsTimeIncreasing) {
    PcdSequenceSource seq(kPclData / "grabber_sequence", true);
    std::string error;
    double last = 0;
    for (int i = 0; i < 7; ++i) {
        const auto frame = seq.grab(&error);
        ASSERT_TRUE(frame) << error;
        EXPECT_GT(frame->timestamp, last) << "frame " << i;
        last = frame->timestamp;
    }
}

TEST(PcdSequence, EmptyOrMissingFolderIsReported) {
    std::string error;
    EXPECT_EQ(openRgbdSource("/nonexistent/folder", false, &error), nullptr);
    EXPECT_NE(error.find("/nonexistent/folder"), std::string::npos);
    const auto empty = std::filesystem::temp_directory_path() / "quadrobot_empty_seq";
    std::filesystem::create_directories(empty);
    PcdSequenceSource seq(empty, true);
    EXPECT_FALSE(seq.grab(&error));
    EXPECT_NE(error.find("no .pcd files"), std::string::npos);
}
