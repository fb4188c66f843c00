// Validation pass over STL (see scan.h). Binary or ASCII is decided by size, as
// OpenMesh does for files: a file of exactly 84 + 50 n bytes, n read at byte 80,
// is binary even when its header starts with "solid".

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "hatch/core/error.h"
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

Scan scanBinaryStl(const std::string& path, std::string_view bytes, size_t n) {
  Scan scan;
  scan.binary = true;
  scan.faces = n;
  scan.vertices = 3 * n;
  for (size_t t = 0; t < n; ++t) {
    const size_t base = kStlHeader + t * kStlFacet + 12;  // after the normal
    for (size_t c = 0; c < 9; ++c) {
      const float v = readF32(bytes, base + 4 * c);
      if (!std::isfinite(v))
        failInput(path,
                  "triangle " + std::to_string(t) + " has " + (std::isnan(v) ? "a NaN" : "an infinite") + " coordinate",
                  0, static_cast<std::int64_t>(base + 4 * c));
    }
  }
  return scan;
}

// Next line, trimmed, lower-cased tokens; `raw` is the line as written.
bool nextStlLine(LineReader& reader, std::vector<std::string_view>& tokens, bool skipEmpty) {
  std::string_view line;
  while (reader.next(line)) {
    tokens = splitTokens(line);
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
void scanFacet(const std::string& path, LineReader& reader, size_t facet) {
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
  bool inSolid = false;
  while (nextStlLine(reader, t, true)) {
    const long ln = reader.lineNumber();
    if (!inSolid) {
      if (!isKeyword(t, 0, "solid")) failInput(path, "expected 'solid'", ln);
      inSolid = true;
    } else if (isKeyword(t, 0, "endsolid")) {
      inSolid = false;
    } else if (isKeyword(t, 0, "facet") && isKeyword(t, 1, "normal") && t.size() == 5) {
      scanFacet(path, reader, scan.faces++);
    } else {
      failInput(path, "expected 'facet normal nx ny nz' or 'endsolid'", ln);
    }
    // OpenMesh takes any line containing "outer" for the start of a facet.
    for (std::string_view w : t)
      if (w.find("outer") != std::string_view::npos || w.find("OUTER") != std::string_view::npos)
        failInput(path, "'outer' outside a facet's 'outer loop' line (OpenMesh's reader would misread it)", ln);
  }
  scan.vertices = 3 * scan.faces;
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
