// The parts of a model (--pens-by, load.h PartsBy): which part each face of a scan
// belongs to, from the OBJ usemtl / g / o runs, the materials' Kd colours in the
// mtllib files, or the PLY face colours.

#include "parts.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace hatch::detail {
namespace {

using MaterialColors = std::map<std::string, Vec3, std::less<>>;

// "#rrggbb" of a colour in [0, 1].
std::string hexName(const std::array<unsigned char, 3>& rgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

std::array<unsigned char, 3> toBytes(const Vec3& c) {
  std::array<unsigned char, 3> b{};
  for (int k = 0; k < 3; ++k) b[k] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0)));
  return b;
}

Vec3 toColor(const std::array<unsigned char, 3>& b) { return Vec3(b[0], b[1], b[2]) / 255.0; }

// The Kd of every `newmtl` in the OBJ's material libraries, looked up beside the model
// file. A library that cannot be read, or a material without Kd, gives no colour.
MaterialColors readMaterialColors(const std::string& objPath, const std::vector<std::string>& libraries) {
  MaterialColors colors;
  const std::filesystem::path dir = std::filesystem::path(objPath).parent_path();
  std::string line;
  std::vector<std::string_view> t;
  for (const std::string& library : libraries) {
    std::ifstream in(dir / library);
    std::string material;
    while (std::getline(in, line)) {
      splitTokens(line, t);
      if (t.size() >= 2 && t[0] == "newmtl") material = std::string(line.substr(line.find(t[1])));
      while (!material.empty() && std::isspace(static_cast<unsigned char>(material.back()))) material.pop_back();
      Vec3 kd;
      if (t.size() >= 4 && t[0] == "Kd" && !material.empty() && parseDouble(t[1], kd[0]) && parseDouble(t[2], kd[1]) &&
          parseDouble(t[3], kd[2]) && kd.allFinite())
        colors[material] = kd.cwiseMax(0.0).cwiseMin(1.0);
    }
  }
  return colors;
}

// Parts numbered in order of first appearance, by key.
class PartTable {
 public:
  int index(const std::string& key, const MeshPart& part) {
    auto [it, added] = byKey_.try_emplace(key, static_cast<int>(parts_.size()));
    if (added) parts_.push_back(part);
    return it->second;
  }
  std::vector<MeshPart> take() { return std::move(parts_); }

 private:
  std::map<std::string, int, std::less<>> byKey_;
  std::vector<MeshPart> parts_;
};

// Faces by the named runs (a run holds from its first face to the next run's); the
// faces before the first run are "default". A run without faces makes no part.
// `partOf(name)` gives a run's part: its key and what it is.
template <class PartOf>
FaceParts fromRuns(const std::vector<Scan::NamedRun>& runs, size_t faces, PartOf partOf) {
  FaceParts out;
  if (runs.empty()) return out;
  PartTable table;
  out.face.resize(faces);
  for (size_t r = 0; r <= runs.size(); ++r) {
    const size_t begin = r == 0 ? 0 : runs[r - 1].firstFace;
    const size_t end = r == runs.size() ? faces : runs[r].firstFace;
    if (end <= begin) continue;
    const std::pair<std::string, MeshPart> part =
        r == 0 ? std::pair<std::string, MeshPart>{"default", {"default"}} : partOf(runs[r - 1].name);
    const int index = table.index(part.first, part.second);
    std::fill(out.face.begin() + static_cast<long>(begin), out.face.begin() + static_cast<long>(end), index);
  }
  out.parts = table.take();
  return out;
}

// PLY: one part per distinct face colour.
FaceParts fromFaceColors(const std::vector<std::array<unsigned char, 3>>& colors) {
  FaceParts out;
  std::map<std::array<unsigned char, 3>, int> byColor;
  out.face.reserve(colors.size());
  for (const auto& c : colors) {
    auto [it, added] = byColor.try_emplace(c, static_cast<int>(out.parts.size()));
    if (added) out.parts.push_back(MeshPart{hexName(c), true, toColor(c)});
    out.face.push_back(it->second);
  }
  return out;
}

}  // namespace

FaceParts faceParts(const std::string& path, const Scan& scan, PartsBy by) {
  FaceParts out;
  if (by == PartsBy::Group) {
    const auto& runs = scan.groupRuns.empty() ? scan.objectRuns : scan.groupRuns;
    out = fromRuns(runs, scan.faces, [](const std::string& name) {
      const std::string n = name.empty() ? "default" : name;  // a bare `g` is the default group
      return std::pair<std::string, MeshPart>{n, {n}};
    });
  } else if (by == PartsBy::Color && !scan.faceColors.empty()) {
    out = fromFaceColors(scan.faceColors);
  } else if (by == PartsBy::Material || by == PartsBy::Color) {
    const MaterialColors colors = readMaterialColors(path, scan.materialLibraries);
    out = fromRuns(scan.materialRuns, scan.faces, [&](const std::string& name) {
      const auto it = colors.find(name);
      if (by == PartsBy::Color) {  // materials of one colour are one part; no Kd: default
        if (it == colors.end()) return std::pair<std::string, MeshPart>{"default", {"default"}};
        const std::string hex = hexName(toBytes(it->second));
        return std::pair<std::string, MeshPart>{hex, {hex, true, toColor(toBytes(it->second))}};
      }
      const std::string n = name.empty() ? "default" : name;
      return std::pair<std::string, MeshPart>{n, {n, it != colors.end(), it != colors.end() ? it->second : Vec3::Zero()}};
    });
  }
  if (out.parts.empty()) {  // nothing in the file: one part
    out.face.assign(scan.faces, 0);
    out.parts = {MeshPart{"default"}};
  }
  return out;
}

}  // namespace hatch::detail
