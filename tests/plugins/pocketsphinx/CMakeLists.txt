# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(pocketsphinx_test
    SOURCES audiofront_test.cpp keywordspotter_test.cpp pocketsphinxhandler_test.cpp
        enrolled_test.cpp
    LIBS speech_eval pocketsphinx_core Quadrobot::speech Qt6::Test)
# The end-to-end case runs the probe with the built plugin.
add_dependencies(pocketsphinx_test pocketsphinx naivefuser quadrobot-probe
    quadrobot-speech-train)
