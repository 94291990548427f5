# SPDX-License-Identifier: GPL-3.0-or-later
include(${CMAKE_CURRENT_SOURCE_DIR}/../support/support.cmake)
quadrobot_add_gtest(sippuff_report_test SOURCES hidreport_test.cpp LIBS sippuff_core)
quadrobot_add_gtest(sippuff_statemachine_test SOURCES sippuffstatemachine_test.cpp
    LIBS sippuff_core)
quadrobot_add_gtest(sippuff_handler_test SOURCES sippuffhandler_test.cpp fakehid.h
    LIBS sippuff_core device_test_support)
quadrobot_add_gtest(sippuff_plugin_test SOURCES sippuffplugin_test.cpp
    LIBS Quadrobot::pluginapi device_test_support)
add_dependencies(sippuff_plugin_test sippuff)
