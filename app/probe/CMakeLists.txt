# SPDX-License-Identifier: GPL-3.0-or-later
# quadrobot-probe: the administrator's device check from a terminal.
add_executable(quadrobot-probe main.cpp)
target_link_libraries(quadrobot-probe PRIVATE Quadrobot::core Quadrobot::warnings)
target_compile_definitions(quadrobot-probe PRIVATE QUADROBOT_VERSION="${PROJECT_VERSION}")
install(TARGETS quadrobot-probe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
