// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/version.h"

#include <opencv2/core/version.hpp>

namespace quadrobot::vision {

const char *opencvVersion() { return CV_VERSION; }

} // namespace quadrobot::vision
