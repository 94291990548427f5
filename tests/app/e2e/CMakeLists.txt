# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(app_e2e_test SOURCES app_e2e_test.cpp apprun.h LIBS Qt6::Core)
add_dependencies(app_e2e_test quadrobot naivefuser scriptedinput keyswitch autoscroll)
# The thesis 5.2 tasks on the screens of issue 3 (T9 "chest", cell 12).
quadrobot_add_gtest(screens_e2e_test SOURCES screens_e2e_test.cpp apprun.h LIBS Qt6::Core)
add_dependencies(screens_e2e_test quadrobot naivefuser scriptedinput)
# Issue 7: the running app reloads its configuration (quadrobot --reload, SIGHUP).
quadrobot_add_gtest(reload_e2e_test SOURCES reload_e2e_test.cpp apprun.h LIBS Quadrobot::core)
add_dependencies(reload_e2e_test quadrobot naivefuser scriptedinput)
