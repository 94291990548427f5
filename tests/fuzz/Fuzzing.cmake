# SPDX-License-Identifier: GPL-3.0-or-later
# quadrobot_add_fuzzer(<name> SOURCES ... [LIBS ...] [DEFINES ...] [INCLUDES ...]
#                      [CORPUS <dir>...])
# One fuzz target = sources defining LLVMFuzzerTestOneInput. Regression inputs live in
# tests/fuzz/regressions/<name>/ (one file per crash found, named after what it broke).
# The CORPUS folders seed the fuzzer and are replayed by the CTest too.
# build/<preset>/fuzz-targets.txt: one line per target (name, then its seed folders) for
# scripts/fuzz.sh.
set(QUADROBOT_FUZZ_LIST ${PROJECT_BINARY_DIR}/fuzz-targets.txt)
file(WRITE ${QUADROBOT_FUZZ_LIST} "")
if(QUADROBOT_FUZZ AND NOT TARGET fuzzers)
    add_custom_target(fuzzers)
endif()

function(quadrobot_add_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFINES;INCLUDES;CORPUS" ${ARGN})
    set(_regress ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set(_dirs "")
    foreach(dir IN ITEMS ${_regress} ${ARG_CORPUS})
        if(IS_DIRECTORY ${dir})
            list(APPEND _dirs ${dir})
        endif()
    endforeach()

    set(_targets ${name}_replay)
    add_executable(${name}_replay ${ARG_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    if(QUADROBOT_FUZZ)
        list(APPEND _targets ${name}_fuzzer)
        add_executable(${name}_fuzzer ${ARG_SOURCES})
        target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
        add_dependencies(fuzzers ${name}_fuzzer)
        string(REPLACE ";" " " _line "${name} ${_dirs}")
        file(APPEND ${QUADROBOT_FUZZ_LIST} "${_line}\n")
    endif()
    foreach(t IN LISTS _targets)
        target_link_libraries(${t} PRIVATE ${ARG_LIBS} Qt6::Core Quadrobot::warnings)
        target_compile_definitions(${t} PRIVATE ${ARG_DEFINES})
        target_include_directories(${t} PRIVATE ${ARG_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR})
    endforeach()
    add_test(NAME fuzz.${name} COMMAND ${name}_replay ${_dirs})
    set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
        TIMEOUT 600 LABELS fuzz)
endfunction()
