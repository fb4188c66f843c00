#pragma once
// FNV-1a, 64 bits (Fowler, Noll, Vo): a content hash for provenance, not for security.

#include <cstdint>
#include <string>
#include <string_view>

namespace hatch {

inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// 16 lower-case hex digits, most significant first.
inline std::string hex64(std::uint64_t v) {
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<size_t>(i)] = "0123456789abcdef"[v & 15];
  return s;
}

}  // namespace hatch
