# SPDX-License-Identifier: GPL-3.0-or-later
# tests of the vision area "procam": calibration (synthetic and real Gray-code captures)
quadrobot_add_gtest(vision_procam_test
    SOURCES procam_calibration_test.cpp calibrate_cli.h
    LIBS Quadrobot::vision)
add_dependencies(vision_procam_test quadrobot-calibrate) # its command-line tests run it
# Yang et al. 2016 random-dot boards: files, LGC matching, simulated end to end
quadrobot_add_gtest(vision_randomdots_test
    SOURCES random_dots_test.cpp calibrate_cli.h
    LIBS Quadrobot::vision)
add_dependencies(vision_randomdots_test quadrobot-calibrate)
# renders offscreen on a private Xvfb (Mesa) when there is no DISPLAY
quadrobot_add_gtest(vision_projector_test
    SOURCES projector_renderer_test.cpp xvfb_display.h
    LIBS Quadrobot::projector)
