# SPDX-License-Identifier: GPL-3.0-or-later
# Every dependency comes from a Debian 12 package (scripts/debian-packages.txt) via find_package.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Qml Quick QuickTest SerialPort Network Test Svg Charts)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d photo videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# analyst report: fast JSON-lines reading
find_package(simdjson REQUIRED)
# Device plugins (issue 5): the SipPuff plugin reads HID reports through hidapi's hidraw
# backend (the kernel's /dev/hidraw*, no libusb detaching of the mouse driver needed).
find_package(PkgConfig REQUIRED)
pkg_check_modules(hidapi REQUIRED IMPORTED_TARGET hidapi-hidraw)
