#pragma once
// Internal to the library (seeding, SPH solver, surface tracker): an allocator for large
// arrays (megabytes at 20k particles, hundreds of MB at a million). On Linux, blocks of
// 512 KB and more are 2 MB aligned, rounded up to whole 2 MB, and marked MADV_HUGEPAGE:
// touching fresh 4 KB pages costs about 6 ns per byte in page faults (1.5 s per 256 MB,
// ~12 us a fault, measured), transparent huge pages 0.06 s. Contents and results are
// unaffected.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace hatch::detail {

// Blocks of 512 KB and more (where one huge-page fault is cheaper than the 4 KB ones)
// start a "colour" of 64 to 4032 bytes past a 2 MB boundary, a
// different one for each block (its start is kept just before it): arrays read side by
// side at the same index then fall in different cache sets, not all in one.
inline constexpr std::size_t kBigBlock = std::size_t(512) << 10;
inline void* bigAllocate(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t(2) << 20, kLine = 64, kColours = 63;
  if (bytes < kBigBlock) return std::malloc(bytes ? bytes : 1);
  static std::atomic<unsigned> next{0};
  const std::size_t colour = kLine * (1 + next.fetch_add(1, std::memory_order_relaxed) * 29 % kColours);
  const std::size_t rounded = (bytes + colour + kHuge - 1) / kHuge * kHuge;
  char* base = static_cast<char*>(std::aligned_alloc(kHuge, rounded));
  if (!base) return nullptr;
#ifdef __linux__
  madvise(base, rounded, MADV_HUGEPAGE);  // advice only: failure changes nothing
#endif
  char* p = base + colour;
  std::memcpy(p - sizeof(char*), &base, sizeof(char*));
  return p;
}
inline void bigFree(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kBigBlock) return std::free(p);
  char* base;
  std::memcpy(&base, static_cast<char*>(p) - sizeof(char*), sizeof(char*));
  std::free(base);
}

template <class T>
struct BigAllocator {
  using value_type = T;
  BigAllocator() = default;
  template <class U>
  BigAllocator(const BigAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    void* p = bigAllocate(n * sizeof(T));
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept { bigFree(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const BigAllocator<U>&) const noexcept { return true; }
};

template <class T>
using BigVector = std::vector<T, BigAllocator<T>>;

}  // namespace hatch::detail
