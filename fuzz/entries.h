#pragma once
// The fuzz targets' bodies, shared by the libFuzzer executables (fuzz/*_fuzzer.cpp,
// clang, scripts/fuzz.sh) and the replay of the regression corpus tests/fuzz_corpus/
// in the normal suite (tests/fuzz, any compiler). Each takes arbitrary bytes and
// returns normally when hatch either accepts them or refuses them with hatch::Error
// (a CLI11 parse error for the command line). A crash, a sanitizer report, a hang or
// any other exception is a finding.

#include <string>
#include <string_view>

namespace hatch::fuzz {

// The bytes as a model file with `extension` (".obj", ".off", ".ply", ".stl"), read
// by loadMesh and welded as a render does.
void meshInput(const std::string& extension, std::string_view bytes);

// The bytes as an SVG read by hatch compare (parsePlotSvg), compared with itself on a
// raster of 1 px/mm.
void svgInput(std::string_view bytes);

// The bytes, split at NUL and newline bytes, as hatch's arguments after `MODEL -o
// OUT.svg`: parsed, turned into RenderParams and validated as main() does before any
// work (the limits included), with the batch views and output names.
void optionsInput(std::string_view bytes);

// The bytes as a --config TOML file, read with the same command line.
void configInput(std::string_view bytes);

// The bytes as a plotter profile (TOML, --plotter FILE).
void plotterInput(std::string_view bytes);

}  // namespace hatch::fuzz
