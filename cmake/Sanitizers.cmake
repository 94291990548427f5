# SPDX-License-Identifier: GPL-3.0-or-later
# QUADROBOT_SANITIZE=address,undefined (asan preset) or thread; applied to every target.
set(QUADROBOT_SANITIZE "" CACHE STRING "Comma-separated sanitizers: address,undefined or thread")
if(QUADROBOT_SANITIZE)
    add_compile_options(-fsanitize=${QUADROBOT_SANITIZE} -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=${QUADROBOT_SANITIZE})
    message(STATUS "sanitizers: ${QUADROBOT_SANITIZE}")
    if(QUADROBOT_SANITIZE MATCHES "address")
        # Eigen turns off "glibc malloc is 16-byte aligned" under __SANITIZE_ADDRESS__ and
        # then allocates through its own handmade_aligned_malloc (pointer offset in front).
        # Debian's PCL is built without ASan and frees the same Eigen-aligned vectors with
        # plain free(): a bad-free in OrganizedMultiPlaneSegmentation. One allocator rule for
        # both sides; Debug's eigen_assert still checks every pointer really is aligned.
        add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
endif()

# QUADROBOT_FUZZ (fuzz preset, clang only): every library gets libFuzzer's coverage
# instrumentation; the fuzz targets themselves link -fsanitize=fuzzer (tests/fuzz).
option(QUADROBOT_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(QUADROBOT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "QUADROBOT_FUZZ needs clang (cmake --preset fuzz)")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
