# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(objecthandler_test SOURCES objecthandler_test.cpp
    LIBS objecthandler_core Qt6::Test Qt6::Gui)
# with the projector (issue 11): missing calibration, current item = highlighted object
quadrobot_add_gtest(objecthandler_projector_test SOURCES projectorlink_test.cpp
    LIBS objecthandler_core Quadrobot::core Qt6::Test Qt6::Gui)
# the source chosen in the configuration (stereo scene, missing OpenNI2 camera), through the
# real plugin as the app loads it
quadrobot_add_gtest(objecthandler_sources_test SOURCES objecthandler_sources_test.cpp
    LIBS Quadrobot::core Quadrobot::vision Qt6::Test Qt6::Gui)
add_dependencies(objecthandler_sources_test objecthandler naivefuser autoscroll)
