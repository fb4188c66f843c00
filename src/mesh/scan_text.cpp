// Validation pass over the text formats OBJ and OFF (see scan.h), and the
// helpers the scanners share.

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <charconv>
#include <cmath>

#include <fast_float/fast_float.h>
#include <omp.h>

#include "hatch/core/error.h"
#include "scan.h"

namespace hatch::detail {

void failInput(const std::string& path, const std::string& cause, long line, std::int64_t offset) {
  throw Error(Error::Kind::Input, path, cause, line, offset);
}

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end + 1;
  ++line_;
  return true;
}

namespace {
// What separates tokens, in splitTokens and in the OBJ plain-line path alike.
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

void splitTokens(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
}

std::vector<std::string_view> splitTokens(std::string_view line) {
  std::vector<std::string_view> out;
  splitTokens(line, out);
  return out;
}

bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  // fast_float: correctly rounded like from_chars, several times faster; out of range
  // gives +-inf (reported as non-finite by checkCoordinate) or zero.
  auto [ptr, ec] = fast_float::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

bool parseInt(std::string_view token, long long& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

void checkCoordinate(const std::string& path, double value, std::string_view token, size_t vertex,
                     long line, std::int64_t offset) {
  if (std::isfinite(value) && std::abs(value) <= FLT_MAX) return;
  std::string what = std::isnan(value) ? "a NaN" : std::isinf(value) ? "an infinite" : "an out-of-float-range";
  failInput(path, "vertex " + std::to_string(vertex) + " has " + what + " coordinate (" + std::string(token) + ")",
            line, offset);
}

// Blocks are tested without an early exit (a loop the compiler vectorises), then the
// flagged block byte by byte.
size_t firstBinaryByte(std::string_view bytes) {
  constexpr size_t kBlock = 4096;
  auto binary = [](unsigned char c) { return c < '\t' || (c > '\r' && c < 0x20); };  // \t \n \v \f \r: 9-13
  for (size_t begin = 0; begin < bytes.size(); begin += kBlock) {
    const size_t end = std::min(bytes.size(), begin + kBlock);
    unsigned any = 0;
    for (size_t i = begin; i < end; ++i) any |= binary(static_cast<unsigned char>(bytes[i]));
    if (any)
      for (size_t i = begin; i < end; ++i)
        if (binary(static_cast<unsigned char>(bytes[i]))) return i;
  }
  return std::string_view::npos;
}

void requireText(const std::string& path, std::string_view bytes, const char* format) {
  const size_t i = firstBinaryByte(bytes);
  if (i != std::string_view::npos)
    failInput(path, std::string("not a text ") + format + " file (binary data)", 0, static_cast<std::int64_t>(i));
}

namespace {

std::string quoted(std::string_view token) {
  std::string t(token.substr(0, 40));
  return "'" + t + (token.size() > 40 ? "...'" : "'");
}

std::string_view stripComment(std::string_view line) {
  size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

// The text after the keyword tokens[0] (names may hold spaces), trimmed; "" if none.
std::string_view restOfLine(std::string_view line, const std::vector<std::string_view>& tokens) {
  if (tokens.size() < 2) return {};
  const std::string_view& last = tokens.back();
  const size_t begin = static_cast<size_t>(tokens[1].data() - line.data());
  const size_t end = static_cast<size_t>(last.data() + last.size() - line.data());
  return line.substr(begin, end - begin);
}

// Parses coordinates tokens[first .. first+3) of vertex `vertex` and checks any
// extra tokens (w, colours) are numbers. Returns the position.
Vec3 parseVertex(const std::string& path, const std::vector<std::string_view>& tokens, size_t first,
                 size_t vertex, long line) {
  if (tokens.size() < first + 3)
    failInput(path, "vertex " + std::to_string(vertex) + ": expected 3 coordinates, found " +
                        std::to_string(tokens.size() - first), line);
  Vec3 p;
  for (size_t k = first; k < tokens.size(); ++k) {
    double value;
    if (!parseDouble(tokens[k], value))
      failInput(path, "vertex " + std::to_string(vertex) + ": " + quoted(tokens[k]) + " is not a number", line);
    if (k < first + 3) {
      checkCoordinate(path, value, tokens[k], vertex, line);
      p[static_cast<int>(k - first)] = value;
    }
  }
  return p;
}

void indexOutOfRange(const std::string& path, size_t face, long long index, size_t vertices, long line) {
  failInput(path, "face " + std::to_string(face) + ": vertex index " + std::to_string(index) +
                      " out of range (" + std::to_string(vertices) + " vertices)", line);
}

// One OBJ face corner "v", "v/t", "v//n" or "v/t/n": returns the vertex index as written.
long long objCornerIndex(const std::string& path, std::string_view token, size_t face, long line) {
  std::string_view parts[3];
  size_t count = 0, start = 0;
  for (size_t i = 0; i <= token.size(); ++i) {
    if (i == token.size() || token[i] == '/') {
      if (count >= 3) count = 4;  // too many parts
      else parts[count++] = token.substr(start, i - start);
      start = i + 1;
    }
  }
  long long index = 0, other = 0;
  bool ok = count <= 3 && parseInt(parts[0], index);
  for (size_t k = 1; ok && k < count; ++k) ok = parts[k].empty() || parseInt(parts[k], other);
  if (!ok) failInput(path, "face " + std::to_string(face) + ": " + quoted(token) + " is not a vertex reference", line);
  if (index == 0) failInput(path, "face " + std::to_string(face) + ": vertex index 0 (OBJ indices start at 1)", line);
  return index;
}

}  // namespace

namespace {

// The OBJ records of `bytes` (whole lines) appended to `scan`, indices 0-based; a
// negative (relative) index sets `relative`; a positive index beyond the vertices read
// so far is kept in `forward` to be checked at the end.
struct PendingIndex {
  long long index;
  size_t face;
  long line;
};

// The two lines that make up nearly every OBJ file, "v x y z" and "f i j k ..." with
// plain positive indices (optionally "i/t", "i//n", "i/t/n"), read in place without
// splitting into tokens. Anything else (a comment, a sign, a w coordinate, a relative
// or malformed index, a value out of float range) returns false with `scan` unchanged,
// and the line takes the general path, which reads it the same way or reports it.
bool isDigit(char c) { return c >= '0' && c <= '9'; }

const char* skipBlanks(const char* s, const char* end) {
  while (s < end && isBlank(*s)) ++s;
  return s;
}

bool plainVertex(std::string_view line, Scan& scan) {
  const char *s = line.data() + 1, *end = line.data() + line.size();
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    s = skipBlanks(s, end);
    double value;
    const auto [ptr, ec] = fast_float::from_chars(s, end, value);
    if (ec != std::errc() || ptr == s || (ptr < end && !isBlank(*ptr))) return false;
    if (!(std::isfinite(value) && std::abs(value) <= FLT_MAX)) return false;
    p[k] = value;
    s = ptr;
  }
  if (skipBlanks(s, end) != end) return false;
  scan.positions.push_back(p);
  ++scan.vertices;
  return true;
}

// One corner at s: the vertex index, then up to two "/" parts of digits or none.
const char* plainCorner(const char* s, const char* end, long long& index) {
  if (s == end || !isDigit(*s)) return nullptr;
  const auto [ptr, ec] = std::from_chars(s, end, index);
  if (ec != std::errc() || index == 0) return nullptr;
  s = ptr;
  for (int part = 1; s < end && *s == '/'; ++part) {
    if (part > 2) return nullptr;
    ++s;
    long long other;
    if (s < end && isDigit(*s)) {
      const auto [next, err] = std::from_chars(s, end, other);
      if (err != std::errc()) return nullptr;
      s = next;
    }
  }
  return s == end || isBlank(*s) ? s : nullptr;
}

bool plainFace(std::string_view line, Scan& scan, std::vector<PendingIndex>& forward, long ln) {
  const char *s = line.data() + 1, *end = line.data() + line.size();
  const size_t first = scan.corners.size(), pending = forward.size();
  const long long n = static_cast<long long>(scan.vertices);
  for (s = skipBlanks(s, end); s < end; s = skipBlanks(s, end)) {
    long long index;
    s = plainCorner(s, end, index);
    if (!s) {
      scan.corners.resize(first);
      forward.resize(pending);
      return false;
    }
    if (index > n) forward.push_back({index, scan.faces, ln});
    scan.corners.push_back(static_cast<int>(std::min<long long>(index - 1, INT32_MAX)));
  }
  if (scan.corners.size() == first) return false;
  scan.faceStart.push_back(first);
  ++scan.faces;
  return true;
}

bool plainLine(std::string_view line, Scan& scan, std::vector<PendingIndex>& forward, long ln) {
  if (line.size() < 2 || !isBlank(line[1])) return false;
  if (line[0] == 'v') return plainVertex(line, scan);
  if (line[0] == 'f') return plainFace(line, scan, forward, ln);
  return false;
}

void scanObjLines(const std::string& path, std::string_view bytes, Scan& scan, std::vector<PendingIndex>& forward,
                  bool& relative) {
  LineReader reader(bytes);
  std::string_view line;
  std::vector<std::string_view> tokens;
  while (reader.next(line)) {
    if (plainLine(line, scan, forward, reader.lineNumber())) continue;
    splitTokens(stripComment(line), tokens);
    if (tokens.empty()) continue;
    const long ln = reader.lineNumber();
    if (tokens[0] == "v") {
      scan.positions.push_back(parseVertex(path, tokens, 1, scan.vertices, ln));
      ++scan.vertices;
    } else if (tokens[0] == "f") {
      if (tokens.size() < 2) failInput(path, "face " + std::to_string(scan.faces) + " has no vertex indices", ln);
      scan.beginFace();
      for (size_t k = 1; k < tokens.size(); ++k) {
        long long index = objCornerIndex(path, tokens[k], scan.faces, ln);
        const long long n = static_cast<long long>(scan.vertices);
        if (index < 0 && -index > n) indexOutOfRange(path, scan.faces, index, scan.vertices, ln);
        if (index > n) forward.push_back({index, scan.faces, ln});
        relative = relative || index < 0;
        // 0-based; a forward index is checked below, before it is used.
        scan.corners.push_back(static_cast<int>(index < 0 ? n + index : std::min<long long>(index - 1, INT32_MAX)));
      }
      ++scan.faces;
    } else if (tokens[0] == "usemtl" || tokens[0] == "g" || tokens[0] == "o") {
      auto& runs = tokens[0] == "usemtl" ? scan.materialRuns : tokens[0] == "g" ? scan.groupRuns : scan.objectRuns;
      runs.push_back({scan.faces, std::string(restOfLine(stripComment(line), tokens))});
    } else if (tokens[0] == "mtllib") {
      scan.materialLibraries.emplace_back(restOfLine(stripComment(line), tokens));
    }
  }
}

Scan scanObjSequential(const std::string& path, std::string_view bytes) {
  requireText(path, bytes, "OBJ");
  Scan scan;
  scan.positions.reserve(bytes.size() / 80);  // about 30 bytes a vertex, two faces of 25 a vertex
  scan.corners.reserve(bytes.size() / 8);
  scan.faceStart.reserve(bytes.size() / 25);
  std::vector<PendingIndex> forward;
  bool relative = false;
  scanObjLines(path, bytes, scan, forward, relative);
  scan.endFaces();
  for (const PendingIndex& p : forward)
    if (p.index > static_cast<long long>(scan.vertices)) indexOutOfRange(path, p.face, p.index, scan.vertices, p.line);
  return scan;
}

// Pieces of `bytes` ending at line ends, about equal.
std::vector<std::string_view> linePieces(std::string_view bytes, int count) {
  std::vector<std::string_view> pieces;
  size_t begin = 0;
  for (int k = 1; k <= count && begin < bytes.size(); ++k) {
    size_t end = k == count ? bytes.size() : std::max(begin, bytes.size() / count * k);
    end = end >= bytes.size() ? bytes.size() : bytes.find('\n', end);
    end = end == std::string_view::npos ? bytes.size() : end + 1;
    pieces.push_back(bytes.substr(begin, end - begin));
    begin = end;
  }
  return pieces;
}


}  // namespace

// Large files are scanned in pieces of whole lines, one per thread, and joined in file
// order: the same Scan as one pass. Relative indices, forward references past the end
// and every error are left to the single pass, which reports them with the file's own
// line, vertex and face numbers.
Scan scanObj(const std::string& path, std::string_view bytes) {
  const int threads = omp_get_max_threads();
  if (threads < 2 || bytes.size() < (size_t(1) << 20)) return scanObjSequential(path, bytes);
  const std::vector<std::string_view> pieces = linePieces(bytes, threads);
  const int np = static_cast<int>(pieces.size());
  std::vector<Scan> part(np);
  std::vector<char> fallBack(np, 0);
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < np; ++k) {
    std::vector<PendingIndex> forward;
    bool relative = false, failed = firstBinaryByte(pieces[k]) != std::string_view::npos;
    try {
      if (!failed) scanObjLines(path, pieces[k], part[k], forward, relative);
    } catch (const Error&) {
      failed = true;
    }
    fallBack[k] = relative || failed;
  }
  if (std::find(fallBack.begin(), fallBack.end(), 1) != fallBack.end()) return scanObjSequential(path, bytes);
  Scan scan;
  for (const Scan& p : part) {
    auto joinRuns = [&](std::vector<Scan::NamedRun>& runs, const std::vector<Scan::NamedRun>& pieceRuns) {
      for (const Scan::NamedRun& run : pieceRuns) runs.push_back({scan.faces + run.firstFace, run.name});
    };
    joinRuns(scan.materialRuns, p.materialRuns);
    joinRuns(scan.groupRuns, p.groupRuns);
    joinRuns(scan.objectRuns, p.objectRuns);
    scan.materialLibraries.insert(scan.materialLibraries.end(), p.materialLibraries.begin(),
                                  p.materialLibraries.end());
    scan.positions.insert(scan.positions.end(), p.positions.begin(), p.positions.end());
    for (size_t start : p.faceStart) scan.faceStart.push_back(scan.corners.size() + start);
    scan.corners.insert(scan.corners.end(), p.corners.begin(), p.corners.end());
    scan.vertices += p.vertices;
    scan.faces += p.faces;
  }
  scan.endFaces();
  const long long total = static_cast<long long>(scan.vertices);
  if (std::any_of(scan.corners.begin(), scan.corners.end(), [&](int c) { return c >= total; }))
    return scanObjSequential(path, bytes);
  return scan;
}

// ---- OFF ----
// Comments after the header or between records, counts on the "OFF" line and
// colours after a face are accepted.

namespace {

// Next non-empty line without comments; false at the end.
bool nextOffLine(LineReader& reader, std::vector<std::string_view>& tokens) {
  std::string_view line;
  while (reader.next(line)) {
    splitTokens(stripComment(line), tokens);
    if (!tokens.empty()) return true;
  }
  return false;
}

// Accepts [ST][C][N]OFF; rejects the 4D / nD and binary variants.
void checkOffKeyword(const std::string& path, const std::vector<std::string_view>& header) {
  std::string_view k = header[0];
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") failInput(path, "not an OFF file (no 'OFF' header)", 1);
  std::string_view prefix = k.substr(0, k.size() - 3);
  if (prefix.starts_with("ST")) prefix.remove_prefix(2);
  if (prefix.starts_with("C")) prefix.remove_prefix(1);
  if (prefix.starts_with("N")) prefix.remove_prefix(1);
  if (!prefix.empty()) failInput(path, "unsupported OFF variant " + quoted(k) + " (only [ST][C][N]OFF)", 1);
  if (header.size() > 1 && header[1] == "BINARY") failInput(path, "binary OFF is not supported", 1);
}

}  // namespace

Scan scanOff(const std::string& path, std::string_view bytes) {
  requireText(path, bytes, "OFF");
  Scan scan;
  LineReader reader(bytes);
  std::vector<std::string_view> tokens;
  if (!nextOffLine(reader, tokens)) failInput(path, "empty file");
  checkOffKeyword(path, tokens);
  // Counts: on the OFF line or the next line.
  if (tokens.size() == 1 && !nextOffLine(reader, tokens))
    failInput(path, "missing vertex/face counts", reader.lineNumber() + 1);
  size_t first = tokens[0].ends_with("OFF") ? 1 : 0;
  long long nv = -1, nf = -1, ne = 0;
  if (tokens.size() < first + 2 || !parseInt(tokens[first], nv) || !parseInt(tokens[first + 1], nf) ||
      (tokens.size() > first + 2 && !parseInt(tokens[first + 2], ne)) || nv < 0 || nf < 0)
    failInput(path, "expected the counts 'vertices faces edges'", reader.lineNumber());
  // Every record takes at least two bytes: a larger claim is refused before anything is read.
  if (static_cast<unsigned long long>(nv) + static_cast<unsigned long long>(nf) > bytes.size() / 2)
    failInput(path, "the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                        " faces, more elements than the file holds", reader.lineNumber());
  scan.positions.reserve(static_cast<size_t>(std::min<long long>(nv, static_cast<long long>(bytes.size()))));
  // Vertices.
  for (long long v = 0; v < nv; ++v) {
    if (!nextOffLine(reader, tokens))
      failInput(path, "the header declares " + std::to_string(nv) + " vertices, the file ends after " +
                          std::to_string(v), reader.lineNumber() + 1);
    scan.positions.push_back(parseVertex(path, tokens, 0, static_cast<size_t>(v), reader.lineNumber()));
  }
  scan.vertices = static_cast<size_t>(nv);
  // Faces: "k i0 .. ik-1 [colour]".
  for (long long f = 0; f < nf; ++f) {
    const std::string fs = std::to_string(f);
    if (!nextOffLine(reader, tokens))
      failInput(path, "the header declares " + std::to_string(nf) + " faces, the file ends after " + std::to_string(f),
                reader.lineNumber() + 1);
    long long k = 0;
    if (!parseInt(tokens[0], k) || k < 1)
      failInput(path, "face " + fs + ": " + quoted(tokens[0]) + " is not a vertex count", reader.lineNumber());
    if (static_cast<long long>(tokens.size()) - 1 < k)
      failInput(path, "face " + fs + " declares " + std::to_string(k) + " vertices but lists " +
                          std::to_string(tokens.size() - 1), reader.lineNumber());
    scan.beginFace();
    for (long long c = 1; c <= k; ++c) {
      long long index;
      if (!parseInt(tokens[c], index))
        failInput(path, "face " + fs + ": " + quoted(tokens[c]) + " is not a vertex index", reader.lineNumber());
      if (index < 0 || index >= nv)
        indexOutOfRange(path, static_cast<size_t>(f), index, scan.vertices, reader.lineNumber());
      scan.corners.push_back(static_cast<int>(index));
    }
  }
  scan.endFaces();
  scan.faces = static_cast<size_t>(nf);
  // More records than the header declares: the counts are wrong (a vertex line
  // too many would otherwise have been read as a face).
  if (nextOffLine(reader, tokens))
    failInput(
        path,
        "more records than the header declares (" + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)",
        reader.lineNumber());
  return scan;
}

}  // namespace hatch::detail
