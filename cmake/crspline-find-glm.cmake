# Finds GLM, crspline's only dependency, and makes sure glm::glm exists.
# Used twice: by crspline's own build (cmake/dependencies.cmake) and by the
# installed package config, so that an install works wherever the build did.
# A parent project may already provide glm::glm (add_subdirectory or
# FetchContent of GLM). Sets CRSPLINE_GLM_FOUND.

if(NOT TARGET glm::glm)
  find_package(glm CONFIG QUIET)
endif()

if(NOT TARGET glm::glm)
  # Some GLM packages and hand installs ship the headers without a CMake config.
  find_path(CRSPLINE_GLM_INCLUDE_DIR glm/glm.hpp)
  if(CRSPLINE_GLM_INCLUDE_DIR)
    add_library(glm::glm INTERFACE IMPORTED)
    target_include_directories(glm::glm INTERFACE "${CRSPLINE_GLM_INCLUDE_DIR}")
  endif()
endif()

if(TARGET glm::glm)
  set(CRSPLINE_GLM_FOUND TRUE)
else()
  set(CRSPLINE_GLM_FOUND FALSE)
  string(
    CONCAT
    CRSPLINE_GLM_NOT_FOUND_MESSAGE
      "crspline needs GLM (0.9.9 or newer) and could not find it. Install it with one of:\n"
      "  Debian/Ubuntu: apt-get install libglm-dev\n"
      "  Fedora:        dnf install glm-devel\n"
      "  Homebrew:      brew install glm\n"
      "  vcpkg:         vcpkg install glm\n"
      "or point CMake at it with -Dglm_DIR=<dir containing glmConfig.cmake> or "
      "-DCRSPLINE_GLM_INCLUDE_DIR=<dir containing glm/glm.hpp>.")
endif()
