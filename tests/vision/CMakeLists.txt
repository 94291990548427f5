# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_gtest(vision_version_test SOURCES version_test.cpp LIBS Quadrobot::vision)
foreach(area IN ITEMS stereo exposure objects procam)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
        add_subdirectory(${area})
    endif()
endforeach()
