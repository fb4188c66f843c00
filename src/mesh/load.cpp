// loadMesh: read the file, validate it (scan_*.cpp), read it with OpenMesh
// (openmesh_import.cpp), then triangulate polygons and drop degenerate and
// duplicate triangles.

#include "hatch/mesh/load.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_set>

#include "hatch/core/error.h"
#include "scan.h"

namespace hatch {
namespace {

using detail::failInput;
using detail::MeshFormat;
namespace fs = std::filesystem;

MeshFormat formatOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".off") return MeshFormat::Off;
  failInput(path, (ext.empty() ? std::string("unknown format (no file extension") : "unknown format '" + ext + "' (") +
                      "; expected .obj, .ply, .stl or .off)");
}

// Missing, a directory or a device: before the extension is looked at.
void requireRegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) failInput(path, "file not found");
  if (fs::is_directory(st)) failInput(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) failInput(path, "not a regular file");
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) failInput(path, std::string("cannot be read (") + std::strerror(errno) + ")");
  std::string bytes;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) bytes.append(buffer, static_cast<size_t>(in.gcount()));
  if (in.bad()) failInput(path, std::string("read error (") + std::strerror(errno) + ")");
  return bytes;
}

detail::Scan scan(const std::string& path, MeshFormat format, std::string_view bytes) {
  if (bytes.empty()) failInput(path, "empty file");
  switch (format) {
    case MeshFormat::Obj: return detail::scanObj(path, bytes);
    case MeshFormat::Ply: return detail::scanPly(path, bytes);
    case MeshFormat::Stl: return detail::scanStl(path, bytes);
    case MeshFormat::Off: return detail::scanOff(path, bytes);
  }
  return {};
}

// Checks OpenMesh's result against the validation pass and returns the positions
// to use: the scan's exact doubles where it has them, else OpenMesh's.
std::vector<Vec3> reconcile(const std::string& path, const detail::Scan& scan, detail::RawMesh& raw) {
  auto disagree = [&](const std::string& what) {
    failInput(path, "OpenMesh's reader and the validation pass disagree: " + what);
  };
  if (raw.faces.size() > scan.faces)
    disagree(std::to_string(raw.faces.size()) + " faces read, " + std::to_string(scan.faces) + " in the file");
  for (const auto& face : raw.faces)
    for (int v : face)
      if (v < 0 || static_cast<size_t>(v) >= raw.positions.size())
        disagree("face index " + std::to_string(v) + " out of range");
  if (scan.positions.empty()) return std::move(raw.positions);  // STL: OpenMesh's (float) positions
  if (raw.positions.size() != scan.positions.size())
    disagree(std::to_string(raw.positions.size()) + " vertices read, " + std::to_string(scan.positions.size()) +
             " in the file");
  for (size_t i = 0; i < raw.positions.size(); ++i) {
    const double tol = 1e-6 * std::max(1.0, scan.positions[i].cwiseAbs().maxCoeff());
    if ((raw.positions[i] - scan.positions[i]).cwiseAbs().maxCoeff() > tol)
      disagree("vertex " + std::to_string(i) + " differs");
  }
  return scan.positions;
}

// Zero area: |cross| below 1e-12 of the longest edge squared (also catches
// coincident positions under distinct indices).
bool zeroArea(const std::vector<Vec3>& p, const Tri& t) {
  const Vec3 e0 = p[t[1]] - p[t[0]], e1 = p[t[2]] - p[t[0]], e2 = p[t[2]] - p[t[1]];
  const double longest = std::max({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
  return e0.cross(e1).norm() <= 1e-12 * longest || longest == 0.0;
}

struct TriHash {
  size_t operator()(const Tri& t) const {
    size_t h = 1469598103934665603ull;
    for (int v : t) h = (h ^ static_cast<size_t>(static_cast<unsigned>(v))) * 1099511628211ull;
    return h;
  }
};

// Triangulates `faces` and keeps each triangle that is not degenerate and (with
// `dropDuplicates`) not a repeat of an earlier one (same three indices, any order).
std::vector<Tri> buildTriangles(const std::vector<Vec3>& p, const std::vector<std::vector<int>>& faces,
                                bool dropDuplicates, LoadReport& r) {
  std::vector<Tri> out, tris;
  out.reserve(faces.size());
  std::unordered_set<Tri, TriHash> seen;
  for (const auto& face : faces) {
    tris.clear();
    if (!detail::triangulatePolygon(p, face, tris)) {
      ++r.degenerateDropped;
      continue;
    }
    if (face.size() > 3) ++r.polygonsTriangulated;
    for (const Tri& t : tris) {
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || zeroArea(p, t)) {
        ++r.degenerateDropped;
        continue;
      }
      Tri key = t;
      std::sort(key.begin(), key.end());
      if (dropDuplicates && !seen.insert(key).second) {
        ++r.duplicateDropped;
        continue;
      }
      out.push_back(t);
    }
  }
  return out;
}

}  // namespace

TriangleSoup loadMesh(const std::string& path, LoadReport* report, const LoadParams& options) {
  requireRegularFile(path);
  const MeshFormat format = formatOf(path);
  const std::string bytes = readFile(path);
  const detail::Scan info = scan(path, format, bytes);
  if (info.faces == 0) failInput(path, "no faces");
  detail::RawMesh raw =
      detail::readWithOpenMesh(path, info.normalized.empty() ? bytes : info.normalized, format, info.binary);
  TriangleSoup soup;
  soup.positions = reconcile(path, info, raw);
  LoadReport r;
  r.verticesRead = soup.positions.size();
  r.facesRead = info.faces;
  r.degenerateDropped = info.faces - raw.faces.size();  // faces OpenMesh's reader skipped (repeated index)
  soup.triangles = buildTriangles(soup.positions, raw.faces, options.dropDuplicates, r);
  if (soup.triangles.empty())
    failInput(path, "no faces (all " + std::to_string(info.faces) + " faces are degenerate or duplicates)");
  if (report) *report = r;
  return soup;
}

std::string describeDrops(const LoadReport& r) {
  const size_t total = r.degenerateDropped + r.duplicateDropped;
  if (total == 0) return "";
  std::string s = "dropped ";
  if (r.degenerateDropped) s += std::to_string(r.degenerateDropped) + " degenerate";
  if (r.degenerateDropped && r.duplicateDropped) s += ", ";
  if (r.duplicateDropped) s += std::to_string(r.duplicateDropped) + " duplicate";
  return s + (total == 1 ? " face" : " faces");
}

}  // namespace hatch
