# SPDX-License-Identifier: GPL-3.0-or-later
add_library(googlespeech_core STATIC
    googlespeechhandler.h googlespeechhandler.cpp
    googlespeechparams.h googlespeechparams.cpp httpposter.h httpposter.cpp)
set_target_properties(googlespeech_core PROPERTIES AUTOMOC ON)
target_include_directories(googlespeech_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(googlespeech_core
    PUBLIC Quadrobot::pluginapi Quadrobot::speech
    PRIVATE CURL::libcurl Quadrobot::warnings)
quadrobot_add_plugin(googlespeech SOURCES googlespeech_plugin.h googlespeech.json
    LIBS googlespeech_core)
