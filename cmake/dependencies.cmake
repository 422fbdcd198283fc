# GLM is crspline's only dependency; cmake/crspline-find-glm.cmake finds it
# the same way here and in the installed package config.

include(${CMAKE_CURRENT_LIST_DIR}/crspline-find-glm.cmake)
if(NOT CRSPLINE_GLM_FOUND)
  message(FATAL_ERROR "${CRSPLINE_GLM_NOT_FOUND_MESSAGE}")
endif()
if(glm_VERSION)
  message(STATUS "crspline: GLM ${glm_VERSION} from ${glm_DIR}")
else()
  message(STATUS "crspline: GLM headers from ${CRSPLINE_GLM_INCLUDE_DIR} (no CMake config)")
endif()
