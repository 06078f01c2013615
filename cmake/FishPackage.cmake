# cpack -G DEB: a Debian package of everything cmake --install puts in place, under /usr
# (docs/install.md, The Debian package). The shared-library dependencies of the program, its
# modules (lib/fishsim) and the Python module are found by dpkg-shlibdeps; the headers' and the
# CMake package's (needed only to build against the libraries) are recommended.
set(CPACK_PACKAGE_NAME fishsim)
set(CPACK_PACKAGE_VENDOR "fishsim")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "simulator of a swimming fish (Tu & Terzopoulos mass-spring model)")
set(CPACK_PACKAGE_DESCRIPTION
    "fishsim simulates the biomechanical fish of Tu & Terzopoulos (1994) in Tu's, Lighthill's or "
    "Taylor's water: the fishsim program, its C++ libraries and CMake package, the Python module "
    "and the shipped fish and scenarios (/usr/share/fishsim).")
set(CPACK_PACKAGE_CONTACT "fishsim maintainers <fishsim@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # fishsim_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # no debug information in the package
# fishsim render --video pipes frames into ffmpeg; the Python module needs numpy and Python 3.
set(fish_deb_depends)
if(FISH_BUILD_TOOLS)
  list(APPEND fish_deb_depends ffmpeg)
endif()
if(FISH_BUILD_PYTHON)
  list(APPEND fish_deb_depends "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})"
       "python3 (<< ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}.999)" python3-numpy)
endif()
list(JOIN fish_deb_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "libeigen3-dev, libyaml-cpp-dev, libtbb-dev, nlohmann-json3-dev, libglm-dev, libstb-dev, libegl-dev, libopengl-dev")
include(CPack)
