# SPDX-License-Identifier: GPL-3.0-or-later
# tests of the vision area "objects": sources, the tabletop pipeline, tracking
quadrobot_add_gtest(vision_objects_test
    SOURCES rgbd_source_test.cpp tabletop_detector_test.cpp object_tracker_test.cpp
    LIBS Quadrobot::vision)
