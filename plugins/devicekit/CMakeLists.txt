# SPDX-License-Identifier: GPL-3.0-or-later
# Small helpers the device plugins share: reconnect back-off and health reporting.
add_library(quadrobot_devicekit STATIC
    include/quadrobot/devicekit/backoff.h
    include/quadrobot/devicekit/healthreport.h
    src/backoff.cpp
    src/healthreport.cpp)
add_library(Quadrobot::devicekit ALIAS quadrobot_devicekit)
target_include_directories(quadrobot_devicekit PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadrobot_devicekit PUBLIC Quadrobot::pluginapi PRIVATE Quadrobot::warnings)
