// Validation pass over PLY, ASCII and binary (see scan.h): the header is parsed
// here, then every record is walked so that a bad number, an index out of range
// or a truncated binary body is reported with its line or byte offset.

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "hatch/core/error.h"
#include "scan.h"

namespace hatch::detail {
namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLE, BinaryBE };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t bodyOffset = 0;  // first byte after "end_header\n"
  long bodyLine = 0;      // line number of end_header
  int vertexElement = -1, faceElement = -1;
  int xyz[3] = {-1, -1, -1};  // property indices of x, y, z in the vertex element
  int indices = -1;           // property index of vertex_indices in the face element
  int rgb[3] = {-1, -1, -1};  // property indices of the face colour (red, green, blue); -1: none
  // Which colour channel face property q holds (0, 1, 2), or -1.
  int channel(size_t q) const {
    for (int c = 0; c < 3; ++c)
      if (rgb[c] == static_cast<int>(q)) return c;
    return -1;
  }
};

// A colour channel as a byte: integer types hold 0..255, floating-point ones 0..1.
unsigned char colorByte(double value, PlyType type) {
  const double v = type == PlyType::Float32 || type == PlyType::Float64 ? 255.0 * value : value;
  return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 255.0)));
}

bool parsePlyType(std::string_view name, PlyType& type) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, t] : names)
    if (name == n) { type = t; return true; }
  return false;
}

size_t typeSize(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

bool isFloat(PlyType t) { return t == PlyType::Float32 || t == PlyType::Float64; }

// One "element" / "property" header line into `h`.
void parseHeaderLine(const std::string& path, const std::vector<std::string_view>& t, long ln, PlyHeader& h) {
  if (t[0] == "element") {
    PlyElement e;
    long long count = -1;
    if (t.size() != 3 || !parseInt(t[2], count) || count < 0)
      failInput(path, "PLY header: expected 'element <name> <count>'", ln);
    e.name = std::string(t[1]);
    e.count = static_cast<unsigned long long>(count);
    h.elements.push_back(std::move(e));
  } else if (t[0] == "property") {
    if (h.elements.empty()) failInput(path, "PLY header: property before any element", ln);
    PlyProperty p;
    bool ok;
    if (t.size() >= 2 && t[1] == "list") {
      p.isList = true;
      ok = t.size() == 5 && parsePlyType(t[2], p.countType) && parsePlyType(t[3], p.type) && !isFloat(p.countType);
      if (ok) p.name = std::string(t[4]);
    } else {
      ok = t.size() == 3 && parsePlyType(t[1], p.type);
      if (ok) p.name = std::string(t[2]);
    }
    if (!ok) failInput(path, "PLY header: malformed property line", ln);
    h.elements.back().properties.push_back(std::move(p));
  }
}

// Finds the vertex and face elements and the x, y, z and index properties.
void locateProperties(const std::string& path, PlyHeader& h) {
  for (size_t e = 0; e < h.elements.size(); ++e) {
    const PlyElement& el = h.elements[e];
    if (el.count > 0 && el.properties.empty())
      failInput(path, "PLY header: element '" + el.name + "' has no properties", h.bodyLine);
    if (el.name == "vertex") h.vertexElement = static_cast<int>(e);
    if (el.name == "face") h.faceElement = static_cast<int>(e);
  }
  if (h.vertexElement < 0) failInput(path, "PLY header has no vertex element", h.bodyLine);
  const auto& vp = h.elements[h.vertexElement].properties;
  for (size_t p = 0; p < vp.size(); ++p)
    for (int k = 0; k < 3; ++k)
      if (vp[p].name == std::string(1, static_cast<char>('x' + k)) && !vp[p].isList) h.xyz[k] = static_cast<int>(p);
  if (h.xyz[0] < 0 || h.xyz[1] < 0 || h.xyz[2] < 0)
    failInput(path, "PLY vertex element lacks an x, y or z property", h.bodyLine);
  if (h.faceElement < 0) return;  // no faces: scanPly says so after checking the counts
  const auto& fp = h.elements[h.faceElement].properties;
  static const char* const kChannels[2][3] = {{"red", "green", "blue"}, {"diffuse_red", "diffuse_green", "diffuse_blue"}};
  for (size_t p = 0; p < fp.size(); ++p) {
    if (fp[p].isList && (fp[p].name == "vertex_indices" || fp[p].name == "vertex_index"))
      h.indices = static_cast<int>(p);
    for (const auto& names : kChannels)
      for (int c = 0; c < 3; ++c)
        if (!fp[p].isList && fp[p].name == names[c]) h.rgb[c] = static_cast<int>(p);
  }
  if (h.rgb[0] < 0 || h.rgb[1] < 0 || h.rgb[2] < 0) h.rgb[0] = h.rgb[1] = h.rgb[2] = -1;  // all three or none
  if (h.indices < 0) failInput(path, "PLY face element lacks a vertex_indices list", h.bodyLine);
}

PlyHeader parsePlyHeader(const std::string& path, std::string_view bytes) {
  PlyHeader h;
  LineReader reader(bytes);
  std::string_view line;
  if (!reader.next(line) || splitTokens(line) != std::vector<std::string_view>{"ply"})
    failInput(path, "not a PLY file (no 'ply' magic line)", 1);
  bool formatSeen = false, ended = false;
  while (!ended && reader.next(line)) {
    const long ln = reader.lineNumber();
    std::vector<std::string_view> t = splitTokens(line);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      ended = true;
    } else if (t[0] == "format") {
      if (t.size() != 3 || t[2] != "1.0") failInput(path, "PLY header: expected 'format <type> 1.0'", ln);
      if (t[1] == "ascii") h.format = PlyFormat::Ascii;
      else if (t[1] == "binary_little_endian") h.format = PlyFormat::BinaryLE;
      else if (t[1] == "binary_big_endian") h.format = PlyFormat::BinaryBE;
      else failInput(path, "PLY header: unknown format '" + std::string(t[1]) + "'", ln);
      formatSeen = true;
    } else {
      parseHeaderLine(path, t, ln, h);  // other lines (e.g. free text some exporters write) are ignored
    }
    h.bodyLine = ln;
  }
  if (!ended) failInput(path, "PLY header has no end_header line", reader.lineNumber());
  if (!formatSeen) failInput(path, "PLY header has no format line", h.bodyLine);
  h.bodyOffset = reader.position();
  locateProperties(path, h);
  return h;
}

std::string recordName(const PlyElement& e, unsigned long long i) { return e.name + " " + std::to_string(i); }

// ASCII body: one record per line, the exact number of values.
void scanAsciiBody(const std::string& path, std::string_view bytes, const PlyHeader& h, Scan& scan) {
  LineReader reader(bytes.substr(h.bodyOffset));
  std::string_view line;
  const unsigned long long nv = h.elements[h.vertexElement].count;
  std::vector<std::string_view> t;
  for (size_t e = 0; e < h.elements.size(); ++e) {
    const PlyElement& el = h.elements[e];
    const bool isVertex = static_cast<int>(e) == h.vertexElement, isFace = static_cast<int>(e) == h.faceElement;
    for (unsigned long long i = 0; i < el.count; ++i) {
      t.clear();
      while (t.empty() && reader.next(line)) splitTokens(line, t);
      const long ln = h.bodyLine + reader.lineNumber();
      if (t.empty())
        failInput(path,
                  "the header declares " + std::to_string(el.count) + " " + el.name + " records, the file ends after " +
                      std::to_string(i),
                  ln + 1);
      size_t k = 0;
      Vec3 p = Vec3::Zero();
      std::array<unsigned char, 3> rgb{0, 0, 0};
      for (size_t q = 0; q < el.properties.size(); ++q) {
        const PlyProperty& prop = el.properties[q];
        const int channel = isFace && h.rgb[0] >= 0 ? h.channel(q) : -1;
        long long n = 1;
        if (prop.isList && (k >= t.size() || !parseInt(t[k++], n) || n < 0 || n > static_cast<long long>(t.size() - k)))
          failInput(path, recordName(el, i) + ": bad list length for '" + prop.name + "'", ln);
        const bool isIndices = isFace && static_cast<int>(q) == h.indices;
        if (isIndices) scan.beginFace();
        for (long long c = 0; c < n; ++c, ++k) {
          double value;
          if (k >= t.size()) failInput(path, recordName(el, i) + ": too few values", ln);
          if (!parseDouble(t[k], value))
            failInput(path, recordName(el, i) + ": '" + std::string(t[k]) + "' is not a number", ln);
          if (isVertex && !prop.isList) {
            for (int a = 0; a < 3; ++a)
              if (h.xyz[a] == static_cast<int>(q)) { checkCoordinate(path, value, t[k], i, ln); p[a] = value; }
          }
          if (isIndices && (value < 0 || value >= static_cast<double>(nv) || value != std::floor(value)))
            failInput(path, "face " + std::to_string(i) + ": vertex index " + std::string(t[k]) + " out of range (" +
                                std::to_string(nv) + " vertices)", ln);
          if (isIndices) scan.corners.push_back(static_cast<int>(value));
          if (channel >= 0) rgb[channel] = colorByte(value, prop.type);
        }
      }
      if (isFace && h.rgb[0] >= 0) scan.faceColors.push_back(rgb);
      if (k != t.size())
        failInput(path,
                  recordName(el, i) + ": expected " + std::to_string(k) + " values, found " + std::to_string(t.size()),
                  ln);
      if (isVertex) scan.positions.push_back(p);
    }
  }
  while (reader.next(line))
    if (!splitTokens(line).empty())
      failInput(path, "more records than the header declares", h.bodyLine + reader.lineNumber());
}

// Reads one binary value at `pos` (bounds checked by the caller).
double readBinary(std::string_view bytes, size_t pos, PlyType t, bool bigEndian) {
  unsigned char b[8];
  const size_t n = typeSize(t);
  std::memcpy(b, bytes.data() + pos, n);
  if (bigEndian != (std::endian::native == std::endian::big))
    for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
  switch (t) {
    case PlyType::Int8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case PlyType::UInt8: return b[0];
    case PlyType::Int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::UInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::Int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::UInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
    case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
  }
  return 0;
}

void truncated(const std::string& path, std::string_view bytes, const PlyElement& el, unsigned long long i) {
  failInput(path, "truncated binary PLY: the file ends inside " + recordName(el, i) + " (the header declares " +
                      std::to_string(el.count) + ")", 0, static_cast<std::int64_t>(bytes.size()));
}

void scanBinaryBody(const std::string& path, std::string_view bytes, const PlyHeader& h, Scan& scan) {
  const bool big = h.format == PlyFormat::BinaryBE;
  const double nv = static_cast<double>(h.elements[h.vertexElement].count);
  size_t pos = h.bodyOffset;
  for (size_t e = 0; e < h.elements.size(); ++e) {
    const PlyElement& el = h.elements[e];
    const bool isVertex = static_cast<int>(e) == h.vertexElement, isFace = static_cast<int>(e) == h.faceElement;
    for (unsigned long long i = 0; i < el.count; ++i) {
      Vec3 p = Vec3::Zero();
      std::array<unsigned char, 3> rgb{0, 0, 0};
      for (size_t q = 0; q < el.properties.size(); ++q) {
        const PlyProperty& prop = el.properties[q];
        const int channel = isFace && h.rgb[0] >= 0 ? h.channel(q) : -1;
        double n = 1;
        if (prop.isList) {
          if (bytes.size() - pos < typeSize(prop.countType)) truncated(path, bytes, el, i);
          n = readBinary(bytes, pos, prop.countType, big);
          if (n < 0 || n > INT32_MAX)
            failInput(path, recordName(el, i) + ": bad list length", 0, static_cast<std::int64_t>(pos));
          pos += typeSize(prop.countType);
        }
        const size_t size = typeSize(prop.type);
        if (static_cast<double>(bytes.size() - pos) < n * static_cast<double>(size)) truncated(path, bytes, el, i);
        const bool isIndices = isFace && static_cast<int>(q) == h.indices;
        if (isIndices) scan.beginFace();
        for (size_t c = 0; c < static_cast<size_t>(n); ++c, pos += size) {
          if (!isVertex && !isIndices && channel < 0) continue;
          const double value = readBinary(bytes, pos, prop.type, big);
          if (channel >= 0) rgb[channel] = colorByte(value, prop.type);
          for (int a = 0; a < 3 && isVertex && !prop.isList; ++a)
            if (h.xyz[a] == static_cast<int>(q)) {
              if (!std::isfinite(value) || std::abs(value) > FLT_MAX)  // the token only for the message
                checkCoordinate(path, value, std::to_string(value), i, 0, static_cast<std::int64_t>(pos));
              p[a] = value;
            }
          if (isIndices && (value < 0 || value >= nv || value != std::floor(value)))
            failInput(path,
                      "face " + std::to_string(i) + ": vertex index " + std::to_string(static_cast<long long>(value)) +
                          " out of range (" + std::to_string(h.elements[h.vertexElement].count) + " vertices)",
                      0, static_cast<std::int64_t>(pos));
          if (isIndices) scan.corners.push_back(static_cast<int>(value));
        }
      }
      if (isVertex) scan.positions.push_back(p);
      if (isFace && h.rgb[0] >= 0) scan.faceColors.push_back(rgb);
    }
  }
}

}  // namespace

Scan scanPly(const std::string& path, std::string_view bytes) {
  PlyHeader h = parsePlyHeader(path, bytes);
  Scan scan;
  scan.vertices = h.elements[h.vertexElement].count;
  scan.faces = h.faceElement < 0 ? 0 : h.elements[h.faceElement].count;
  const bool binary = h.format != PlyFormat::Ascii;
  // Every property takes at least its size (binary) or one character (ASCII): a count
  // beyond that is a truncated file, found before anything is allocated.
  unsigned long long minBytes = 0;
  for (const PlyElement& el : h.elements) {
    unsigned long long record = 0;
    for (const PlyProperty& p : el.properties) record += binary ? typeSize(p.isList ? p.countType : p.type) : 1;
    minBytes += std::min<unsigned long long>(el.count, bytes.size()) * record;
  }
  const size_t body = bytes.size() - h.bodyOffset;
  if (minBytes > body) {
    failInput(path, std::string(binary ? "truncated binary PLY" : "truncated PLY") + ": the header declares " +
                        std::to_string(scan.vertices) + " vertices and " + std::to_string(scan.faces) +
                        " faces, more elements than the file holds", 0, static_cast<std::int64_t>(bytes.size()));
  }
  if (scan.faces == 0) failInput(path, "no faces");
  scan.positions.reserve(scan.vertices);
  scan.faceStart.reserve(scan.faces + 1);
  if (binary) {
    scanBinaryBody(path, bytes, h, scan);
  } else {
    requireText(path, bytes, "PLY");
    scanAsciiBody(path, bytes, h, scan);
  }
  scan.endFaces();
  return scan;
}

}  // namespace hatch::detail
