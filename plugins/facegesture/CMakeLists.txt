# SPDX-License-Identifier: GPL-3.0-or-later
# FaceGesture (issue 20): a webcam as an input device. The camera pipeline (YuNet face
# detection in OpenCV, dlib's 68 landmarks), the gesture logic and head pointer (free of
# hardware, testable on recorded feature traces), the worker thread and the handler live in
# facegesture_core, which the plugin, the tests and face_eval link.
find_package(dlib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core calib3d imgproc imgcodecs videoio objdetect dnn)

add_library(facegesture_core STATIC
    src/faceframe.h src/faceframe.cpp
    src/faceanalyzer.h src/faceanalyzer.cpp
    src/facemeasures.h src/facemeasures.cpp
    src/gesturedetector.h src/gesturedetector.cpp
    src/headpointer.h src/headpointer.cpp
    src/headpose.h src/headpose.cpp
    src/gestureengine.h src/gestureengine.cpp
    src/facehealth.h src/facehealth.cpp
    src/faceparams.h src/faceparams.cpp
    src/frameworker.h src/frameworker.cpp
    src/facegesturehandler.h src/facegesturehandler.cpp
    src/calibration.h src/calibration.cpp
    src/setupcontroller.h src/setupcontroller.cpp
    src/cameraview.h src/cameraview.cpp)
set_target_properties(facegesture_core PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(facegesture_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(facegesture_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facegesture_core
    PUBLIC Quadrobot::pluginapi Quadrobot::devicekit Qt6::Core Qt6::Gui Qt6::Qml Qt6::Quick
    PRIVATE ${OpenCV_LIBS} dlib::dlib Quadrobot::warnings)
# dlib's shape predictor is header code compiled into faceanalyzer.cpp: -O3 halves its time
# (3.6-4.0 ms -> 1.6-2.4 ms per face, measured; the comment in the file has the details).
set_source_files_properties(src/faceanalyzer.cpp PROPERTIES COMPILE_OPTIONS "-O3")

# The set-up screen's view, compiled into the library (qrc:/facegesture/FaceSetup.qml): the
# app and Settings load it from the plugin they run, so it always matches its controller.
qt_add_resources(facegesture_core facegesture_qml
    PREFIX "/facegesture"
    BASE "${CMAKE_CURRENT_SOURCE_DIR}/qml"
    FILES qml/FaceSetup.qml)

quadrobot_add_plugin(facegesture SOURCES facegesture_plugin.h facegesture_plugin.cpp
    facegesture.json LIBS facegesture_core)

add_subdirectory(tools)
