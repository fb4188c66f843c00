#pragma once
// Morton (Z-order) keys of integer 3D cell coordinates, shared by the seeding's
// point grid and the solver's query order (nanoflann is ~5x slower in random order,
// DEPENDENCIES.md).

#include <cstdint>

namespace hatch {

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

}  // namespace hatch
