# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(exposure_sim exposure_sim.cpp)
target_link_libraries(exposure_sim PRIVATE Quadrobot::vision Quadrobot::warnings)
