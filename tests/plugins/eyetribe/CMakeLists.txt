# SPDX-License-Identifier: GPL-3.0-or-later
include(${CMAKE_CURRENT_SOURCE_DIR}/../support/support.cmake)
quadrobot_add_gtest(eyetribe_protocol_test SOURCES trackerprotocol_test.cpp LIBS eyetribe_core)
quadrobot_add_gtest(eyetribe_handler_test SOURCES eyetribehandler_test.cpp faketrackerserver.h
    LIBS eyetribe_core device_test_support Qt6::Network)
quadrobot_add_gtest(eyetribe_calibration_test SOURCES calibration_test.cpp faketrackerserver.h
    LIBS eyetribe_core device_test_support Qt6::Network)
quadrobot_add_gtest(eyetribe_plugin_test SOURCES eyetribeplugin_test.cpp faketrackerserver.h
    LIBS Quadrobot::pluginapi device_test_support Qt6::Network)
foreach(t IN ITEMS eyetribe_handler_test eyetribe_calibration_test eyetribe_plugin_test)
    set_target_properties(${t} PROPERTIES AUTOMOC ON)
endforeach()
add_dependencies(eyetribe_plugin_test eyetribe)
quadrobot_add_gtest(eyetribe_calibrationview_test SOURCES calibrationview_test.cpp
    faketrackerserver.h LIBS eyetribe_core device_test_support Qt6::Network Qt6::Quick Qt6::Qml)
set_target_properties(eyetribe_calibrationview_test PROPERTIES AUTOMOC ON)
