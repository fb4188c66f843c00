// The batch work list: inputs, names, shards, safe output paths.

#include "hatch/batch/work_list.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "hatch/core/error.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The model files below `folder`, sorted by their relative path.
std::vector<InputFile> folderModels(const fs::path& folder) {
  std::vector<InputFile> found;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw Error(Error::Kind::Usage, folder.string(), "cannot read the folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw Error(Error::Kind::Usage, folder.string(), "cannot read the folder: " + ec.message());
    if (!it->is_regular_file(ec) || !isModelFile(it->path())) continue;
    fs::path rel = it->path().lexically_relative(folder);
    found.push_back({it->path().string(), rel.replace_extension()});
  }
  std::sort(found.begin(), found.end(), [](const InputFile& a, const InputFile& b) { return a.path < b.path; });
  return found;
}

// Degrees with up to 2 decimals, the integer part zero-padded to `digits`.
std::string degrees(double value, int digits, bool sign) {
  double rounded = std::round(value * 100) / 100;
  if (rounded == 0) rounded = 0;  // no "-0"
  char text[64];
  std::snprintf(text, sizeof text, sign ? "%+0*.2f" : "%0*.2f", digits + 3 + (sign ? 1 : 0), rounded);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

bool isModelFile(const fs::path& path) {
  std::string ext = lower(path.extension().string());
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off";
}

std::vector<InputFile> collectInputs(const std::vector<std::string>& args) {
  std::vector<InputFile> all;
  for (const std::string& arg : args) {
    std::error_code ec;
    fs::file_status st = fs::status(arg, ec);
    if (!fs::exists(st)) usageError(arg + ": no such file or folder");
    if (fs::is_directory(st)) {
      auto found = folderModels(arg);
      all.insert(all.end(), found.begin(), found.end());
    } else {
      all.push_back({arg, fs::path(arg).filename().replace_extension()});
    }
  }
  // One entry per file; two files to one output are an error
  std::vector<InputFile> unique;
  std::map<fs::path, std::string> seen, byOutput;
  for (InputFile& in : all) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(in.path, ec);
    if (!seen.emplace(canonical, in.path).second) continue;
    auto [at, fresh] = byOutput.emplace(in.relative, in.path);
    if (!fresh) usageError(at->second + " and " + in.path + " would both be written as '" + in.relative.string() + "'");
    unique.push_back(std::move(in));
  }
  return unique;
}

std::vector<ViewAngles> turntable(int k, const ViewAngles& first) {
  // Views are named to 0.01 degree (viewSuffix): more than 36000 would share names.
  if (k < 1 || k > kMaxTurntableViews)
    usageError("--turntable must be in 1.." + std::to_string(kMaxTurntableViews) + ", got " + std::to_string(k));
  std::vector<ViewAngles> views;
  for (int i = 0; i < k; ++i) views.push_back({first.azimuthDeg + 360.0 * i / k, first.elevationDeg});
  return views;
}

std::string viewSuffix(const ViewAngles& view) {
  double az = std::fmod(view.azimuthDeg, 360.0);
  if (az < 0) az += 360;
  if (std::round(az * 100) / 100 >= 360) az = 0;
  return "-az" + degrees(az, 3, false) + "-el" + degrees(view.elevationDeg, 2, true);
}

Shard parseShard(const std::string& text) {
  Shard s;
  char slash = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || (in >> rest) || s.count < 1 || s.index < 1 ||
      s.index > s.count)
    usageError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  return s;
}

std::pair<size_t, size_t> shardRange(size_t size, const Shard& shard) {
  auto edge = [&](size_t k) { return size * k / static_cast<size_t>(shard.count); };
  return {edge(shard.index - 1), edge(shard.index)};
}

void prepareOutputPath(const fs::path& root, const fs::path& path) {
  auto fail = [&](const std::string& cause) { throw Error(Error::Kind::Output, path.string(), cause); };
  fs::path rel = path.lexically_normal().lexically_relative(root.lexically_normal());
  if (rel.empty() || rel.is_absolute() || *rel.begin() == "..") fail("would be written outside " + root.string());
  fs::path at = root;
  for (auto part = rel.begin(); part != rel.end(); ++part) {
    at /= *part;
    std::error_code ec;
    fs::file_status st = fs::symlink_status(at, ec);
    if (fs::is_symlink(st)) fail(at.string() + " is a symbolic link; refusing to write through it");
    bool last = std::next(part) == rel.end();
    if (last || fs::exists(st)) continue;
    if (!fs::create_directory(at, ec) && ec) fail("cannot create folder " + at.string() + ": " + ec.message());
  }
}

}  // namespace hatch
