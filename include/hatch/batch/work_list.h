#pragma once
// The work list of a batch: which model files, in which order, written where,
// under which names, and the slice of it one machine renders (--shard).

#include <filesystem>
#include <string>
#include <vector>

namespace hatch {

// The model formats a folder is searched for (case-insensitive extensions).
bool isModelFile(const std::filesystem::path& path);

struct InputFile {
  std::string path;                 // as given, or folder / path below it
  std::filesystem::path relative;   // output location below the output folder, without extension
};

// Every model of `args`, in a stable order: the arguments in the order given; a
// file is taken as is (relative: its stem); a folder is searched recursively for
// isModelFile files, sorted by their path below it (byte order), subfolders
// mirrored (in/sub/knot.off -> sub/knot). Links to folders are not followed (no
// loops). A file reached twice is kept once. Throws Error(Usage) naming the path
// when an argument does not exist, and naming both inputs when two would be
// written to the same output.
std::vector<InputFile> collectInputs(const std::vector<std::string>& args);

struct ViewAngles {
  double azimuthDeg = 30, elevationDeg = 20;
};

inline constexpr int kMaxTurntableViews = 36000;  // one view per 0.01 degree, the names' resolution

// K azimuths evenly spaced over the full turn from `first`'s, at its elevation.
// Throws Error(Usage) unless 1 <= k <= kMaxTurntableViews, before allocating.
std::vector<ViewAngles> turntable(int k, const ViewAngles& first);

// "-azAAA-elEE": the azimuth reduced to [0, 360) and zero-padded to 3 integer
// digits, the elevation signed and zero-padded to 2 (az030-el+20, az330-el-05);
// a fractional part, rounded to 2 decimals and trimmed, follows (az051.43-el+22.5).
// Names of one model's views so sort by azimuth, then elevation.
std::string viewSuffix(const ViewAngles& view);

// Parses "K/N" (1 <= K <= N). Throws Error(Usage) otherwise.
struct Shard {
  int index = 1, count = 1;
};
Shard parseShard(const std::string& text);
// The items [begin, end) of the K-th of N contiguous slices of `size` items: the
// slices are disjoint, cover every item and differ in size by at most one.
std::pair<size_t, size_t> shardRange(size_t size, const Shard& shard);

// Makes sure `path` can be written without leaving `root`: `path` must lie below
// `root` lexically (no ".." climbing out, not absolute elsewhere), no folder
// between them nor the file itself may be a symbolic link, and the missing
// folders are created. Throws Error(Output, path, cause) otherwise.
void prepareOutputPath(const std::filesystem::path& root, const std::filesystem::path& path);

}  // namespace hatch
