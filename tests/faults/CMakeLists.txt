# SPDX-License-Identifier: GPL-3.0-or-later
# Fault injection (docs/reliability.md): devices that go away mid-stream and come back,
# plugins that throw or block while being created, configuration and log files that break
# while the app runs.
include(${PROJECT_SOURCE_DIR}/tests/plugins/support/support.cmake)

quadrobot_add_gtest(faults_device_test SOURCES device_faults_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/plugins/eyetribe/faketrackerserver.h
    LIBS Quadrobot::core device_test_support Qt6::Network Qt6::Test Qt6::Gui)
set_target_properties(faults_device_test PROPERTIES AUTOMOC ON)
target_include_directories(faults_device_test PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/plugins/eyetribe ${PROJECT_SOURCE_DIR}/tests/app/core)
add_dependencies(faults_device_test naivefuser autoscroll keyswitch mindwave eyetribe)

quadrobot_add_gtest(faults_plugin_test SOURCES plugin_faults_test.cpp
    LIBS Quadrobot::core Qt6::Test Qt6::Gui)
target_include_directories(faults_plugin_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/app/core)
target_compile_definitions(faults_plugin_test PRIVATE
    QUADROBOT_FIXTURE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/fixtures/plugins")
add_dependencies(faults_plugin_test fixture_plugins naivefuser autoscroll keyswitch)

quadrobot_add_gtest(faults_app_test SOURCES app_faults_test.cpp LIBS Qt6::Core)
target_include_directories(faults_app_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/app/e2e)
target_compile_definitions(faults_app_test PRIVATE
    QUADROBOT_FIXTURE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/fixtures/plugins")
add_dependencies(faults_app_test quadrobot fixture_plugins naivefuser scriptedinput keyswitch
    autoscroll)
