# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(objecthandler_test SOURCES objecthandler_test.cpp
    LIBS objecthandler_core Qt6::Test Qt6::Gui)
# with the projector (issue 11): missing calibration, current item = highlighted object
quadrobot_add_gtest(objecthandler_projector_test SOURCES projectorlink_test.cpp
    LIBS objecthandler_core Quadrobot::core Qt6::Test Qt6::Gui)
