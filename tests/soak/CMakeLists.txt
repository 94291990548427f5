# SPDX-License-Identifier: GPL-3.0-or-later
# quadrobot-soak (docs/reliability.md): the real app for N minutes with simulated devices.
include(${PROJECT_SOURCE_DIR}/tests/plugins/support/support.cmake)

add_executable(quadrobot-soak soak.cpp ${PROJECT_SOURCE_DIR}/tests/plugins/eyetribe/faketrackerserver.h)
set_target_properties(quadrobot-soak PROPERTIES AUTOMOC ON)
target_include_directories(quadrobot-soak PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins/eyetribe
    ${PROJECT_SOURCE_DIR}/tests/plugins/mindwave)
target_compile_definitions(quadrobot-soak PRIVATE
    QUADROBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    QUADROBOT_SHARED_DATA_DIR="${QUADROBOT_SHARED_DATA_DIR}"
    QUADROBOT_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(quadrobot-soak PRIVATE device_test_support quadrobot_report Qt6::Network
    Quadrobot::warnings)
add_dependencies(quadrobot-soak quadrobot naivefuser autoscroll scriptedinput mindwave eyetribe
    texthandler)

# A short run in the normal suite keeps the soak program itself working; CI runs 10 minutes.
add_test(NAME soak.smoke COMMAND quadrobot-soak --minutes 0.75 --warmup 0.25
    --max-growth-mb-per-hour 0)
set_tests_properties(soak.smoke PROPERTIES TIMEOUT 300 LABELS soak RUN_SERIAL TRUE)
