# SPDX-License-Identifier: GPL-3.0-or-later
# Command-line tools of the vision library (stereo_eval, exposure_sim, object_eval, ...).
foreach(area IN ITEMS stereo exposure objects procam)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
        add_subdirectory(${area})
    endif()
endforeach()
