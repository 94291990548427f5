# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(exposure_measure_test SOURCES exposure_measure_test.cpp LIBS Quadrobot::vision)
quadrobot_add_gtest(camera_simulator_test SOURCES camera_simulator_test.cpp LIBS Quadrobot::vision)
quadrobot_add_gtest(exposure_controller_test SOURCES exposure_controller_test.cpp
    LIBS Quadrobot::vision)
quadrobot_add_gtest(v4l2_camera_test SOURCES v4l2_camera_test.cpp LIBS Quadrobot::vision)

# The tool itself: the lens-cap run must print a finite settle time, the sweep must run.
add_test(NAME ExposureSimLensCap COMMAND exposure_sim --experiment lens-cap --controller cascade)
set_tests_properties(ExposureSimLensCap PROPERTIES
    PASS_REGULAR_EXPRESSION "settle time: +0\\.[0-9]+ s after cap removal")
add_test(NAME ExposureSimSweep COMMAND exposure_sim --experiment sweep)
set_tests_properties(ExposureSimSweep PROPERTIES PASS_REGULAR_EXPRESSION "5\\.10,24 dB,25,")
add_test(NAME ExposureSimRejectsUnknownController
    COMMAND exposure_sim --experiment lens-cap --controller bogus)
set_tests_properties(ExposureSimRejectsUnknownController PROPERTIES WILL_FAIL TRUE)
