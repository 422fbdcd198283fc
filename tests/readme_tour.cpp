// The README's code, compiled and run as pasted: CMake copies every ```cpp
// block of README.md, each in its own scope, into readme_tour.inc, included
// here inside main().
// Its own #include lines are no-ops there: the headers are already included.
#include <crspline/crspline.hpp>

#include <vector>

#include <cstdio>
#include <exception>

int main() {
  try {
#include "readme_tour.inc"
  } catch (std::exception const& e) {
    std::fprintf(stderr, "README tour: %s\n", e.what());
    return 1;
  }
  return 0;
}
