# SPDX-License-Identifier: GPL-3.0-or-later
add_library(keyswitch_core STATIC keyswitch.h keyswitch.cpp)
set_target_properties(keyswitch_core PROPERTIES AUTOMOC ON)
target_include_directories(keyswitch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keyswitch_core PUBLIC Quadrobot::pluginapi Qt6::Gui PRIVATE Quadrobot::warnings)
quadrobot_add_plugin(keyswitch SOURCES keyswitch_plugin.h keyswitch.json LIBS keyswitch_core)
