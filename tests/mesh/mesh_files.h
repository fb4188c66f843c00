#pragma once
// Test-only writers: a TriangleSoup (or polygons) to OBJ, OFF, PLY and STL files,
// so that the loader's tests generate their fixtures in every format.

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::test {

using Polygons = std::vector<std::vector<int>>;

inline Polygons polygonsOf(const TriangleSoup& s) {
  Polygons p;
  for (const Tri& t : s.triangles) p.push_back({t[0], t[1], t[2]});
  return p;
}

inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// relative: faces use OBJ's negative indices (relative to the vertices so far).
inline std::string objText(const std::vector<Vec3>& v, const Polygons& f, bool relative = false) {
  std::ostringstream o;
  o << "# hatch test fixture\n";
  for (const Vec3& p : v) o << "v " << num(p.x()) << " " << num(p.y()) << " " << num(p.z()) << "\n";
  for (const auto& face : f) {
    o << "f";
    for (int i : face) o << " " << (relative ? i - static_cast<long>(v.size()) : i + 1);
    o << "\n";
  }
  return o.str();
}

// "x y z" lines, then "n i0 i1 ..." lines: the body shared by OFF and ASCII PLY.
inline void writeVerticesAndFaces(std::ostringstream& o, const std::vector<Vec3>& v, const Polygons& f) {
  for (const Vec3& p : v) o << num(p.x()) << " " << num(p.y()) << " " << num(p.z()) << "\n";
  for (const auto& face : f) {
    o << face.size();
    for (int i : face) o << " " << i;
    o << "\n";
  }
}

inline std::string offText(const std::vector<Vec3>& v, const Polygons& f) {
  std::ostringstream o;
  o << "OFF\n" << v.size() << " " << f.size() << " 0\n";
  writeVerticesAndFaces(o, v, f);
  return o.str();
}

inline std::string plyHeader(const char* format, size_t nv, size_t nf, const char* coord) {
  std::ostringstream o;
  o << "ply\nformat " << format << " 1.0\ncomment hatch test fixture\nelement vertex " << nv << "\n"
    << "property " << coord << " x\nproperty " << coord << " y\nproperty " << coord << " z\n"
    << "element face " << nf << "\nproperty list uchar int vertex_indices\nend_header\n";
  return o.str();
}

inline std::string plyAsciiText(const std::vector<Vec3>& v, const Polygons& f) {
  std::ostringstream o;
  o << plyHeader("ascii", v.size(), f.size(), "double");
  writeVerticesAndFaces(o, v, f);
  return o.str();
}

template <typename T>
void putBinary(std::string& out, T value, bool bigEndian) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (bigEndian)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(b, sizeof(T));
}

// Binary PLY, double coordinates, uchar/int face lists.
inline std::string plyBinaryBytes(const std::vector<Vec3>& v, const Polygons& f, bool bigEndian = false) {
  std::string o = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian", v.size(), f.size(), "double");
  for (const Vec3& p : v)
    for (int k = 0; k < 3; ++k) putBinary(o, p[k], bigEndian);
  for (const auto& face : f) {
    putBinary(o, static_cast<std::uint8_t>(face.size()), bigEndian);
    for (int i : face) putBinary(o, static_cast<std::int32_t>(i), bigEndian);
  }
  return o;
}

inline std::string stlAsciiText(const TriangleSoup& s) {
  std::ostringstream o;
  o << "solid fixture\n";
  for (const Tri& t : s.triangles) {
    o << "  facet normal 0 0 0\n    outer loop\n";
    for (int i : t)
      o << "      vertex " << num(s.positions[i].x()) << " " << num(s.positions[i].y()) << " "
        << num(s.positions[i].z()) << "\n";
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid fixture\n";
  return o.str();
}

// Binary STL; the 80-byte header starts with "solid" on purpose (it must still read as binary).
inline std::string stlBinaryBytes(const TriangleSoup& s, const std::string& header = "solid binary fixture") {
  std::string o = header;
  o.resize(80, ' ');
  putBinary(o, static_cast<std::uint32_t>(s.triangles.size()), false);
  for (const Tri& t : s.triangles) {
    for (int k = 0; k < 3; ++k) putBinary(o, 0.0f, false);
    for (int i : t)
      for (int k = 0; k < 3; ++k) putBinary(o, static_cast<float>(s.positions[i][k]), false);
    o.append(2, '\0');
  }
  return o;
}

}  // namespace hatch::test
