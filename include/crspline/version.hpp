/// @file
/// @brief The library version, kept equal to the CMake project version by a test.
#pragma once

/// @brief Major version: incremented on incompatible API changes.
#define CRSPLINE_VERSION_MAJOR 0
/// @brief Minor version: incremented on compatible additions.
#define CRSPLINE_VERSION_MINOR 3
/// @brief Patch version: incremented on fixes.
#define CRSPLINE_VERSION_PATCH 0
/// @brief The whole version as one number, MAJOR * 10000 + MINOR * 100 + PATCH.
#define CRSPLINE_VERSION \
  (CRSPLINE_VERSION_MAJOR * 10000 + CRSPLINE_VERSION_MINOR * 100 + CRSPLINE_VERSION_PATCH)
