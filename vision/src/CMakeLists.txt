# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per vision area (stereo, exposure, objects, procam); each owns its
# CMakeLists.txt, which adds its sources to quadrobot_vision with target_sources().
target_sources(quadrobot_vision PRIVATE version.cpp)
foreach(area IN ITEMS common stereo exposure objects procam)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
        add_subdirectory(${area})
    endif()
endforeach()
