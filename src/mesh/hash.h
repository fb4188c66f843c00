#pragma once
// Private to src/mesh: the hash of the open-addressing tables (STL corners, duplicate
// triangles, weld cells). Three words mixed by odd 64-bit constants, high bits folded
// down, so that a power-of-two mask of it spreads grid and index keys evenly.

#include <cstdint>

namespace hatch::detail {

inline std::uint64_t hash3(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  const std::uint64_t h = a * 0x9E3779B97F4A7C15ull ^ b * 0xC2B2AE3D27D4EB4Full ^ c * 0x165667B19E3779F9ull;
  return h ^ (h >> 32);
}

// The smallest power of two, at least 64, holding `count` keys at most half full.
inline std::uint64_t tableSize(std::uint64_t count) {
  std::uint64_t size = 64;
  while (size < 2 * count) size *= 2;
  return size;
}

}  // namespace hatch::detail
