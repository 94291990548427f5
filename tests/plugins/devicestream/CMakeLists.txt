# SPDX-License-Identifier: GPL-3.0-or-later
# Raw device-stream recording and replay (plugins/devicekit, issue #13): the recorder and
# replayer alone, and each device plugin recorded from its simulator and replayed.
include(${CMAKE_CURRENT_SOURCE_DIR}/../support/support.cmake)
quadrobot_add_gtest(devicestream_test SOURCES devicestream_test.cpp
    LIBS Quadrobot::devicekit device_test_support)
quadrobot_add_gtest(devicereplay_test SOURCES devicereplay_test.cpp
    ../eyetribe/faketrackerserver.h
    LIBS mindwave_core eyetribe_core sippuff_core device_test_support Qt6::Network)
set_target_properties(devicereplay_test PROPERTIES AUTOMOC ON)
target_include_directories(devicereplay_test PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/../mindwave ${CMAKE_CURRENT_SOURCE_DIR}/../eyetribe
    ${CMAKE_CURRENT_SOURCE_DIR}/../sippuff)
quadrobot_add_gtest(devicerecording_switch_test SOURCES recordswitch_test.cpp
    LIBS Quadrobot::core device_test_support)
target_include_directories(devicerecording_switch_test PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/../mindwave)
add_dependencies(devicerecording_switch_test mindwave naivefuser autoscroll)
