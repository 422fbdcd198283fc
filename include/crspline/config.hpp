/// @file
/// @brief Build-wide switches: the function qualifier and exception detection.
#pragma once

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
