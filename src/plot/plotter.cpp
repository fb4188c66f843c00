// Plotter profiles from TOML (toml++), paper sizes, and the envelope check.
#include "hatch/plot/plotter.h"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hatch/core/error.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

struct Key {
  const char* name;
  double PlotterProfile::*field;
  bool zeroAllowed;
};

// The file's keys, each with its unit in the name.
constexpr Key kKeys[] = {
    {"draw_speed_mm_s", &PlotterProfile::drawSpeed, false},
    {"travel_speed_mm_s", &PlotterProfile::travelSpeed, false},
    {"draw_acceleration_mm_s2", &PlotterProfile::drawAcceleration, false},
    {"travel_acceleration_mm_s2", &PlotterProfile::travelAcceleration, false},
    {"junction_deviation_mm", &PlotterProfile::junctionDeviation, false},
    {"pen_lift_s", &PlotterProfile::penLift, true},
    {"pen_lower_s", &PlotterProfile::penLower, true},
    {"envelope_width_mm", &PlotterProfile::envelopeWidth, false},
    {"envelope_height_mm", &PlotterProfile::envelopeHeight, false},
    {"resolution_mm", &PlotterProfile::resolution, false},
};

const Key* findKey(std::string_view name) {
  for (const Key& k : kKeys)
    if (name == k.name) return &k;
  return nullptr;
}

[[noreturn]] void usage(const std::string& why) { throw Error(Error::Kind::Usage, "", why); }

}  // namespace

PlotterProfile parsePlotterProfile(const std::string& text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(Error::Kind::Input, source, std::string(e.description()), static_cast<long>(e.source().begin.line));
  }
  PlotterProfile profile;
  profile.name = fs::path(source).stem().string();
  std::vector<bool> seen(std::size(kKeys), false);
  for (auto&& [name, node] : table) {
    const long line = static_cast<long>(node.source().begin.line);
    const Key* key = findKey(name.str());
    if (!key) throw Error(Error::Kind::Input, source, "unknown key '" + std::string(name.str()) + "'", line);
    const std::optional<double> value = node.value<double>();
    if (!value || !std::isfinite(*value) || *value < 0 || (*value == 0 && !key->zeroAllowed))
      throw Error(Error::Kind::Input, source, std::string(key->name) + " must be a positive number", line);
    profile.*(key->field) = *value;
    seen[key - kKeys] = true;
  }
  for (size_t i = 0; i < std::size(kKeys); ++i)
    if (!seen[i]) throw Error(Error::Kind::Input, source, std::string("missing key '") + kKeys[i].name + "'");
  return profile;
}

PlotterProfile loadPlotterProfile(const std::string& nameOrFile, const std::vector<std::string>& searchDirs) {
  const bool isPath = nameOrFile.find('/') != std::string::npos || fs::path(nameOrFile).extension() == ".toml";
  std::string file;
  if (isPath) {
    file = nameOrFile;
  } else {
    std::string searched;
    for (const std::string& dir : searchDirs) {
      const fs::path candidate = fs::path(dir) / (nameOrFile + ".toml");
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) {
        file = candidate.string();
        break;
      }
      searched += (searched.empty() ? "" : ", ") + dir;
    }
    if (file.empty())
      usage("--plotter: no profile '" + nameOrFile + "' (searched " + (searched.empty() ? "nothing" : searched) + ")");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(Error::Kind::Input, file, "cannot read the plotter profile");
  std::stringstream text;
  text << in.rdbuf();
  return parsePlotterProfile(text.str(), file);
}

PaperSize parsePaper(const std::string& text) {
  PaperSize paper;
  paper.name = text;
  std::string size = text, orientation;
  if (const size_t comma = text.find(','); comma != std::string::npos) {
    size = text.substr(0, comma);
    orientation = text.substr(comma + 1);
  }
  const std::string form = "expected a4, a3, letter or WxHmm, optionally ,landscape; got '" + text + "'";
  if (size == "a4") paper.width = 210, paper.height = 297;
  else if (size == "a3") paper.width = 297, paper.height = 420;
  else if (size == "letter") paper.width = 215.9, paper.height = 279.4;
  else {
    std::istringstream in(size);
    in.imbue(std::locale::classic());
    char x = 0;
    std::string unit;
    if (!(in >> paper.width >> x >> paper.height >> unit) || x != 'x' || unit != "mm" || in.peek() != EOF)
      usage("--paper: " + form);
    if (!(std::isfinite(paper.width) && std::isfinite(paper.height) && paper.width > 0 && paper.height > 0))
      usage("--paper: width and height must be positive, got '" + text + "'");
  }
  if (orientation == "landscape") {
    if (paper.width < paper.height) std::swap(paper.width, paper.height);
  } else if (orientation == "portrait") {
    if (paper.width > paper.height) std::swap(paper.width, paper.height);
  } else if (!orientation.empty()) {
    usage("--paper: " + form);
  }
  return paper;
}

bool paperFits(const PaperSize& paper, const PlotterProfile& plotter) {
  constexpr double kTolerance = 1e-6;  // mm: exact fits (A3 landscape on an A3 machine) pass
  return paper.width <= plotter.envelopeWidth + kTolerance && paper.height <= plotter.envelopeHeight + kTolerance;
}

}  // namespace hatch
