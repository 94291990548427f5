// SPDX-License-Identifier: GPL-3.0-or-later
// The OpenNI2 (Kinect v1 / Xtion) source: frames from an attached device, and a clear error
// when there is none.
#include "quadrobot/vision/openni2_source.h"
#include "quadrobot/vision/rgbd_source_factory.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace quadrobot::vision;

TEST(OpenNI2Source, BuiltWithPclsOpenNI2Grabber) {
    // Debian 12's libpcl-io1.13 is built with OpenNI2; a build without it would silently lose
    // the Kinect / Xtion source, which this test makes visible.
    EXPECT_TRUE(openNI2Available());
}

TEST(OpenNI2Source, AttachedDeviceGivesOrganisedCloudsWithIncreasingTimestamps) {
    std::string error;
    const auto devices = openNI2Devices(&error);
    if (devices.empty())
        GTEST_SKIP() << "no OpenNI2 device (Kinect v1 / Xtion) attached"
                     << (error.empty() ? "" : ": " + error);
    auto source = OpenNI2Source::open("", &error);
    ASSERT_TRUE(source) << error;
    double last = -1;
    int frames = 0;
    for (int k = 0; k < 50 && frames < 5; ++k) { // the sensor needs a moment to start
        auto frame = source->grab(&error);
        if (!frame)
            continue;
        ++frames;
        EXPECT_TRUE(frame->isOrganised());
        EXPECT_EQ(frame->width, 640); // the default VGA mode of every OpenNI2 device
        EXPECT_EQ(frame->height, 480);
        EXPECT_GT(frame->timestamp, last);
        last = frame->timestamp;
        EXPECT_GT(frame->validCount(), frame->points.size() / 10); // a room has depth
        for (const auto &p : frame->points)
            if (p.isValid()) {
                ASSERT_GT(p.z, 0.3F); // structured light sees nothing nearer (Kinect v1: 0.4 m)
                ASSERT_LT(p.z, 12.0F);
            }
    }
    EXPECT_EQ(frames, 5) << error;
}

TEST(OpenNI2Source, MissingDeviceIsAClearErrorNotAHang) {
    std::string error;
    if (!openNI2Devices(&error).empty())
        GTEST_SKIP() << "an OpenNI2 device is attached; this test needs none";
    RgbdSourceConfig c;
    c.type = RgbdSourceType::OpenNI2;
    EXPECT_FALSE(openRgbdSource(c, &error));
    EXPECT_NE(error.find("OpenNI2"), std::string::npos) << error;
    EXPECT_NE(error.find("no device"), std::string::npos) << error;
    c.device = "/nonexistent/recording.oni"; // a recording: opened by path, not enumerated
    EXPECT_FALSE(openRgbdSource(c, &error));
    EXPECT_NE(error.find("/nonexistent/recording.oni"), std::string::npos) << error;
}
