# SPDX-License-Identifier: GPL-3.0-or-later
# object_eval: the pipeline against labelled scenes (docs/objects.md "Evaluation").
add_executable(object_eval object_eval.cpp)
target_link_libraries(object_eval PRIVATE Quadrobot::vision Quadrobot::warnings)
