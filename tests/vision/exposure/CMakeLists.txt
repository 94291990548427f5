# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(exposure_measure_test SOURCES exposure_measure_test.cpp LIBS Quadrobot::vision)
quadrobot_add_gtest(camera_simulator_test SOURCES camera_simulator_test.cpp LIBS Quadrobot::vision)
quadrobot_add_gtest(exposure_controller_test SOURCES exposure_controller_test.cpp
    LIBS Quadrobot::vision)
quadrobot_add_gtest(v4l2_camera_test SOURCES v4l2_camera_test.cpp LIBS Quadrobot::vision)
