#pragma once
// Private to src/mesh: the scanners, which read a file's bytes into a polygon soup.
//
// Each scanner checks the whole file and throws Error(Input) with the line (text)
// or byte offset (binary) of the first problem, and delivers what it parsed: the
// positions in double precision (STL: its floats, exactly equal ones shared) and
// every face as the file's vertex indices (0-based, OBJ's relative ones resolved).
// No other reader is involved: the file is parsed once.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

enum class MeshFormat { Obj, Ply, Stl, Off };

// A file's contents: positions and faces (polygons count once; STL: facets).
struct Scan {
  size_t vertices = 0;              // vertex records in the file (STL: distinct positions)
  size_t faces = 0;                 // face records
  std::vector<Vec3> positions;      // exact coordinates in file order (STL: float values)
  std::vector<int> corners;         // the vertex indices of every face, face after face
  std::vector<size_t> faceStart;    // face f is corners[faceStart[f] .. faceStart[f + 1])
  // What the file says about parts of the model (--pens-by; parts.cpp). Recorded
  // only where the file has them, so a file without costs nothing per face.
  struct NamedRun {
    size_t firstFace;  // the name holds from this face on, up to the next run
    std::string name;
  };
  std::vector<NamedRun> materialRuns, groupRuns, objectRuns;  // OBJ usemtl, g, o
  std::vector<std::string> materialLibraries;                 // OBJ mtllib, as written
  std::vector<std::array<unsigned char, 3>> faceColors;        // PLY face red, green, blue; empty: none

  void beginFace() { faceStart.push_back(corners.size()); }
  void endFaces() { faceStart.push_back(corners.size()); }  // after the last face
  std::span<const int> face(size_t f) const {
    return {corners.data() + faceStart[f], faceStart[f + 1] - faceStart[f]};
  }
};

// Each throws Error(Input) naming `path`; `bytes` is the whole file.
Scan scanObj(const std::string& path, std::string_view bytes);
Scan scanOff(const std::string& path, std::string_view bytes);
Scan scanPly(const std::string& path, std::string_view bytes);
Scan scanStl(const std::string& path, std::string_view bytes);

// Splits polygons into triangles with the original vertex indices and winding.
// Triangles: as they are. Strictly convex polygons (in the plane of their Newell
// normal): a fan from the first vertex. Others (non-convex, or with flat corners
// that a fan would turn into zero-area triangles): ear clipping in that plane, falling back to a fan
// for what remains if no ear is found (self-intersecting input). Repeated consecutive
// indices are removed first; returns false (nothing appended) if fewer than 3 remain.
bool triangulatePolygon(const std::vector<Vec3>& positions, std::span<const int> polygon, std::vector<Tri>& out);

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

// Splits on spaces, tabs, \r, \f, \v (into `out`, cleared first: reused, no allocation per line).
void splitTokens(std::string_view line, std::vector<std::string_view>& out);
std::vector<std::string_view> splitTokens(std::string_view line);

// Parses a whole token as a double / integer; false if it is not one. Accepts a
// leading '+', "nan", "inf". `value` may be non-finite: callers check (beyond the
// double range: infinite; below it: zero).
bool parseDouble(std::string_view token, double& value);
bool parseInt(std::string_view token, long long& value);

// Checks a coordinate: finite and inside float range (the loader's documented limit).
// Throws "vertex <index> has a non-finite coordinate (<token>)" otherwise.
void checkCoordinate(const std::string& path, double value, std::string_view token, size_t vertex,
                     long line, std::int64_t offset = -1);

// The offset of the first byte of `bytes` that is a NUL or another control character
// than \t \n \v \f \r; npos if none.
size_t firstBinaryByte(std::string_view bytes);

// Throws "not a text <format> file (binary data at byte N)" if `bytes` holds a
// NUL or another control character than \t \n \v \f \r.
void requireText(const std::string& path, std::string_view bytes, const char* format);

}  // namespace hatch::detail
