# GLM is crspline's only dependency. A parent project may already provide
# glm::glm (add_subdirectory or FetchContent of GLM); otherwise find it.

if(NOT TARGET glm::glm)
  find_package(glm CONFIG QUIET)
endif()

if(NOT TARGET glm::glm)
  # Some GLM packages ship headers without a CMake config.
  find_path(CRSPLINE_GLM_INCLUDE_DIR glm/glm.hpp)
  if(CRSPLINE_GLM_INCLUDE_DIR)
    add_library(glm::glm INTERFACE IMPORTED)
    target_include_directories(glm::glm INTERFACE "${CRSPLINE_GLM_INCLUDE_DIR}")
  else()
    message(
      FATAL_ERROR
        "crspline needs GLM (0.9.9 or newer) and could not find it. Install it with one of:\n"
        "  Debian/Ubuntu: apt-get install libglm-dev\n"
        "  Fedora:        dnf install glm-devel\n"
        "  Homebrew:      brew install glm\n"
        "  vcpkg:         vcpkg install glm\n"
        "or point CMake at it with -Dglm_DIR=<dir containing glmConfig.cmake>.")
  endif()
endif()
