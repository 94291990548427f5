# SPDX-License-Identifier: GPL-3.0-or-later
# Exposure control (thesis 4.2, 5.4): H_ct measure, cascade controller, camera simulator,
# bracketed-stack radiance recovery, V4L2 back end and the lens-cap experiment runner.
target_sources(quadrobot_vision PRIVATE
    exposure_measure.cpp
    exposure_controller.cpp
    camera_simulator.cpp
    exposure_stack.cpp
    exposure_experiment.cpp
    exposure_camera.cpp
    v4l2_camera.cpp)
