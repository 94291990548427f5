# SPDX-License-Identifier: GPL-3.0-or-later
quadrobot_add_plugin(naivefuser SOURCES naivefuser_plugin.h naivefuser.json)
