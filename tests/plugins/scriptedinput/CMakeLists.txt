# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(scriptedinput_test SOURCES scriptedinput_test.cpp LIBS scriptedinput_core Qt6::Test)
