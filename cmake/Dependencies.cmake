# SPDX-License-Identifier: GPL-3.0-or-later
# Every dependency comes from a Debian 12 package (scripts/debian-packages.txt) via find_package.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Qml Quick QuickTest SerialPort Network Test Svg)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# vision: objects (tabletop detection, thesis 4.1.2; Debian libpcl-dev 1.13)
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters segmentation features
    sample_consensus search kdtree surface recognition)
