# Where `cmake --install` puts things, and the same places relative to the installed executable, which
# is how the program finds them (plugin/cli/install_paths.cpp): no absolute path is compiled in, so an
# installed prefix can be moved, and a .deb installs under /usr.
include(GNUInstallDirs)
set(LAB2ROAD_INSTALL_SHAREDIR "${CMAKE_INSTALL_DATADIR}/lab2road")      # data/, scripts/, calibrations/, scenarios/
set(LAB2ROAD_INSTALL_MODULEDIR "${CMAKE_INSTALL_LIBDIR}/lab2road")      # the SUMO controller modules
set(LAB2ROAD_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/lab2road")  # find_package(lab2road)
file(RELATIVE_PATH LAB2ROAD_EXE_TO_SHARE "/${CMAKE_INSTALL_BINDIR}" "/${LAB2ROAD_INSTALL_SHAREDIR}")
file(RELATIVE_PATH LAB2ROAD_EXE_TO_MODULES "/${CMAKE_INSTALL_BINDIR}" "/${LAB2ROAD_INSTALL_MODULEDIR}")
set(LAB2ROAD_INSTALL_PATH_DEFINITIONS
  LAB2ROAD_EXE_TO_SHARE="${LAB2ROAD_EXE_TO_SHARE}" LAB2ROAD_EXE_TO_MODULES="${LAB2ROAD_EXE_TO_MODULES}")
