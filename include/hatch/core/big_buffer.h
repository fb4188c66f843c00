#pragma once
// Internal to the library (seeding, SPH solver, surface tracker): an allocator for large
// arrays (megabytes at 20k particles, hundreds of MB at a million). On Linux, blocks of
// 2 MB and more are 2 MB aligned, rounded up to whole 2 MB, and marked MADV_HUGEPAGE:
// touching fresh 4 KB pages cost about 6 ns per byte on the benchmark VM (1.5 s per
// 256 MB, page faults; ~12 us a fault), transparent huge pages 0.06 s. Contents and
// results are unaffected.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace hatch::detail {

// Loops over fewer items run on one thread: on a busy 2-core machine every parallel
// region's barrier can cost a scheduler slice (ms), more than small loops take.
inline constexpr long kMinParallel = 32768;

template <class T>
struct BigAllocator {
  using value_type = T;
  BigAllocator() = default;
  template <class U>
  BigAllocator(const BigAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    void* p = nullptr;
    if (bytes >= kHuge) {
      p = std::aligned_alloc(kHuge, (bytes + kHuge - 1) / kHuge * kHuge);
#ifdef __linux__
      if (p) madvise(p, (bytes + kHuge - 1) / kHuge * kHuge, MADV_HUGEPAGE);
#endif
    } else {
      p = std::malloc(bytes ? bytes : 1);
    }
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  template <class U>
  bool operator==(const BigAllocator<U>&) const noexcept { return true; }
};

template <class T>
using BigVector = std::vector<T, BigAllocator<T>>;

}  // namespace hatch::detail
