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
