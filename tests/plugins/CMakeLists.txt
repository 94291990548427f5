# SPDX-License-Identifier: GPL-3.0-or-later
# tests/plugins mirrors plugins/: every folder with a CMakeLists.txt is one plugin's tests.
file(GLOB _plugin_test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS _plugin_test_dirs)
    if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
        add_subdirectory("${dir}")
    endif()
endforeach()
