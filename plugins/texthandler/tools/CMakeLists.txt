# SPDX-License-Identifier: GPL-3.0-or-later
foreach(tool IN ITEMS train-model predict-eval predict-bench)
    string(REPLACE "-" "_" source "${tool}")
    add_executable(quadrobot-${tool} ${source}.cpp)
    target_link_libraries(quadrobot-${tool} PRIVATE texthandler_core Quadrobot::i18n Quadrobot::warnings)
    target_compile_definitions(quadrobot-${tool} PRIVATE
        QUADROBOT_STANDARD_MODEL="${QUADROBOT_PRESAGE_STANDARD_MODEL}"
        QUADROBOT_VERSION="${PROJECT_VERSION}")
endforeach()
# --config evaluates the TextHandler a configuration file loads, resolved as the core does.
target_link_libraries(quadrobot-predict-eval PRIVATE Quadrobot::core)
add_dependencies(quadrobot-predict-eval texthandler)
# (The shipped models are installed with the rest of config/: cmake/Install.cmake.)
install(TARGETS quadrobot-train-model quadrobot-predict-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The shipped models are regenerated from the shipped corpora by `cmake --build --preset dev
# --target texthandler_models` (into the build tree; copy them to config/models/ to update).
# Lithuanian: lt/medical.db from the training split of the Lithuanian corpus plus its daily
# and patient statements (never the held-out file lt/medical-heldout.txt) and lt/lexicon.lm,
# their words' inflected forms (hunspell-lt, unmunch; make_lexicon.py), with the sentences of
# two Universal Dependencies Lithuanian treebanks (lt/ud-*.txt, CC BY-SA 4.0) as background
# text.
set(_models)
set(_corpora "${PROJECT_SOURCE_DIR}/config/corpora")
set(_lt_training "${_corpora}/lt/medical.txt" "${_corpora}/lt/daily.txt"
    "${_corpora}/lt/patient.txt")
foreach(topic IN ITEMS medical daily everyday lt/medical)
    set(_out "${PROJECT_BINARY_DIR}/models/${topic}.db")
    get_filename_component(_dir "${_out}" DIRECTORY)
    if(topic STREQUAL "lt/medical")
        set(_in ${_lt_training})
    else()
        set(_in "${_corpora}/${topic}.txt")
    endif()
    set(_args)
    foreach(c IN LISTS _in)
        list(APPEND _args --corpus "${c}")
    endforeach()
    add_custom_command(OUTPUT "${_out}"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${_dir}"
        COMMAND quadrobot-train-model ${_args} --cardinality 3 --out "${_out}"
        DEPENDS quadrobot-train-model ${_in}
        COMMENT "Training the ${topic} topic model")
    list(APPEND _models "${_out}")
endforeach()
set(_lexicon "${PROJECT_BINARY_DIR}/models/lt/lexicon.lm")
set(_lt_background "${_corpora}/lt/ud-alksnis.txt" "${_corpora}/lt/ud-hse.txt")
set(_args)
foreach(c IN LISTS _lt_training)
    list(APPEND _args --corpus "${c}")
endforeach()
foreach(c IN LISTS _lt_background)
    list(APPEND _args --background "${c}")
endforeach()
add_custom_command(OUTPUT "${_lexicon}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/models/lt"
    COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/make_lexicon.py" ${_args} --out "${_lexicon}"
    DEPENDS make_lexicon.py ${_lt_training} ${_lt_background}
    COMMENT "Expanding the Lithuanian corpus's words to their inflected forms")
list(APPEND _models "${_lexicon}")
add_custom_target(texthandler_models DEPENDS ${_models})
