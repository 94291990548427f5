# SPDX-License-Identifier: GPL-3.0-or-later
include(${CMAKE_CURRENT_SOURCE_DIR}/../support/support.cmake)
quadrobot_add_gtest(mindwave_parser_test SOURCES thinkgearparser_test.cpp thinkgearbytes.h
    LIBS mindwave_core)
quadrobot_add_gtest(mindwave_commands_test SOURCES mindwavecommands_test.cpp LIBS mindwave_core)
quadrobot_add_gtest(mindwave_handler_test SOURCES mindwavehandler_test.cpp
    LIBS mindwave_core device_test_support)
quadrobot_add_gtest(mindwave_plugin_test SOURCES mindwaveplugin_test.cpp
    LIBS Quadrobot::pluginapi device_test_support)
add_dependencies(mindwave_plugin_test mindwave)
