# SPDX-License-Identifier: GPL-3.0-or-later
# vision area "objects": RGB-D sources, tabletop detection (thesis 4.1.2), tracking.
# Only pcl_pipeline.cpp, pcl_classify.cpp and openni2_source.cpp include PCL headers; the public
# headers use plain structs + Eigen (+ OpenCV for the stereo source).
target_sources(quadrobot_vision PRIVATE
    rgbd_source.cpp
    rgbd_source_factory.cpp
    stereo_rgbd_source.cpp
    openni2_source.cpp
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
# Debian's PCL is built as C++14, where Eigen gives its aligned types (pcl::PointCloud, via
# PCL_MAKE_ALIGNED_OPERATOR_NEW) class operators new/delete over malloc/free; in our C++20 the
# same macro is empty (C++17 aligned new). The files that share PCL's types compile Eigen the
# way PCL did, so an object PCL allocates is freed the same way (ASan: alloc-dealloc-mismatch).
set(_objects_pcl_abi EIGEN_HAS_CXX17_OVERALIGN=0)
set_source_files_properties(pcl_pipeline.cpp pcl_classify.cpp
    TARGET_DIRECTORY quadrobot_vision PROPERTIES COMPILE_OPTIONS "${_objects_pcl_includes}"
    COMPILE_DEFINITIONS "${_objects_pcl_abi}")
# The OpenNI2 source (Kinect v1 / Xtion) when PCL's io library has the OpenNI2 grabber (Debian
# 12's does, with libopenni2-dev); otherwise openni2_source.cpp builds a stub that says so.
find_file(QUADROBOT_PCL_OPENNI2_GRABBER pcl/io/openni2_grabber.h PATHS ${PCL_INCLUDE_DIRS}
    NO_DEFAULT_PATH)
if(QUADROBOT_PCL_OPENNI2_GRABBER AND OPENNI2_INCLUDE_DIR)
    set_source_files_properties(openni2_source.cpp TARGET_DIRECTORY quadrobot_vision PROPERTIES
        COMPILE_OPTIONS "${_objects_pcl_includes};-isystem${OPENNI2_INCLUDE_DIR}"
        COMPILE_DEFINITIONS "QUADROBOT_HAVE_OPENNI2=1;${_objects_pcl_abi}")
    message(STATUS "vision/objects: OpenNI2 source with ${QUADROBOT_PCL_OPENNI2_GRABBER}")
else()
    message(STATUS "vision/objects: no OpenNI2 grabber in PCL; the OpenNI2 source is off")
endif()
# The PCL component libraries themselves, not ${PCL_LIBRARIES}: that list also names the
# VTK Qt 5 GUI targets (PCL's optional io/visualisation deps), and Qt 5 must not be linked
# into a Qt 6 process. The libraries' own DT_NEEDED entries bring what they need at run time.
set(_objects_pcl_libs)
foreach(c IN ITEMS COMMON IO FILTERS SEGMENTATION FEATURES SAMPLE_CONSENSUS SEARCH KDTREE
        SURFACE OCTREE RECOGNITION)
    list(APPEND _objects_pcl_libs "${PCL_${c}_LIBRARY}")
endforeach()
target_link_libraries(quadrobot_vision PRIVATE ${_objects_pcl_libs})
