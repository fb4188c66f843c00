#pragma once
// Space-filling-curve keys of integer 3D cell coordinates: Morton (Z-order) for the
// seeding's point grid, Hilbert for the solver's particle order (nanoflann is ~5x slower
// in random order, DEPENDENCIES.md; the pair loops take particles by blocks of
// consecutive ones).

#include <cstdint>

namespace hatch::detail {

// Interleaves the low 21 bits of x with two zero bits between each.
inline std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffffULL;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The Z-order key of cell (ix, iy, iz); only the low 21 bits of each coordinate count.
inline std::uint64_t mortonKey(std::uint64_t ix, std::uint64_t iy, std::uint64_t iz) {
  return spreadBits(ix) | spreadBits(iy) << 1 | spreadBits(iz) << 2;
}

// The Hilbert-curve key of cell (ix, iy, iz) (21 bits each): consecutive keys are always
// neighbouring cells, unlike Morton's jumps, so runs of consecutive points are more compact.
// Skilling 2004, "Programming the Hilbert curve" (AxesToTranspose), then the transposed
// bits interleaved, ix's the most significant of each triple.
inline std::uint64_t hilbertKey(std::uint64_t ix, std::uint64_t iy, std::uint64_t iz) {
  std::uint64_t x[3] = {ix & 0x1fffffULL, iy & 0x1fffffULL, iz & 0x1fffffULL};
  constexpr std::uint64_t kTop = 1ULL << 20;
  for (std::uint64_t q = kTop; q > 1; q >>= 1) {  // inverse undo, without branches
    const std::uint64_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t set = 0 - ((x[i] & q) != 0);  // all ones where bit q of x[i] is set
      const std::uint64_t t = (x[0] ^ x[i]) & p & ~set;  // set: invert x[0]'s low bits; else exchange them with x[i]'s
      x[0] ^= (p & set) | t;
      x[i] ^= t;
    }
  }
  for (int i = 1; i < 3; ++i) x[i] ^= x[i - 1];  // Gray encode
  std::uint64_t t = 0;
  for (std::uint64_t q = kTop; q > 1; q >>= 1)
    if (x[2] & q) t ^= q - 1;
  for (std::uint64_t& c : x) c ^= t;
  return spreadBits(x[2]) | spreadBits(x[1]) << 1 | spreadBits(x[0]) << 2;
}

}  // namespace hatch::detail
