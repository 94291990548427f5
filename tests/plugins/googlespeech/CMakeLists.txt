# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(googlespeech_test SOURCES googlespeech_test.cpp
    LIBS googlespeech_core speech_eval Quadrobot::speech Qt6::Network Qt6::Test)
