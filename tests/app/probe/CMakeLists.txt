# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(probe_test SOURCES probe_test.cpp LIBS Qt6::Core)
add_dependencies(probe_test quadrobot-probe plugins)
