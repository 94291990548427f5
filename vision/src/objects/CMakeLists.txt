# SPDX-License-Identifier: GPL-3.0-or-later
# vision area "objects": RGB-D sources, tabletop detection (thesis 4.1.2), tracking.
# Only pcl_pipeline.cpp and pcl_classify.cpp include PCL headers; the public headers use plain
# structs + Eigen.
target_sources(quadrobot_vision PRIVATE
    rgbd_source.cpp
    object_tracker.cpp
    organised_segmentation.cpp
    pcl_pipeline.cpp
    pcl_classify.cpp)
# PCL include dirs as system dirs for those two files only (its headers are not -Werror clean).
set(_objects_pcl_includes)
# (/usr/include itself is left out: as -isystem it breaks libstdc++'s #include_next.)
foreach(dir IN LISTS PCL_INCLUDE_DIRS)
    if(NOT dir STREQUAL "/usr/include")
        list(APPEND _objects_pcl_includes "-isystem${dir}")
    endif()
endforeach()
set_source_files_properties(pcl_pipeline.cpp pcl_classify.cpp
    TARGET_DIRECTORY quadrobot_vision PROPERTIES COMPILE_OPTIONS "${_objects_pcl_includes}")
# The PCL component libraries themselves, not ${PCL_LIBRARIES}: that list also names the
# VTK Qt 5 GUI targets (PCL's optional io/visualisation deps), and Qt 5 must not be linked
# into a Qt 6 process. The libraries' own DT_NEEDED entries bring what they need at run time.
set(_objects_pcl_libs)
foreach(c IN ITEMS COMMON IO FILTERS SEGMENTATION FEATURES SAMPLE_CONSENSUS SEARCH KDTREE
        SURFACE OCTREE RECOGNITION)
    list(APPEND _objects_pcl_libs "${PCL_${c}_LIBRARY}")
endforeach()
target_link_libraries(quadrobot_vision PRIVATE ${_objects_pcl_libs})
