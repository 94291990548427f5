# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(keyswitch_test SOURCES keyswitch_test.cpp LIBS keyswitch_core Qt6::Test)
