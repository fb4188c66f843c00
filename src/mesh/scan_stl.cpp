// STL scanner (see scan.h). Binary or ASCII is decided by size: a file of exactly
// 84 + 50 n bytes, n read at byte 80, is binary even when its header starts with
// "solid". Corners at exactly equal float positions (+0 and -0 alike) share one
// vertex, numbered in order of first appearance.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>

#include <fast_float/fast_float.h>

#include "hatch/core/error.h"
#include "hash.h"
#include "scan.h"

namespace hatch::detail {
namespace {

constexpr size_t kStlHeader = 84, kStlFacet = 50;

bool startsWithNoCase(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

bool looksAscii(std::string_view bytes) {
  size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (!startsWithNoCase(bytes.substr(i), "solid")) return false;
  return bytes.substr(0, 512).find('\0') == std::string_view::npos;
}

std::uint32_t readU32(std::string_view bytes, size_t pos) {
  unsigned char b[4];
  std::memcpy(b, bytes.data() + pos, 4);
  return b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float readF32(std::string_view bytes, size_t pos) {
  std::uint32_t u = readU32(bytes, pos);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// Shares exactly equal corners: an open-addressing table of vertex numbers keyed by
// the three floats' bits (-0 taken as +0).
class CornerWeld {
 public:
  explicit CornerWeld(size_t corners) : table_(tableSize(corners), -1) { keys_.reserve(corners / 4); }
  int add(const float xyz[3]) {
    Key k;
    for (int a = 0; a < 3; ++a) {
      const float v = xyz[a] == 0.0f ? 0.0f : xyz[a];
      std::uint32_t bits;
      std::memcpy(&bits, &v, 4);
      k[a] = bits;
    }
    for (size_t slot = hash3(k[0], k[1], k[2]) & (table_.size() - 1);; slot = (slot + 1) & (table_.size() - 1)) {
      int& v = table_[slot];
      if (v < 0) {
        v = static_cast<int>(keys_.size());
        keys_.push_back(k);
        return v;
      }
      if (keys_[v] == k) return v;
    }
  }
  std::vector<Vec3> positions() const {
    std::vector<Vec3> out(keys_.size());
    for (size_t i = 0; i < keys_.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        float f;
        const std::uint32_t bits = static_cast<std::uint32_t>(keys_[i][a]);
        std::memcpy(&f, &bits, 4);
        out[i][a] = f;
      }
    return out;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;  // zero-extended float bits
  std::vector<int> table_;
  std::vector<Key> keys_;
};

// Every facet a triangle of three welded corners.
void weldFacets(Scan& scan, const std::vector<float>& corners) {
  CornerWeld weld(corners.size() / 3);
  scan.corners.resize(corners.size() / 3);
  scan.faceStart.resize(scan.faces + 1);
  for (size_t c = 0; c < scan.corners.size(); ++c) scan.corners[c] = weld.add(&corners[3 * c]);
  for (size_t f = 0; f <= scan.faces; ++f) scan.faceStart[f] = 3 * f;
  scan.positions = weld.positions();
  scan.vertices = scan.positions.size();
}

Scan scanBinaryStl(const std::string& path, std::string_view bytes, size_t n) {
  Scan scan;
  scan.faces = n;
  std::vector<float> corners(9 * n);
  for (size_t t = 0; t < n; ++t) {
    const size_t base = kStlHeader + t * kStlFacet + 12;  // after the normal
    for (size_t c = 0; c < 9; ++c) {
      const float v = readF32(bytes, base + 4 * c);
      if (!std::isfinite(v))
        failInput(path,
                  "triangle " + std::to_string(t) + " has " + (std::isnan(v) ? "a NaN" : "an infinite") + " coordinate",
                  0, static_cast<std::int64_t>(base + 4 * c));
      corners[9 * t + c] = v;
    }
  }
  weldFacets(scan, corners);
  return scan;
}

// Next line, trimmed, lower-cased tokens; `raw` is the line as written.
bool nextStlLine(LineReader& reader, std::vector<std::string_view>& tokens, bool skipEmpty) {
  std::string_view line;
  while (reader.next(line)) {
    splitTokens(line, tokens);
    if (!tokens.empty() || !skipEmpty) return true;
  }
  return false;
}

bool isKeyword(const std::vector<std::string_view>& t, size_t i, std::string_view word) {
  return t.size() > i && t[i].size() == word.size() && startsWithNoCase(t[i], word);
}

// The next line into `t`; at the end of the file, throws `cause` naming the line after the last.
void requireLine(const std::string& path, LineReader& reader, std::vector<std::string_view>& t, bool skipEmpty,
                 const std::string& cause) {
  if (!nextStlLine(reader, t, skipEmpty)) failInput(path, cause, reader.lineNumber() + 1);
}

// One facet after its "facet normal" line. OpenMesh reads the three lines right
// after "outer loop" as the vertices, so they must follow it directly.
void scanFacet(const std::string& path, LineReader& reader, size_t facet, std::vector<float>& corners) {
  std::vector<std::string_view> t;
  const std::string name = "facet " + std::to_string(facet);
  // OpenMesh matches "outer" or "OUTER" only.
  const std::string loop = name + ": expected 'outer loop'", vertex = name + ": expected 'vertex x y z'";
  requireLine(path, reader, t, true, loop);
  if ((t[0] != "outer" && t[0] != "OUTER") || !isKeyword(t, 1, "loop")) failInput(path, loop, reader.lineNumber());
  for (size_t c = 0; c < 3; ++c) {
    requireLine(path, reader, t, false, vertex);
    if (!isKeyword(t, 0, "vertex") || t.size() != 4) failInput(path, vertex, reader.lineNumber());
    for (size_t k = 1; k < 4; ++k) {
      double value;
      if (!parseDouble(t[k], value))
        failInput(path, name + ": '" + std::string(t[k]) + "' is not a number", reader.lineNumber());
      checkCoordinate(path, value, t[k], 3 * facet + c, reader.lineNumber());
      // The float nearest the written number (not the double's rounding, which can differ).
      std::string_view w = t[k].starts_with('+') ? t[k].substr(1) : t[k];
      float f = 0.0f;
      fast_float::from_chars(w.data(), w.data() + w.size(), f);
      corners.push_back(f);
    }
  }
  for (const char* end : {"endloop", "endfacet"}) {
    const std::string cause = name + ": expected '" + end + "'";
    requireLine(path, reader, t, true, cause);
    if (!isKeyword(t, 0, end)) failInput(path, cause, reader.lineNumber());
  }
}

Scan scanAsciiStl(const std::string& path, std::string_view bytes) {
  requireText(path, bytes, "STL");
  Scan scan;
  LineReader reader(bytes);
  std::vector<std::string_view> t;
  std::vector<float> corners;
  bool inSolid = false;
  while (nextStlLine(reader, t, true)) {
    const long ln = reader.lineNumber();
    if (!inSolid) {
      if (!isKeyword(t, 0, "solid")) failInput(path, "expected 'solid'", ln);
      inSolid = true;
    } else if (isKeyword(t, 0, "endsolid")) {
      inSolid = false;
    } else if (isKeyword(t, 0, "facet") && isKeyword(t, 1, "normal") && t.size() == 5) {
      scanFacet(path, reader, scan.faces++, corners);
    } else {
      failInput(path, "expected 'facet normal nx ny nz' or 'endsolid'", ln);
    }
    // OpenMesh takes any line containing "outer" for the start of a facet.
    for (std::string_view w : t)
      if (w.find("outer") != std::string_view::npos || w.find("OUTER") != std::string_view::npos)
        failInput(path, "'outer' outside a facet's 'outer loop' line (OpenMesh's reader would misread it)", ln);
  }
  weldFacets(scan, corners);
  return scan;
}

}  // namespace

Scan scanStl(const std::string& path, std::string_view bytes) {
  if (bytes.empty()) failInput(path, "empty file");
  if (bytes.size() >= kStlHeader) {
    const size_t n = readU32(bytes, 80);
    if (bytes.size() == kStlHeader + n * kStlFacet) return scanBinaryStl(path, bytes, n);
    if (!looksAscii(bytes))
      failInput(path, "truncated binary STL: the header declares " + std::to_string(n) + " triangles (" +
                          std::to_string(kStlHeader + n * kStlFacet) + " bytes), the file has " +
                          std::to_string(bytes.size()) + " bytes", 0,
                static_cast<std::int64_t>(std::min(bytes.size(), kStlHeader + n * kStlFacet)));
  } else if (!looksAscii(bytes)) {
    failInput(path, "truncated binary STL: " + std::to_string(bytes.size()) + " bytes, less than the 84-byte header",
              0, static_cast<std::int64_t>(bytes.size()));
  }
  return scanAsciiStl(path, bytes);
}

}  // namespace hatch::detail
