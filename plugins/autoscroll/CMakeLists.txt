# SPDX-License-Identifier: GPL-3.0-or-later
add_library(autoscroll_core STATIC autoscroll.h autoscroll.cpp)
set_target_properties(autoscroll_core PROPERTIES AUTOMOC ON)
target_include_directories(autoscroll_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(autoscroll_core PUBLIC Quadrobot::pluginapi PRIVATE Quadrobot::warnings)
quadrobot_add_plugin(autoscroll SOURCES autoscroll_plugin.h autoscroll.json LIBS autoscroll_core)
