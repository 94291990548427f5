# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(report_test SOURCES report_test.cpp LIBS quadrobot_report Qt6::Widgets)
quadrobot_add_gtest(eventrotation_test SOURCES eventrotation_test.cpp
    LIBS quadrobot_report Quadrobot::pluginapi)
