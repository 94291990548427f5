# SPDX-License-Identifier: GPL-3.0-or-later
# Every dependency comes from a Debian 12 package (scripts/debian-packages.txt) via find_package.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Qml Quick QuickTest SerialPort Network Test Svg)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# speech (PocketSphinx / GoogleSpeech plugins): PocketSphinx and libsndfile have pkg-config
# files only; the acoustic model folder comes from pocketsphinx.pc.
find_package(Qt6 6.4 REQUIRED COMPONENTS Multimedia)
find_package(PkgConfig REQUIRED)
# Debian 12's pocketsphinx.pc names /usr/include/sphinxbase, which the package does not ship
# (the headers are under the multiarch folder), so the imported target is built from the
# include folders that exist.
pkg_check_modules(PocketSphinx REQUIRED pocketsphinx)
add_library(PkgConfig::PocketSphinx INTERFACE IMPORTED)
set(_ps_includes "")
foreach(dir IN LISTS PocketSphinx_INCLUDE_DIRS)
    if(EXISTS "${dir}")
        list(APPEND _ps_includes "${dir}")
    endif()
endforeach()
set_target_properties(PkgConfig::PocketSphinx PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_ps_includes}"
    INTERFACE_LINK_LIBRARIES "${PocketSphinx_LINK_LIBRARIES}")
pkg_check_modules(SndFile REQUIRED IMPORTED_TARGET sndfile)
pkg_get_variable(QUADROBOT_POCKETSPHINX_MODELDIR pocketsphinx modeldir)
