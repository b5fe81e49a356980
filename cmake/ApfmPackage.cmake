# The Debian package: `cmake --build BUILD --target package` writes
# BUILD/apfm-plotter_<version>_<arch>.deb with everything `cmake --install` puts under /usr.
# Its Depends come from the binaries' linked libraries (dpkg-shlibdeps, as PlotJuggler's .deb
# does); only what no binary links (fonts for the labels, the Python module's interpreter and
# NumPy) is named by hand, in APFM_DEB_EXTRA_DEPENDS.

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME apfm-plotter)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "APFM Plotter")
set(CPACK_PACKAGE_CONTACT "APFM Plotter maintainers <apfm-plotter@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Laplace APFM obstacle avoidance: plotter, simulator and command line")
# CPack puts the summary above this as the synopsis line and indents each line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "See, scan by scan, why a mobile robot turned where it did under the Laplace
Artificial Potential Field Method: replay LiDAR runs, ROS 2 bags and MCAP
files, re-solve them with other parameters and kernels, simulate rooms and
Gazebo worlds in a 2D simulator, evaluate methods over BARN, and export the
paper's figures. Ships apfm (command line), apfm-plotter (Qt 6) and samples.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module is built for Debian's one python3 (3.11 on Debian 12) and imports NumPy.
set(APFM_DEB_EXTRA_DEPENDS "fonts-dejavu-core")
if(TARGET _apfm)
  math(EXPR apfm_python_next "${APFM_PYTHON_MINOR} + 1")
  string(APPEND APFM_DEB_EXTRA_DEPENDS ", python3 (>= 3.${APFM_PYTHON_MINOR}), "
         "python3 (<< 3.${apfm_python_next}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${APFM_DEB_EXTRA_DEPENDS}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${APFM_SOURCE_DIR}/resources/debian/prerm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Every component goes into the one package.
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_STRIP_FILES ON)
include(CPack)
