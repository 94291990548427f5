# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(objecthandler_test SOURCES objecthandler_test.cpp
    LIBS objecthandler_core Qt6::Test Qt6::Gui)
