// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace quadrobot::vision {

/// The OpenCV version the vision library was built against, e.g. "4.6.0".
const char *opencvVersion();

} // namespace quadrobot::vision
