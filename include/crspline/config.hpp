/// @file
/// @brief Build-wide switches: the language and floating-point checks, the platform layer,
/// the function qualifier and exception detection.
#pragma once

// C++20 first, so that an older standard stops here with one line and not pages
// of errors about concepts and spans (#error alone lets the compiler go on): the
// name of a file that does not exist is the message.
#if !((defined(_MSVC_LANG) && _MSVC_LANG >= 202002L) || __cplusplus >= 202002L)
#  include "crspline requires C++20: compile with -std=c++20 (CMake: link crspline::crspline, which adds cxx_std_20)"
#endif

#include "detail/platform.hpp"

// -ffast-math (or -ffinite-math-only) lets the compiler drop the NaN and
// infinity checks that validate input, so that invalid points build curves
// that evaluate to garbage. Such a build stops here unless
// CRSPLINE_ALLOW_FAST_MATH is defined (README: "Using it in your build").
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__ && !defined(CRSPLINE_ALLOW_FAST_MATH)
#  error \
      "crspline: -ffast-math / -ffinite-math-only lets the compiler remove the NaN and infinity checks that validate curve input. Build the files that include crspline without it (-fno-finite-math-only), or define CRSPLINE_ALLOW_FAST_MATH to accept unchecked input."
#endif

/// @brief Qualifier put on every evaluation function that can run on a GPU.
///
/// Under CUDA it adds `__host__ __device__`, so the segment math is usable in
/// kernels; everywhere else it expands to nothing. Define it yourself before
/// including crspline to override.
#ifndef CRSPLINE_FUNC
#  if defined(__CUDACC__) || defined(__HIPCC__)
#    define CRSPLINE_FUNC __host__ __device__
#  else
#    define CRSPLINE_FUNC
#  endif
#endif

/// @brief 1 when the translation unit is compiled with C++ exceptions, else 0.
///
/// With exceptions off, the throwing constructors report the error on stderr
/// and call `std::abort()`; use the `try_create` functions instead.
#ifndef CRSPLINE_HAS_EXCEPTIONS
#  if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
#    define CRSPLINE_HAS_EXCEPTIONS 1
#  else
#    define CRSPLINE_HAS_EXCEPTIONS 0
#  endif
#endif
