// Built with the project's portable flags and linked after avx2_part.cpp: run
// on a CPU without AVX (qemu-x86_64 -cpu Nehalem) it must not reach any of
// that file's AVX2 code. With an argument it calls the AVX2 file too (for a
// CPU that has AVX2), so that the two files' results can be compared.
#include <cmath>
#include <cstdio>

#include "curve_work.hpp"

float avx2_part(float shift);

int main(int argc, char**) {
  float const portable = curve_work(6.0f);
  if (!std::isfinite(portable)) {
    std::puts("portable path: not finite");
    return 1;
  }
  if (argc > 1) {
    float const avx2 = avx2_part(6.0f);
    // The two paths round differently (fused multiply-adds), not more.
    if (!(std::fabs(avx2 - portable) <= 1e-4f * std::fabs(portable))) {
      std::printf("portable %.9g, AVX2 %.9g\n", static_cast<double>(portable),
                  static_cast<double>(avx2));
      return 1;
    }
  }
  std::printf("portable path: %.9g\n", static_cast<double>(portable));
  return 0;
}
