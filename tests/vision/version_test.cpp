// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/version.h"

#include <gtest/gtest.h>

#include <string>

TEST(VisionVersion, ReportsTheOpenCvItWasBuiltWith) {
    const std::string version = quadrobot::vision::opencvVersion();
    EXPECT_EQ(version.rfind("4.", 0), 0u) << version;
}
