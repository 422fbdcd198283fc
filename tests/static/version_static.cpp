// The version macros match the CMake project version (passed in by tests/CMakeLists.txt).
#include <crspline/version.hpp>

static_assert(CRSPLINE_VERSION_MAJOR == CRSPLINE_PROJECT_VERSION_MAJOR,
              "version.hpp CRSPLINE_VERSION_MAJOR differs from project(VERSION)");
static_assert(CRSPLINE_VERSION_MINOR == CRSPLINE_PROJECT_VERSION_MINOR,
              "version.hpp CRSPLINE_VERSION_MINOR differs from project(VERSION)");
static_assert(CRSPLINE_VERSION_PATCH == CRSPLINE_PROJECT_VERSION_PATCH,
              "version.hpp CRSPLINE_VERSION_PATCH differs from project(VERSION)");
// NOLINTNEXTLINE(misc-redundant-expression): both sides are macros; equal is the point.
static_assert(CRSPLINE_VERSION == CRSPLINE_VERSION_MAJOR * 10000 + CRSPLINE_VERSION_MINOR * 100 +
                                      CRSPLINE_VERSION_PATCH);
