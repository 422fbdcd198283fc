// The README's API tour, compiled and run as pasted: CMake copies the first
// ```cpp block of README.md into readme_tour.inc, included here inside main().
// Its own #include lines are no-ops there: the headers are already included.
#include <crspline/crspline.hpp>

#include <vector>

int main() {
#include "readme_tour.inc"
  return 0;
}
