#pragma once
// Private to src/mesh: the validation pass run over a file's bytes before
// OpenMesh's readers see them, and the OpenMesh import itself.
//
// OpenMesh's readers report no line numbers and take malformed input silently
// (an OBJ `v` line with a non-number is skipped, shifting every later index; a
// truncated binary STL is read past its end). Each scanner therefore checks the
// whole file first and throws Error(Input) with the line (text) or byte offset
// (binary) of the first problem, so OpenMesh only ever reads well-formed files.
// The scanners also keep the coordinates in double precision: OpenMesh hands
// vertices over as float.
// OpenMesh 9's OFF and PLY readers also misread some valid files (measured: OFF
// comments, counts on the "OFF" line, face colours; PLY face properties before the
// index list, faces before vertices, vertex list properties, uint index lists,
// extra elements). For those two formats the scanner writes a canonical copy of
// what it parsed (`Scan::normalized`) and OpenMesh reads that. OBJ goes as it is,
// or without its comments if a statement line has one; STL as it is.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

enum class MeshFormat { Obj, Ply, Stl, Off };

// What the validation pass learned about a file.
struct Scan {
  size_t vertices = 0;          // vertex records in the file
  size_t faces = 0;             // face records (polygons count once; STL: facets)
  std::vector<Vec3> positions;  // exact coordinates in file order; empty for STL (float format)
  bool binary = false;          // binary PLY / binary STL
  std::string normalized;       // if not empty: the copy OpenMesh reads instead of the bytes
};

// A polygon soup as OpenMesh's reader delivered it: original vertex indices.
struct RawMesh {
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> faces;
};

// Each throws Error(Input) naming `path`; `bytes` is the whole file.
Scan scanObj(const std::string& path, std::string_view bytes);
Scan scanOff(const std::string& path, std::string_view bytes);
Scan scanPly(const std::string& path, std::string_view bytes);
Scan scanStl(const std::string& path, std::string_view bytes);

// Reads `bytes` with OpenMesh's reader for `format` (console silenced) into a RawMesh.
// Throws Error(Input) if the reader refuses the file.
RawMesh readWithOpenMesh(const std::string& path, const std::string& bytes, MeshFormat format, bool binary);

// Splits polygons into triangles with the original vertex indices and winding.
// Triangles: as they are. Strictly convex polygons (in the plane of their Newell
// normal): a fan from the first vertex. Others (non-convex, or with flat corners
// that a fan would turn into zero-area triangles): ear clipping in that plane, falling back to a fan
// for what remains if no ear is found (self-intersecting input). Repeated consecutive
// indices are removed first; returns false (nothing appended) if fewer than 3 remain.
bool triangulatePolygon(const std::vector<Vec3>& positions, const std::vector<int>& polygon,
                        std::vector<Tri>& out);

// ---- helpers shared by the scanners ----

[[noreturn]] void failInput(const std::string& path, const std::string& cause, long line = 0,
                            std::int64_t offset = -1);

// Iterates over the lines of a text buffer: "\n" or "\r\n" endings, the last line may have none.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line);  // false at the end
  long lineNumber() const { return line_; }  // of the line last returned (1-based)
  size_t position() const { return pos_ < text_.size() ? pos_ : text_.size(); }  // start of the next line
 private:
  std::string_view text_;
  size_t pos_ = 0;
  long line_ = 0;
};

// Splits on spaces, tabs, \r, \f, \v.
std::vector<std::string_view> splitTokens(std::string_view line);

// Parses a whole token as a double / integer; false if it is not one. Accepts a
// leading '+', "nan", "inf". `value` may be non-finite: callers check.
bool parseDouble(std::string_view token, double& value);
bool parseInt(std::string_view token, long long& value);

// Checks a coordinate: finite and inside float range (OpenMesh stores floats).
// Throws "vertex <index> has a non-finite coordinate (<token>)" otherwise.
void checkCoordinate(const std::string& path, double value, std::string_view token, size_t vertex,
                     long line, std::int64_t offset = -1);

// Throws "not a text <format> file (binary data at byte N)" if `bytes` holds a
// NUL or another control character than \t \n \v \f \r.
void requireText(const std::string& path, std::string_view bytes, const char* format);

}  // namespace hatch::detail
