# SPDX-License-Identifier: GPL-3.0-or-later
# ObjectHandler (thesis 3.5.9): the vision pipeline on a worker thread + the object list model.
add_library(objecthandler_core STATIC objecthandler.h objecthandler.cpp objectlistmodel.h
    objectlistmodel.cpp projectorlink.h projectorlink.cpp tableframe.h tableframe.cpp)
set_target_properties(objecthandler_core PROPERTIES AUTOMOC ON)
target_include_directories(objecthandler_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(objecthandler_core
    PUBLIC Quadrobot::pluginapi Quadrobot::vision Quadrobot::projector Qt6::Core Qt6::Gui
    PRIVATE Quadrobot::warnings)
quadrobot_add_plugin(objecthandler SOURCES objecthandler_plugin.h objecthandler.json
    LIBS objecthandler_core)
