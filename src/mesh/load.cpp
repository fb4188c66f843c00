// loadMesh: map the file, scan it (scan_*.cpp: validation and parsing in one
// pass), then triangulate polygons and drop degenerate and duplicate triangles.

#include "hatch/mesh/load.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "hatch/core/error.h"
#include "hash.h"
#include "hatch/core/hash.h"
#include "parts.h"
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

// A file's bytes, memory-mapped read-only (pages read ahead: the scanners read every
// byte once, in order).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    auto fail = [&](const char* what) { failInput(path, std::string(what) + " (" + std::strerror(errno) + ")"); };
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("cannot be read");
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
      ::close(fd);
      fail("cannot be read");
    }
    size_ = static_cast<size_t>(st.st_size);
    if (size_ > 0) {
      void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p == MAP_FAILED) {
        ::close(fd);
        fail("read error");
      }
      data_ = static_cast<const char*>(p);
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
};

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

// Zero area: |cross| below 1e-12 of the longest edge squared (also catches
// coincident positions under distinct indices).
bool zeroArea(const std::vector<Vec3>& p, const Tri& t) {
  const Vec3 e0 = p[t[1]] - p[t[0]], e1 = p[t[2]] - p[t[0]], e2 = p[t[2]] - p[t[1]];
  const double longest = std::max({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
  return e0.cross(e1).norm() <= 1e-12 * longest || longest == 0.0;
}

// The triangles kept so far, by their sorted indices: an open-addressing table of
// positions in `kept`, so that a repeat of an earlier triangle (any order or winding)
// is found in constant time.
class TriangleSet {
 public:
  explicit TriangleSet(size_t capacity) : table_(detail::tableSize(capacity), -1) {}
  // Inserts `key` (sorted), the triangle at kept.size(); false if an equal one is there.
  bool insert(const Tri& key, const std::vector<Tri>& sortedKept) {
    for (size_t slot = firstSlot(key);; slot = (slot + 1) & (table_.size() - 1)) {
      int& v = table_[slot];
      if (v < 0) {
        v = static_cast<int>(sortedKept.size());
        return true;
      }
      if (sortedKept[v] == key) return false;
    }
  }
  // Starts loading the slot where `key` (sorted) is looked up first: the table is far
  // larger than the caches, so a lookup is a cache miss unless asked for ahead.
  void prefetch(const Tri& key) const { __builtin_prefetch(&table_[firstSlot(key)]); }

 private:
  size_t firstSlot(const Tri& key) const {
    const std::uint64_t h = detail::hash3(static_cast<std::uint32_t>(key[0]), static_cast<std::uint32_t>(key[1]),
                                          static_cast<std::uint32_t>(key[2]));
    return h & (table_.size() - 1);
  }
  std::vector<int> table_;
};

Tri sortedTriple(const Tri& t) {
  Tri key = t;
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  if (key[1] > key[2]) std::swap(key[1], key[2]);
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  return key;
}

// Faces this far ahead have their first table slot prefetched.
constexpr size_t kPrefetchFaces = 16;

// Triangulates the scan's faces and keeps each triangle that is not degenerate and
// (with `dropDuplicates`) not a repeat of an earlier one (same three indices, any order).
// With `parts` (one per face), each kept triangle's face part goes to `triangleParts`.
std::vector<Tri> buildTriangles(const detail::Scan& scan, bool dropDuplicates, LoadReport& r,
                                const std::vector<int>* parts = nullptr, std::vector<int>* triangleParts = nullptr) {
  const std::vector<Vec3>& p = scan.positions;
  std::vector<Tri> out, tris, sortedKept;
  out.reserve(scan.faces);
  if (dropDuplicates) sortedKept.reserve(scan.faces);
  // A polygon gives more than one triangle: sized for the corners (an upper bound), the
  // open-addressing table never fills (a full one loops forever).
  TriangleSet seen(dropDuplicates ? scan.corners.size() : 0);
  for (size_t f = 0; f < scan.faces; ++f) {
    if (dropDuplicates && f + kPrefetchFaces < scan.faces) {
      const std::span<const int> ahead = scan.face(f + kPrefetchFaces);
      if (ahead.size() == 3) seen.prefetch(sortedTriple({ahead[0], ahead[1], ahead[2]}));
    }
    const std::span<const int> face = scan.face(f);
    tris.clear();
    if (face.size() == 3) {  // a triangle as it is; a repeated index makes it degenerate
      if (face[0] != face[1] && face[1] != face[2] && face[0] != face[2]) tris.push_back({face[0], face[1], face[2]});
    } else if (detail::triangulatePolygon(p, face, tris)) {
      if (face.size() > 3) ++r.polygonsTriangulated;
    }
    if (tris.empty()) {
      ++r.degenerateDropped;
      continue;
    }
    for (const Tri& t : tris) {
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || zeroArea(p, t)) {
        ++r.degenerateDropped;
        continue;
      }
      const Tri key = sortedTriple(t);
      if (dropDuplicates) {
        if (!seen.insert(key, sortedKept)) {
          ++r.duplicateDropped;
          continue;
        }
        sortedKept.push_back(key);
      }
      out.push_back(t);
      if (parts) triangleParts->push_back((*parts)[f]);
    }
  }
  return out;
}

// Parts whose every face was dropped (degenerate or duplicate) go; the others keep
// their order.
void dropEmptyParts(TriangleSoup& soup) {
  std::vector<int> renumber(soup.parts.size(), -1);
  for (int p : soup.triangleParts) renumber[static_cast<size_t>(p)] = 0;
  std::vector<MeshPart> kept;
  for (size_t p = 0; p < soup.parts.size(); ++p) {
    if (renumber[p] < 0) continue;
    renumber[p] = static_cast<int>(kept.size());
    kept.push_back(std::move(soup.parts[p]));
  }
  for (int& p : soup.triangleParts) p = renumber[static_cast<size_t>(p)];
  soup.parts = std::move(kept);
}

}  // namespace

TriangleSoup loadMesh(const std::string& path, LoadReport* report, const LoadParams& options) {
  requireRegularFile(path);
  const MeshFormat format = formatOf(path);
  detail::Scan info;
  std::uint64_t contentHash = 0;
  {
    const MappedFile file(path);
    contentHash = fnv1a64(file.bytes());
    info = scan(path, format, file.bytes());
  }
  if (info.faces == 0) failInput(path, "no faces");
  LoadReport r;
  r.contentHash = contentHash;
  r.verticesRead = info.positions.size();
  r.facesRead = info.faces;
  TriangleSoup soup;
  if (options.partsBy == PartsBy::None) {
    soup.triangles = buildTriangles(info, options.dropDuplicates, r);
  } else {
    detail::FaceParts parts = detail::faceParts(path, info, options.partsBy);
    soup.triangles = buildTriangles(info, options.dropDuplicates, r, &parts.face, &soup.triangleParts);
    soup.parts = std::move(parts.parts);
    dropEmptyParts(soup);
  }
  soup.positions = std::move(info.positions);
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
