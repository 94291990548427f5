# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per plugin, each optional so that branches adding plugins merge without conflict.
foreach(plugin IN ITEMS texthandler sippuff mindwave eyetribe pocketsphinx googlespeech
                        autoscroll objecthandler keyswitch naivefuser)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt)
        add_subdirectory(${plugin})
    endif()
endforeach()
