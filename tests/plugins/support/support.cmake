# SPDX-License-Identifier: GPL-3.0-or-later
# Test helpers the device plugin tests share (a QCoreApplication for GoogleTest, event-loop
# waits, pseudo-terminal pairs). Included by each device test folder; defined once.
if(NOT TARGET device_test_support)
    add_library(device_test_support STATIC
        ${CMAKE_CURRENT_LIST_DIR}/qtapp.cpp
        ${CMAKE_CURRENT_LIST_DIR}/qtapp.h
        ${CMAKE_CURRENT_LIST_DIR}/ptypair.cpp
        ${CMAKE_CURRENT_LIST_DIR}/ptypair.h)
    target_include_directories(device_test_support PUBLIC ${CMAKE_CURRENT_LIST_DIR})
    target_link_libraries(device_test_support PUBLIC Qt6::Core GTest::gtest util
        PRIVATE Quadrobot::warnings)
endif()

# The device benchmark program (not a test): prints latency and throughput tables.
if(NOT TARGET quadrobot_device_bench AND TARGET mindwave_core AND TARGET sippuff_core
        AND TARGET eyetribe_core)
    add_executable(quadrobot_device_bench
        ${CMAKE_CURRENT_LIST_DIR}/devicebench.cpp
        ${CMAKE_CURRENT_LIST_DIR}/../eyetribe/faketrackerserver.h)
    set_target_properties(quadrobot_device_bench PROPERTIES AUTOMOC ON)
    target_include_directories(quadrobot_device_bench PRIVATE
        ${CMAKE_CURRENT_LIST_DIR}/../eyetribe ${CMAKE_CURRENT_LIST_DIR}/../sippuff)
    target_compile_definitions(quadrobot_device_bench PRIVATE
        QUADROBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        QUADROBOT_SHARED_DATA_DIR="${QUADROBOT_SHARED_DATA_DIR}"
        QUADROBOT_PLUGIN_DIR="${QUADROBOT_PLUGIN_OUTPUT_DIR}")
    target_link_libraries(quadrobot_device_bench PRIVATE mindwave_core sippuff_core
        eyetribe_core device_test_support Qt6::Network Quadrobot::warnings)
    add_dependencies(quadrobot_device_bench naivefuser)
endif()
