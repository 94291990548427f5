# SPDX-License-Identifier: GPL-3.0-or-later
foreach(dir IN ITEMS texthandler sippuff mindwave eyetribe autoscroll keyswitch scriptedinput
        pocketsphinx googlespeech)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
