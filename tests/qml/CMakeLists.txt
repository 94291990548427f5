# SPDX-License-Identifier: GPL-3.0-or-later
# One CTest per Qt Quick Test file, offscreen.
add_executable(quadrobot_qml_tests tst_main.cpp)
set_target_properties(quadrobot_qml_tests PROPERTIES AUTOMOC ON)
target_link_libraries(quadrobot_qml_tests PRIVATE Quadrobot::core Qt6::QuickTest Qt6::Qml)
target_compile_definitions(quadrobot_qml_tests PRIVATE QUADROBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(qmltest IN ITEMS tst_itemselector tst_yesnoselector tst_textinput tst_customlist
        tst_objectselector tst_access)
    add_test(NAME qml.${qmltest}
        COMMAND quadrobot_qml_tests -input ${CMAKE_CURRENT_SOURCE_DIR}/${qmltest}.qml)
    set_tests_properties(qml.${qmltest} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
        TIMEOUT 120)
endforeach()
# Under ASan: Qt 6.4's QQuickPixmap keeps the body map's SVG (decoded by the qsvg image plugin,
# reloaded whenever its sourceSize follows the view's height) in a cycle of pixmap data,
# scene-graph texture and raster paint engine that is never freed at exit: 1.6 MB in 29
# blocks, every frame inside Qt (stack found with fast_unwind_on_malloc=0, docs/reliability.md;
# Image.cache false does not change it). Only leak checking is off, for this one file; the
# address and undefined-behaviour checks stay on.
if(QUADROBOT_SANITIZE MATCHES "address")
    set_property(TEST qml.tst_customlist APPEND PROPERTY ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:strict_string_checks=1")
endif()
