// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QtGlobal>

#if defined(QUADROBOT_PLUGINAPI_LIBRARY)
#define QUADROBOT_PLUGINAPI_EXPORT Q_DECL_EXPORT
#else
#define QUADROBOT_PLUGINAPI_EXPORT Q_DECL_IMPORT
#endif
