# SPDX-License-Identifier: GPL-3.0-or-later
# vision area "procam": camera-projector calibration (thesis 4.1.1) and the simulated
# camera-projector pair. OpenCV calib3d/structured_light only in procam_calibration.cpp and
# procam_random_dots.cpp (Yang et al. 2016 random-dot boards).
target_sources(quadrobot_vision PRIVATE
    procam_calibration.cpp
    procam_random_dots.cpp
    procam_simulator.cpp)

# The projector window (thesis 4.1.3): its own static library so that only what shows
# highlights links GLFW and OpenGL; GL code only in projector_renderer.cpp.
add_library(quadrobot_projector STATIC projector_renderer.cpp
    ${PROJECT_SOURCE_DIR}/vision/include/quadrobot/vision/projector_renderer.h)
add_library(Quadrobot::projector ALIAS quadrobot_projector)
target_link_libraries(quadrobot_projector
    PUBLIC Quadrobot::vision
    PRIVATE glfw OpenGL::GL Quadrobot::warnings)
