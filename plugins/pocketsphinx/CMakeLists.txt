# SPDX-License-Identifier: GPL-3.0-or-later
add_library(pocketsphinx_core STATIC
    keywordspotter.h keywordspotter.cpp
    keywordtemplates.h keywordtemplates.cpp
    keywordverifier.h keywordverifier.cpp
    pocketsphinxhandler.h pocketsphinxhandler.cpp
    pocketsphinxparams.h pocketsphinxparams.cpp)
set_target_properties(pocketsphinx_core PROPERTIES AUTOMOC ON)
target_include_directories(pocketsphinx_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pocketsphinx_core PRIVATE
    QUADROBOT_POCKETSPHINX_MODELDIR="${QUADROBOT_POCKETSPHINX_MODELDIR}")
target_link_libraries(pocketsphinx_core
    PUBLIC Quadrobot::pluginapi Quadrobot::speech
    PRIVATE Quadrobot::warnings PkgConfig::PocketSphinx)
quadrobot_add_plugin(pocketsphinx SOURCES pocketsphinx_plugin.h pocketsphinx.json
    LIBS pocketsphinx_core)

add_subdirectory(tools)
