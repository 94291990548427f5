# SPDX-License-Identifier: GPL-3.0-or-later
# QUADROBOT_SANITIZE=address,undefined (asan preset) or thread; applied to every target.
set(QUADROBOT_SANITIZE "" CACHE STRING "Comma-separated sanitizers: address,undefined or thread")
if(QUADROBOT_SANITIZE)
    add_compile_options(-fsanitize=${QUADROBOT_SANITIZE} -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=${QUADROBOT_SANITIZE})
    message(STATUS "sanitizers: ${QUADROBOT_SANITIZE}")
endif()
