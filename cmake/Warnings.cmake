# SPDX-License-Identifier: GPL-3.0-or-later
# One INTERFACE target carries the warning flags; every project target links it.
add_library(quadrobot_warnings INTERFACE)
add_library(Quadrobot::warnings ALIAS quadrobot_warnings)
target_compile_options(quadrobot_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor
        -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2>
    $<$<BOOL:${QUADROBOT_WERROR}>:-Werror>)
