# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per plugin; each is one shared library (design.md "Layout").
file(GLOB _plugin_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS _plugin_dirs)
    if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
        add_subdirectory("${dir}")
    endif()
endforeach()

# `cmake --build ... --target plugins` builds every plugin (scripts/run.sh).
get_property(_all_plugins GLOBAL PROPERTY QUADROBOT_PLUGINS)
add_custom_target(plugins)
add_dependencies(plugins ${_all_plugins})
