/// @file
/// @brief The platform layer: which instruction sets this file is built for, which of them
/// crspline's kernels use, and the inline namespace named after them.
#pragma once

// A header-only library is compiled anew in every file that includes it, with that
// file's flags. A function the compiler did not inline is a weak symbol, and the
// linker keeps one copy of it for the whole program: without care, the copy from a
// file built with -mavx2 serves a file built for older CPUs too, which then dies of
// SIGILL there. So everything crspline defines lives in an inline namespace named
// after the instruction sets the file may use (crspline::isa_avx2_fma, ...): files
// built with different flags share no crspline symbol, and the names users write
// (crspline::CatmullRomCurve) are unchanged. A crspline object therefore does not
// cross between files built for different instruction sets (the link fails: its
// type differs); pass its points, or build both files with the same flags.

// What the compiler may emit in this file, from the strongest level down.
#if defined(__AVX512F__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_avx512
#elif defined(__AVX2__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_avx2
#elif defined(__AVX__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_avx
#elif defined(__SSE4_2__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_sse4_2
#elif defined(__SSE4_1__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_sse4_1
#elif defined(__SSSE3__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_ssse3
#elif defined(__SSE3__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_sse3
#elif defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_sse2
#elif defined(__ARM_NEON) && defined(__aarch64__)
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_neon
#else
#  define CRSPLINE_DETAIL_ISA_LEVEL isa_generic
#endif
#if defined(__FMA__)
#  define CRSPLINE_DETAIL_ISA_FMA _fma
#else
#  define CRSPLINE_DETAIL_ISA_FMA
#endif

// CRSPLINE_FORCE_PORTABLE, defined before including crspline, keeps its kernels to
// plain C++ (no intrinsics) whatever the file's flags; the compiler may still
// vectorize them.
#if defined(CRSPLINE_FORCE_PORTABLE)
#  define CRSPLINE_DETAIL_ISA_PORTABLE _portable
#else
#  define CRSPLINE_DETAIL_ISA_PORTABLE
#endif

#define CRSPLINE_DETAIL_CONCAT3(a, b, c) a##b##c
#define CRSPLINE_DETAIL_NAME3(a, b, c) CRSPLINE_DETAIL_CONCAT3(a, b, c)

// The inline namespace inside `crspline` that holds everything crspline
// defines, named after this file's instruction sets (isa_sse2, isa_avx2_fma, ...),
// and the lines that open and close it around every header's code. (The API
// reference, made by Doxygen, sees plain `namespace crspline`: docs/Doxyfile.in.)
#define CRSPLINE_ISA_NAMESPACE                                              \
  CRSPLINE_DETAIL_NAME3(CRSPLINE_DETAIL_ISA_LEVEL, CRSPLINE_DETAIL_ISA_FMA, \
                        CRSPLINE_DETAIL_ISA_PORTABLE)
#define CRSPLINE_NAMESPACE_BEGIN \
  namespace crspline {           \
  inline namespace CRSPLINE_ISA_NAMESPACE {
#define CRSPLINE_NAMESPACE_END \
  }                            \
  }

// The kernels' instruction sets, decided here once: 1 where a kernel may use it.
#if !defined(CRSPLINE_FORCE_PORTABLE) && defined(__AVX2__) && defined(__FMA__)
#  define CRSPLINE_DETAIL_AVX2_FMA 1
#else
#  define CRSPLINE_DETAIL_AVX2_FMA 0
#endif
#if !defined(CRSPLINE_FORCE_PORTABLE) && defined(__AVX512F__)
#  define CRSPLINE_DETAIL_AVX512 1
#else
#  define CRSPLINE_DETAIL_AVX512 0
#endif
#if !defined(CRSPLINE_FORCE_PORTABLE) && defined(__AVX__)
#  define CRSPLINE_DETAIL_AVX 1
#else
#  define CRSPLINE_DETAIL_AVX 0
#endif
#if !defined(CRSPLINE_FORCE_PORTABLE) && \
    (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#  define CRSPLINE_DETAIL_SSE2 1
#else
#  define CRSPLINE_DETAIL_SSE2 0
#endif
#if !defined(CRSPLINE_FORCE_PORTABLE) && defined(__ARM_NEON) && defined(__aarch64__)
#  define CRSPLINE_DETAIL_NEON 1
#else
#  define CRSPLINE_DETAIL_NEON 0
#endif

// The hot path of every query (the lookup, the segment's value), inlined into
// its caller: left to itself GCC 12 calls it out of line once both layouts'
// paths are in it, and a call per query costs as much as the query in the
// caches.
#if defined(__GNUC__) || defined(__clang__)
#  define CRSPLINE_DETAIL_INLINE [[gnu::always_inline]] inline
#else
#  define CRSPLINE_DETAIL_INLINE inline
#endif
