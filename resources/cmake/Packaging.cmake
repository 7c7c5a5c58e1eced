# SPDX-License-Identifier: MIT
# cpack -G DEB in a build folder: motioncuts_<version>_<arch>.deb (the programs, demo data,
# desktop integration, man pages) and motioncuts-dev_<version>_<arch>.deb (the core's
# headers, static libraries and CMake package). Build it from the portable preset, whose
# binaries run on any x86-64.
set(CPACK_PACKAGE_NAME motioncuts)
set(CPACK_PACKAGE_VENDOR "The MotionCuts developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# Each package's Description (its first line the synopsis) is its component's below; an empty
# summary keeps CPackDeb from prefixing both with one shared line.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "")
set(CPACK_PACKAGE_HOMEPAGE_URL ${PROJECT_HOMEPAGE_URL})
set(CPACK_PACKAGE_CONTACT "MotionCuts maintainers <maintainers@users.noreply.motioncuts.example>")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_BINARY_DIR}/resources/copyright)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_CHECKSUM SHA256)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CPACK_PACKAGE_CONTACT})
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${PROJECT_HOMEPAGE_URL})
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The shared libraries the binaries link (Qt, libstdc++, libGL...) are found by dpkg-shlibdeps
# (Debian dpkg-dev); what is only loaded at run time is listed by hand: Qt's xcb/wayland
# platform plugins, the Mesa GL drivers (the skeleton view needs OpenGL 3.3).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME motioncuts)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION graphics)
# shlibdeps already lists libqt6opengl6 (with its version) among the linked libraries.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1-mesa-dri")
# Qt's SVG icon engine (libqt6svg6 in Debian 12) draws the window icon; the icon theme owns
# share/icons/hicolor.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "libqt6svg6, hicolor-icon-theme")
# CPackDeb indents the lines and turns an empty one into " .".
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "motion-capture segmentation editor and command line (normalized cuts)
MotionCuts cuts long motion-capture takes (Acclaim ASF/AMC, BVH) into
high-level behaviours (walk, jump, punch, kick...) with normalized cuts on a
motion similarity graph, and lets an animator check, adjust and export the
cuts.

This package holds the Qt editor (motioncuts), the command-line tool
(motioncuts-cli: info, segment, evaluate, export, batch) and a demo clip.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME motioncuts-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), libspectra-dev (>= 1.0), libglm-dev")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "MotionCuts segmentation core: static libraries and CMake package
The MotionCuts core (clip readers and writers, skeleton, features, motion
similarity graph, normalized-cut segmentation, evaluation) as static
libraries with their headers and a CMake package: find_package(MotionCuts)
gives MotionCuts::core.")

include(CPack)
