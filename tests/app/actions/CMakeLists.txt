# SPDX-License-Identifier: GPL-3.0-or-later
# app/actions: parser, runner (HTTP server, pty, programs), MQTT against a mosquitto broker the
# tests start themselves, espeak-ng speech rendered to WAV, the whole service in the app.
foreach(t IN ITEMS action_parse actionrunner mqtt mqtt_tls speech actionservice)
    quadrobot_add_gtest(actions_${t}_test SOURCES ${t}_test.cpp broker.h
        LIBS Quadrobot::actions Quadrobot::core Qt6::Test Qt6::Network PkgConfig::Mosquitto)
    set_target_properties(actions_${t}_test PROPERTIES AUTOMOC ON)
endforeach()
add_dependencies(actions_actionservice_test keyswitch naivefuser)
