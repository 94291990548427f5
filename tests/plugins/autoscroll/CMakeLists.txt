# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(autoscroll_test SOURCES autoscroll_test.cpp LIBS autoscroll_core Qt6::Test)
