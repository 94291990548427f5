# SPDX-License-Identifier: GPL-3.0-or-later
add_library(scriptedinput_core STATIC scriptedinput.h scriptedinput.cpp)
set_target_properties(scriptedinput_core PROPERTIES AUTOMOC ON)
target_include_directories(scriptedinput_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scriptedinput_core PUBLIC Quadrobot::pluginapi PRIVATE Quadrobot::warnings)
quadrobot_add_plugin(scriptedinput SOURCES scriptedinput_plugin.h scriptedinput.json
    LIBS scriptedinput_core)
