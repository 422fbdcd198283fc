// Built with -mavx2 -mfma and linked before portable_main.cpp: every crspline
// function this file instantiates is one the portable file uses too.
#include "curve_work.hpp"

float avx2_part(float shift) { return curve_work(shift); }
