// SPDX-License-Identifier: GPL-3.0-or-later
#include "hidreport.h"

#include <gtest/gtest.h>

using namespace quadrobot::sippuff;

namespace {
QByteArray report(std::initializer_list<int> bytes) {
    QByteArray r;
    for (int b : bytes)
        r.append(char(b));
    return r;
}
} // namespace

TEST(HidReportDecoder, LeftButtonIsSipRightButtonIsPuff) {
    HidReportDecoder d;
    auto e = d.decode(report({0x01, 0, 0, 0}));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].breath, Breath::Sip);
    EXPECT_TRUE(e[0].pressed);
    e = d.decode(report({0x00, 0, 0, 0}));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].breath, Breath::Sip);
    EXPECT_FALSE(e[0].pressed);
    e = d.decode(report({0x02, 0, 0, 0}));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].breath, Breath::Puff);
    EXPECT_TRUE(e[0].pressed);
}

TEST(HidReportDecoder, PointerMotionAndRepeatsGiveNoEdges) {
    HidReportDecoder d;
    EXPECT_TRUE(d.decode(report({0x00, 0x05, 0xFB, 0})).empty());
    EXPECT_EQ(d.decode(report({0x01, 0, 0, 0})).size(), 1u);
    EXPECT_TRUE(d.decode(report({0x01, 0x10, 0, 0})).empty()) << "held button repeated";
    EXPECT_TRUE(d.decode(report({0x05, 0, 0, 0})).empty()) << "middle button is neither";
}

TEST(HidReportDecoder, SwitchInOneReportReleasesBeforePressing) {
    HidReportDecoder d;
    d.decode(report({0x01, 0, 0, 0}));
    const auto e = d.decode(report({0x02, 0, 0, 0}));
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0].breath, Breath::Sip);
    EXPECT_FALSE(e[0].pressed);
    EXPECT_EQ(e[1].breath, Breath::Puff);
    EXPECT_TRUE(e[1].pressed);
}

TEST(HidReportDecoder, ReportIdLayoutAndSwappedButtons) {
    HidButtonLayout layout;
    layout.buttonByte = 1;
    layout.sipMask = 0x02;
    layout.puffMask = 0x01;
    HidReportDecoder d(layout);
    const auto e = d.decode(report({0x01 /* report id */, 0x02, 0, 0}));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].breath, Breath::Sip);
    EXPECT_TRUE(d.decode(report({0x01})).empty());
    EXPECT_EQ(d.shortReports(), 1);
}
