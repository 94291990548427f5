# SPDX-License-Identifier: GPL-3.0-or-later
# MindWave (thesis 3.5.2): the ThinkGear parser, command logic, serial transport and handler
# live in mindwave_core, which the plugin and the tests both link.
add_library(mindwave_core STATIC
    src/thinkgearparser.h src/thinkgearparser.cpp
    src/mindwavecommands.h src/mindwavecommands.cpp
    src/seriallink.h src/seriallink.cpp
    src/mindwavehandler.h src/mindwavehandler.cpp)
set_target_properties(mindwave_core PROPERTIES AUTOMOC ON)
target_include_directories(mindwave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mindwave_core
    PUBLIC Quadrobot::pluginapi Quadrobot::devicekit Qt6::Core Qt6::SerialPort
    PRIVATE Quadrobot::warnings)

quadrobot_add_plugin(mindwave SOURCES mindwave_plugin.h mindwave_plugin.cpp mindwave.json
    LIBS mindwave_core)
