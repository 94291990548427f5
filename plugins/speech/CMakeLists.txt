# SPDX-License-Identifier: GPL-3.0-or-later
# The speech front end shared by the PocketSphinx and GoogleSpeech plugins, their tools and
# tests: audio files (libsndfile), live microphone (Qt Multimedia), an energy utterance
# segmenter, and the keyword -> command table. A static library, not a plugin.
add_library(quadrobot_speech STATIC
    audiofile.h audiofile.cpp
    audiosource.h audiosource.cpp
    utterancesegmenter.h utterancesegmenter.cpp
    keywordtable.h keywordtable.cpp)
add_library(Quadrobot::speech ALIAS quadrobot_speech)
set_target_properties(quadrobot_speech PROPERTIES AUTOMOC ON)
target_include_directories(quadrobot_speech PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quadrobot_speech
    PUBLIC Quadrobot::pluginapi Qt6::Core Qt6::Multimedia
    PRIVATE Quadrobot::warnings PkgConfig::SndFile)
