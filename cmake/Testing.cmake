# SPDX-License-Identifier: GPL-3.0-or-later
# Helpers for tests: GoogleTest executables discovered into CTest, and Qt Quick Test files.
include(GoogleTest)

# quadrobot_add_gtest(NAME SOURCES... LIBS ...)
function(quadrobot_add_gtest name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
        Quadrobot::warnings)
    target_compile_definitions(${name} PRIVATE
        QUADROBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        QUADROBOT_SHARED_DATA_DIR="${QUADROBOT_SHARED_DATA_DIR}"
        QUADROBOT_BINARY_DIR="${PROJECT_BINARY_DIR}"
        QUADROBOT_PLUGIN_DIR="${QUADROBOT_PLUGIN_OUTPUT_DIR}")
    gtest_discover_tests(${name}
        PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300
        DISCOVERY_TIMEOUT 60)
endfunction()
