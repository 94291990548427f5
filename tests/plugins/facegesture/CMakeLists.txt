# SPDX-License-Identifier: GPL-3.0-or-later
# FaceGesture (issue 20). Fast: the logic on synthetic and recorded feature traces runs in
# milliseconds; the video tests decode a few short clips (about a second of CPU each).
include(${CMAKE_CURRENT_SOURCE_DIR}/../support/support.cmake)

quadrobot_add_gtest(facegesture_logic_test
    SOURCES gesturedetector_test.cpp headpointer_test.cpp headpose_test.cpp facehealth_test.cpp
    LIBS facegesture_core)
quadrobot_add_gtest(facegesture_traces_test SOURCES facegesture_traces_test.cpp
    LIBS facegesture_core facegesture_eval device_test_support)
# The plugin as the app loads it, on video (the worker thread; three cases run in scripts/tsan.sh).
quadrobot_add_gtest(facegesture_video_test SOURCES facegesture_video_test.cpp facetest.h
    LIBS facegesture_eval device_test_support)
set_target_properties(facegesture_video_test PROPERTIES AUTOMOC ON)
add_dependencies(facegesture_video_test facegesture)
quadrobot_add_gtest(facegesture_app_test SOURCES facegesture_app_test.cpp facetest.h
    LIBS facegesture_core Quadrobot::core device_test_support Qt6::Test Qt6::Gui)
set_target_properties(facegesture_app_test PROPERTIES AUTOMOC ON)
target_include_directories(facegesture_app_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/app/core)
add_dependencies(facegesture_app_test facegesture naivefuser keyswitch autoscroll)
quadrobot_add_gtest(facegesture_setupview_test SOURCES setupview_test.cpp
    LIBS facegesture_core Quadrobot::core Qt6::Test Qt6::Quick Qt6::Qml Qt6::Gui)
target_include_directories(facegesture_setupview_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/app/core)
# FaceSetup.qml imports the core's views (qrc:/qml: DwellRing), which the app and Settings have
# loaded; the test uses no core symbol itself, so keep the library on the link line.
target_link_options(facegesture_setupview_test PRIVATE "LINKER:--no-as-needed")
