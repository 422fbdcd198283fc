# Install rules: headers, the exported target, a CMake package config with its
# version file, a pkg-config file for builds without CMake, and the licence.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CRSPLINE_INSTALL_CMAKEDIR
    "${CMAKE_INSTALL_DATADIR}/cmake/crspline"
    CACHE STRING "Where crspline's CMake package files are installed")

install(
  TARGETS crspline
  EXPORT crspline-targets
  FILE_SET HEADERS)

install(
  EXPORT crspline-targets
  NAMESPACE crspline::
  DESTINATION "${CRSPLINE_INSTALL_CMAKEDIR}")

configure_package_config_file(
  cmake/crspline-config.cmake.in "${PROJECT_BINARY_DIR}/crspline-config.cmake"
  INSTALL_DESTINATION "${CRSPLINE_INSTALL_CMAKEDIR}")

# A header-only library fits any architecture.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/crspline-config-version.cmake"
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)

install(FILES "${PROJECT_BINARY_DIR}/crspline-config.cmake"
              "${PROJECT_BINARY_DIR}/crspline-config-version.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/crspline-find-glm.cmake"
        DESTINATION "${CRSPLINE_INSTALL_CMAKEDIR}")

configure_file(cmake/crspline.pc.in "${PROJECT_BINARY_DIR}/crspline.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/crspline.pc"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/pkgconfig")

# The MIT licence asks that its notice travel with the code.
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
