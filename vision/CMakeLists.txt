# SPDX-License-Identifier: GPL-3.0-or-later
# quadrobot_vision: the in-process vision library behind ObjectHandler (design.md "Vision").
# Public headers live in include/quadrobot/vision/, implementation in src/<area>/; each area
# adds its sources to the one library with target_sources() from its own CMakeLists.txt.
add_library(quadrobot_vision STATIC)
add_library(Quadrobot::vision ALIAS quadrobot_vision)
target_include_directories(quadrobot_vision PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadrobot_vision
    PUBLIC ${OpenCV_LIBS} Eigen3::Eigen
    PRIVATE Quadrobot::warnings)
target_include_directories(quadrobot_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_subdirectory(src)
add_subdirectory(tools)
