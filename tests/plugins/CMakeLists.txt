# SPDX-License-Identifier: GPL-3.0-or-later
# tests/plugins mirrors plugins/: one folder per plugin with tests.
foreach(dir IN ITEMS texthandler sippuff mindwave eyetribe autoscroll keyswitch scriptedinput)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
