# SPDX-License-Identifier: GPL-3.0-or-later
# SipPuff (thesis 3.5.1): report decoding, the fig. 3.5 state machine, the hidapi seam and
# the worker-thread reader live in sippuff_core, which the plugin and the tests both link.
add_library(sippuff_core STATIC
    src/hidreport.h src/hidreport.cpp
    src/hidtransport.h src/hidtransport.cpp src/hidapibackend.cpp
    src/hidreader.h src/hidreader.cpp
    src/sippuffstatemachine.h src/sippuffstatemachine.cpp
    src/sippuffhandler.h src/sippuffhandler.cpp
    src/sippuffconfig.h src/sippuffconfig.cpp)
set_target_properties(sippuff_core PROPERTIES AUTOMOC ON)
target_include_directories(sippuff_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sippuff_core
    PUBLIC Quadrobot::pluginapi Quadrobot::devicekit Qt6::Core
    PRIVATE PkgConfig::hidapi Quadrobot::warnings)

quadrobot_add_plugin(sippuff SOURCES sippuff_plugin.h sippuff_plugin.cpp sippuff.json
    LIBS sippuff_core)
