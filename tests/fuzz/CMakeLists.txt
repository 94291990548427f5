# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets (docs/reliability.md). Every target is one LLVMFuzzerTestOneInput source.
#  - Every build with tests: <name>_replay runs the target's regression inputs
#    (tests/fuzz/regressions/<name>/) and its seed corpus through the same function, as the
#    CTest "fuzz.<name>" (so a crash found once stays fixed, under gcc and the asan preset).
#  - The fuzz preset (clang, QUADROBOT_FUZZ=ON): <name>_fuzzer, a libFuzzer executable, all
#    of them behind the target `fuzzers`; scripts/fuzz.sh runs them.
include(${CMAKE_CURRENT_SOURCE_DIR}/Fuzzing.cmake)

set(_seed ${QUADROBOT_SHARED_DATA_DIR})
set(_cfg ${PROJECT_SOURCE_DIR}/config)

quadrobot_add_fuzzer(thinkgear SOURCES thinkgear_fuzz.cpp LIBS mindwave_core
    CORPUS ${_seed}/devices/mindwave ${CMAKE_CURRENT_SOURCE_DIR}/seeds/thinkgear)
quadrobot_add_fuzzer(eyetribe SOURCES eyetribe_fuzz.cpp LIBS eyetribe_core
    CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/eyetribe)
quadrobot_add_fuzzer(hidreport SOURCES hidreport_fuzz.cpp LIBS sippuff_core
    CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/hidreport)
quadrobot_add_fuzzer(config_xml SOURCES config_fuzz.cpp LIBS Quadrobot::core
    CORPUS ${_cfg} ${PROJECT_SOURCE_DIR}/tests/app/core/data)
quadrobot_add_fuzzer(list_xml SOURCES list_fuzz.cpp LIBS Quadrobot::core
    CORPUS ${_cfg}/lists ${PROJECT_SOURCE_DIR}/tests/app/core/data)
quadrobot_add_fuzzer(layout_xml SOURCES layout_fuzz.cpp LIBS Quadrobot::core
    CORPUS ${_cfg}/layouts)
quadrobot_add_fuzzer(pfm SOURCES vision_fuzz.cpp
    ${PROJECT_SOURCE_DIR}/vision/src/stereo/pfm.cpp
    LIBS opencv_core
    DEFINES QUADROBOT_FUZZ_PFM
    INCLUDES ${PROJECT_SOURCE_DIR}/vision/include ${OpenCV_INCLUDE_DIRS}
    CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/pfm)
quadrobot_add_fuzzer(middlebury_calib SOURCES vision_fuzz.cpp
    ${PROJECT_SOURCE_DIR}/vision/src/stereo/middlebury.cpp
    ${PROJECT_SOURCE_DIR}/vision/src/stereo/pfm.cpp
    ${PROJECT_SOURCE_DIR}/vision/src/stereo/stereo_metrics.cpp
    LIBS opencv_core opencv_imgcodecs opencv_imgproc
    DEFINES QUADROBOT_FUZZ_CALIB
    INCLUDES ${PROJECT_SOURCE_DIR}/vision/include ${OpenCV_INCLUDE_DIRS}
    CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/calib)
quadrobot_add_fuzzer(eventlog SOURCES eventlog_fuzz.cpp LIBS quadrobot_report
    CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/eventlog)
# Item actions (MQTT/HTTP/serial/program definitions in list and main XML).
quadrobot_add_fuzzer(actions SOURCES actions_fuzz.cpp LIBS Quadrobot::actions
    CORPUS ${_cfg}/lists ${_cfg})
