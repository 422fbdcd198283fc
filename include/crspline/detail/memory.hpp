/// @file
/// @brief Writing large blocks: streaming stores past the caches, and huge pages for the
/// largest blocks on Linux.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <utility>
#include <vector>

#include "../config.hpp"
#include "algorithm.hpp"

#if CRSPLINE_DETAIL_SSE2
#  include <emmintrin.h>
#endif
#if defined(__linux__) && !defined(CRSPLINE_NO_HUGE_PAGES)
#  include <sys/mman.h>
#endif

CRSPLINE_NAMESPACE_BEGIN
namespace detail {

// Asks for the cache line holding p ahead of its use (a hint: nothing where
// the compiler has no such builtin). Always inlined, and so must be every
// function that only prefetches: GCC 12 takes a function whose one effect is
// a prefetch for one without effects, and drops the calls to it.
CRSPLINE_DETAIL_INLINE void prefetch([[maybe_unused]] void const* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#endif
}

// An owned block of uninitialized bytes, move-only, aligned to `align` (a
// power of two; new std::byte[] where that is no more than operator new
// gives anyway): what a curve's storage is carved from, without all of
// <memory> for a unique_ptr.
class ByteBlock {
 public:
  ByteBlock() noexcept = default;
  explicit ByteBlock(std::size_t bytes, std::size_t align = __STDCPP_DEFAULT_NEW_ALIGNMENT__)
      : bytes_(align > __STDCPP_DEFAULT_NEW_ALIGNMENT__
                   ? static_cast<std::byte*>(::operator new(bytes, std::align_val_t(align)))
                   : new std::byte[bytes]),
        align_(align) {}
  ByteBlock(ByteBlock const&) = delete;
  ByteBlock& operator=(ByteBlock const&) = delete;
  ByteBlock(ByteBlock&& other) noexcept
      : bytes_(std::exchange(other.bytes_, nullptr)), align_(other.align_) {}
  ByteBlock& operator=(ByteBlock&& other) noexcept {
    if (this != &other) {
      release();
      bytes_ = std::exchange(other.bytes_, nullptr);
      align_ = other.align_;
    }
    return *this;
  }
  ~ByteBlock() { release(); }

  [[nodiscard]] std::byte* get() const noexcept { return bytes_; }
  explicit operator bool() const noexcept { return bytes_ != nullptr; }

 private:
  void release() noexcept {
    if (align_ > __STDCPP_DEFAULT_NEW_ALIGNMENT__) {
      ::operator delete(bytes_, std::align_val_t(align_));
    } else {
      delete[] bytes_;
    }
  }

  std::byte* bytes_ = nullptr;
  std::size_t align_ = __STDCPP_DEFAULT_NEW_ALIGNMENT__;
};

// The allocator of crspline's own std::vectors: std::allocator's work under a
// name in the instruction-set namespace, so that those vectors' member
// functions (weak symbols, as every template's are) carry the file's
// instruction sets in their names too, and a file built for older CPUs never
// gets a copy compiled for newer ones. (std::vector<float> alone would be the
// same symbol in both files.)
template <typename T>
struct Allocator {
  using value_type = T;

  Allocator() noexcept = default;
  template <typename U>
  explicit(false) Allocator(Allocator<U> const& /*other*/) noexcept {}

  [[nodiscard]] T* allocate(std::size_t n) {
    if constexpr (alignof(T) > __STDCPP_DEFAULT_NEW_ALIGNMENT__) {
      return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(alignof(T))));
    } else {
      return static_cast<T*>(::operator new(n * sizeof(T)));
    }
  }
  void deallocate(T* p, [[maybe_unused]] std::size_t n) noexcept {
    if constexpr (alignof(T) > __STDCPP_DEFAULT_NEW_ALIGNMENT__) {
      ::operator delete(p, std::align_val_t(alignof(T)));
    } else {
      ::operator delete(p);
    }
  }

  template <typename U>
  [[nodiscard]] friend constexpr bool operator==(Allocator const& /*a*/,
                                                 Allocator<U> const& /*b*/) noexcept {
    return true;
  }
};

// A growable array of crspline's own (never one a caller sees).
template <typename T>
using Buffer = std::vector<T, Allocator<T>>;

// The size and alignment of a huge page on x86-64 and AArch64 Linux.
inline constexpr std::size_t huge_page = std::size_t(2) << 20;

// Asks Linux to back the pages in [from, to) with transparent huge pages,
// where the system leaves that to the program (the "madvise" setting): one
// page fault for 2 MiB instead of 512. Nothing elsewhere, where it fails, or
// with CRSPLINE_NO_HUGE_PAGES defined. An advice, not a request: memory
// outside a mapping, or a system that says no, changes nothing but the speed.
inline void advise_huge_range([[maybe_unused]] std::uintptr_t from,
                              [[maybe_unused]] std::uintptr_t to) noexcept {
#if defined(__linux__) && !defined(CRSPLINE_NO_HUGE_PAGES) && defined(MADV_HUGEPAGE)
  if (to > from) {
    // NOLINTNEXTLINE(performance-no-int-to-ptr): the address is the block's own
    static_cast<void>(madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE));
  }
#endif
}

// The allocator of buffers that a build fills once and queries then read,
// which grow large with the input (a motion profile's intervals and pieces):
// from 1 MiB on, a block of whole 2 MiB pages, aligned to them and advised
// onto huge pages (where the system leaves that to the program), so that filling it
// costs one page fault per 2 MiB instead of 512. Below, std::allocator's
// work. glibc maps such an aligned block apart and unmaps it when it is
// freed, so that the advice goes with it.
template <typename T>
struct LargeBlockAllocator {
  using value_type = T;
  static constexpr std::size_t large = std::size_t(1) << 20;

  LargeBlockAllocator() noexcept = default;
  template <typename U>
  explicit(false) LargeBlockAllocator(LargeBlockAllocator<U> const& /*other*/) noexcept {}

  [[nodiscard]] T* allocate(std::size_t n) {
    std::size_t const bytes = n * sizeof(T);
    if (bytes < large) {
      return Allocator<T>().allocate(n);
    }
    // Whole huge pages: the last one too.
    std::size_t const whole = (bytes + huge_page - 1) / huge_page * huge_page;
    void* const block = ::operator new(whole, std::align_val_t(huge_page));
    auto const at = reinterpret_cast<std::uintptr_t>(block);
    advise_huge_range(at, at + whole);
    return static_cast<T*>(block);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < large) {
      Allocator<T>().deallocate(p, n);
    } else {
      ::operator delete(p, std::align_val_t(huge_page));
    }
  }

  template <typename U>
  [[nodiscard]] friend constexpr bool operator==(LargeBlockAllocator const& /*a*/,
                                                 LargeBlockAllocator<U> const& /*b*/) noexcept {
    return true;
  }
};

// A growable array of crspline's own that may grow large (see above).
template <typename T>
using LargeBuffer = std::vector<T, LargeBlockAllocator<T>>;

// Blocks this many bytes and more that a build writes and does not read
// back (the segments' coefficients and the points' copy where the segments
// take this much, the lookup's grid where it does) are streamed to
// memory (stream_copy): past the caches, stores that read each line first
// move each line twice (in, then out); below, the block is better left in
// the caches.
inline constexpr std::size_t stream_bytes = std::size_t(4) << 20;

// Copies `bytes` bytes from src to dst, the whole 64-byte lines of dst with
// non-temporal (streaming) stores where the target has them: they go to
// memory without first reading each line into the cache, which halves the
// memory traffic of writing a block larger than the caches, and they leave
// the caches to what is read next. The partial lines at either end are
// copied as usual. Streaming stores are weakly ordered: stream_fence()
// once after the last of them, before anything else may read the block.
inline void stream_copy(void* dst, void const* src, std::size_t bytes) noexcept {
  auto* out = static_cast<unsigned char*>(dst);
  auto const* in = static_cast<unsigned char const*>(src);
#if CRSPLINE_DETAIL_SSE2
  constexpr std::size_t line = 64;
  std::size_t const head =
      detail::smaller(bytes, (line - reinterpret_cast<std::uintptr_t>(out) % line) % line);
  std::memcpy(out, in, head);
  std::size_t i = head;
  for (; i + line <= bytes; i += line) {
    for (std::size_t k = 0; k < line; k += 16) {
      __m128i const v = _mm_loadu_si128(reinterpret_cast<__m128i const*>(in + i + k));
      _mm_stream_si128(reinterpret_cast<__m128i*>(out + i + k), v);
    }
  }
  std::memcpy(out + i, in + i, bytes - i);
#else
  std::memcpy(out, in, bytes);
#endif
}

// Orders the streaming stores before every store that follows.
inline void stream_fence() noexcept {
#if CRSPLINE_DETAIL_SSE2
  _mm_sfence();
#endif
}

// Blocks this many bytes and more are asked to be backed by huge pages
// (advise_huge_pages; advise_huge_block, whose caller checks). Each 4 KiB
// page a program touches first is a page fault, and on a virtual machine a
// fault can cost several microseconds: filling 32 MiB of fresh 4 KiB pages
// took longer than a build of a million points (bench/README.md,
// "Construction").
inline constexpr std::size_t huge_page_bytes = std::size_t(4) << 20;

// The whole 2 MiB pages inside [block, block + bytes), for blocks of any
// alignment and of huge_page_bytes or more.
inline void advise_huge_pages(void* block, std::size_t bytes) noexcept {
  if (bytes < huge_page_bytes) {
    return;
  }
  auto const at = reinterpret_cast<std::uintptr_t>(block);
  advise_huge_range((at + huge_page - 1) / huge_page * huge_page,
                    (at + bytes) / huge_page * huge_page);
}

// A block aligned to huge_page (ByteBlock(bytes, huge_page)): its whole 2
// MiB pages, and the page it ends in where it fills at least half of it. That
// page's rest lies in the allocator's mapping (glibc maps an aligned block
// with the alignment to spare) and is held once the page is, so a huge page
// there holds at most 1 MiB more than the block; a block that fills less of
// it leaves those bytes to small pages (at most 256 faults). A block that
// ends inside a huge page, as a curve of a million vec3 float points ends
// 464 bytes short of 32 MiB, would otherwise fill up to 511 small pages there.
inline void advise_huge_block(std::byte* block, std::size_t bytes) noexcept {
  auto const at = reinterpret_cast<std::uintptr_t>(block);
  std::size_t const tail = bytes % huge_page;
  std::size_t const covered = bytes - tail + (tail >= huge_page / 2 ? huge_page : 0);
  advise_huge_range(at, at + covered);
}

}  // namespace detail
CRSPLINE_NAMESPACE_END
