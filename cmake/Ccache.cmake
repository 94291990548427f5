# SPDX-License-Identifier: GPL-3.0-or-later
# Use ccache for every compiler launch when it is installed (Debian package `ccache`).
# The cache lives in ~/.cache/ccache on this machine, so CI on the same machine reuses it.
find_program(QUADROBOT_CCACHE ccache)
if(QUADROBOT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_C_COMPILER_LAUNCHER "${QUADROBOT_CCACHE}" CACHE STRING "" FORCE)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${QUADROBOT_CCACHE}" CACHE STRING "" FORCE)
    message(STATUS "ccache: ${QUADROBOT_CCACHE}")
endif()
