# SPDX-License-Identifier: GPL-3.0-or-later
# stereo_eval: Middlebury evaluation (issue 8); cyclops_bench: Cyclops stage timings.
add_executable(stereo_eval stereo_eval.cpp)
target_link_libraries(stereo_eval PRIVATE Quadrobot::vision Quadrobot::warnings)

add_executable(cyclops_bench cyclops_bench.cpp)
target_link_libraries(cyclops_bench PRIVATE Quadrobot::vision Quadrobot::warnings)
target_compile_definitions(cyclops_bench PRIVATE
    QUADROBOT_DEFAULT_DATA="${QUADROBOT_SHARED_DATA_DIR}")
