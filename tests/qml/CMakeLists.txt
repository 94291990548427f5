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
