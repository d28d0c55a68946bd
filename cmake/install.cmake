# `cmake --install build --prefix P`: the program, its SUMO controller modules, the model library with
# its headers and a CMake package (find_package(lab2road) -> lab2road::model), and the data, scripts,
# calibrations and scenarios under share/lab2road. docs/install.md describes the result.
include(CMakePackageConfigHelpers)

install(TARGETS lab2road RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS lab2road_sumo lab2road_traci LIBRARY DESTINATION ${LAB2ROAD_INSTALL_MODULEDIR})

# The model library is static: one archive, no SONAME or symbol visibility to keep stable while the API
# is young, and the program and its modules stay self-contained. Its users therefore link Ceres too,
# which lab2roadConfig.cmake finds for them.
install(TARGETS lab2road_model EXPORT lab2roadTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lab2road)
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lab2road FILES_MATCHING PATTERN "*.hpp")
install(EXPORT lab2roadTargets NAMESPACE lab2road:: FILE lab2roadTargets.cmake DESTINATION ${LAB2ROAD_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/lab2roadConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lab2roadConfig.cmake
  INSTALL_DESTINATION ${LAB2ROAD_INSTALL_CMAKEDIR} PATH_VARS LAB2ROAD_INSTALL_SHAREDIR)
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lab2roadConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lab2roadConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lab2roadConfigVersion.cmake
  DESTINATION ${LAB2ROAD_INSTALL_CMAKEDIR})

# What the program reads at run time (the cycles, the plotting scripts) and what a user starts from.
install(DIRECTORY data/ DESTINATION ${LAB2ROAD_INSTALL_SHAREDIR}/data)
install(DIRECTORY calibrations/ DESTINATION ${LAB2ROAD_INSTALL_SHAREDIR}/calibrations)
install(DIRECTORY scenarios/ DESTINATION ${LAB2ROAD_INSTALL_SHAREDIR}/scenarios PATTERN "__pycache__" EXCLUDE)
install(FILES scripts/plot_common.py scripts/plot_validation.py scripts/plot_diagnosis.py scripts/plot_study.py
  DESTINATION ${LAB2ROAD_INSTALL_SHAREDIR}/scripts)
install(PROGRAMS scripts/bench-epa scripts/epa-ceiling.py DESTINATION ${LAB2ROAD_INSTALL_SHAREDIR}/scripts)
install(FILES README.md docs/install.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# `cd build && cpack -G DEB`: one package with the program, the library and the data.
set(CPACK_PACKAGE_NAME lab2road)
set(CPACK_PACKAGE_VENDOR "lab2road")
set(CPACK_PACKAGE_CONTACT "lab2road maintainers <lab2road@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Calibrated per-vehicle CO2 models coupled to the SUMO traffic simulator")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries' packages come from dpkg-shlibdeps (Boost.Program_options, pugixml, Open MPI, and
# glog, SuiteSparse, LAPACK under Debian's Ceres, whose own archive is linked in); SUMO's libsumocpp has
# no shlibs entry, so sumo is named here, with what the plots need (python3-matplotlib).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "sumo (>= 1.15), python3, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libceres-dev, nlohmann-json3-dev, sumo-tools")
include(CPack)
