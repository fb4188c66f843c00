// Tonal value maps (Vis Comput 2009): built-in maps, TOML maps, and the tone and
// per-family coverage they ask for at a tone cosine.
#include "hatch/illustrate/tone_map.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "hatch/core/error.h"

namespace hatch {
namespace {

constexpr int kMaxFamilies = 3;

ToneMapLevel level(const char* name, double cosine, double tone, int families) {
  return {name, cosine, tone, families};
}

// Coverage the lighter families keep once family j + 1 has started (index j - 1),
// by the rule of tone_map.h: each family holds what it had at the lighter side of
// the next family's start.
std::array<double, kMaxFamilies> frozenCoverage(const ToneMap& map) {
  std::array<double, kMaxFamilies> frozen{};
  double kept = 1.0;  // prod (1 - c_i) of the frozen lighter families
  for (int j = 1; j < kMaxFamilies; ++j) {
    const auto next = std::find_if(map.levels.begin(), map.levels.end(),
                                   [&](const ToneMapLevel& l) { return l.families > j; });
    if (next == map.levels.end() || next == map.levels.begin()) break;
    const ToneMapLevel& before = *(next - 1);
    // The tone just lighter than the start: the level's own (steps) or the
    // interpolation's end, the next level's start tone (smooth).
    const double tone = map.blend == ToneBlend::Steps || before.families == 0 ? before.tone : next->tone;
    frozen[j - 1] = std::clamp(1.0 - (1.0 - tone) / kept, 0.0, 1.0);
    kept *= 1.0 - frozen[j - 1];
  }
  return frozen;
}

[[noreturn]] void invalid(const std::string& why) { usageError("tone map: " + why); }

}  // namespace

const char* const kToneMapNames = "paper, smooth, triple";

ToneMap builtinToneMap(const std::string& name, double theta1, double theta2, double penWidth, double spacing,
                       double crossSpacing) {
  const double single = std::min(0.9, penWidth / spacing);
  ToneMap map;
  map.name = name;
  if (name == "paper") {
    map.blend = ToneBlend::Steps;
    const double cross = 1.0 - (1.0 - single) * (1.0 - std::min(0.9, penWidth / crossSpacing));
    map.levels = {level("highlight", 1.0, 0.0, 0), level("midtone", theta1, single, 1),
                  level("shadow", theta2, cross, 2)};
    map.darkest = cross;
  } else if (name == "smooth") {
    map.blend = ToneBlend::Smooth;
    const double light = 0.5 * single, mid = std::min(0.7, 1.5 * single);
    map.darkest = std::max(0.75, mid);
    map.levels = {level("highlight", 1.0, 0.0, 0), level("midtone", theta1, light, 1),
                  level("shadow", theta2, mid, 2)};
  } else if (name == "triple") {
    map.blend = ToneBlend::Smooth;
    const double light = 0.5 * single, mid = std::min(0.6, 1.2 * single);
    map.darkest = 0.85;
    map.levels = {level("highlight", 1.0, 0.0, 0), level("light", theta1, light, 1),
                  level("midtone", 0.5 * (theta1 + theta2), mid, 2),
                  level("shadow", theta2, std::max(mid, 0.55), 3)};
  } else {
    usageError("--tone-map: no built-in map '" + name + "' (use " + kToneMapNames + " or a .toml file)");
  }
  // theta1 >= 1 asks for no highlight at all (the paper's Figure 3 hatches every point): the level
  // below the highlight then starts at d = 1.
  if (map.levels[1].cosine >= 1.0) {
    map.levels.erase(map.levels.begin());
    map.levels.front().cosine = 1.0;
  }
  validateToneMap(map);
  return map;
}

void validateToneMap(const ToneMap& map) {
  if (map.levels.empty()) invalid("no levels");
  if (map.levels.front().cosine != 1.0) invalid("the first level must start at cosine 1");
  for (size_t i = 0; i < map.levels.size(); ++i) {
    const ToneMapLevel& l = map.levels[i];
    const std::string at = "level " + std::to_string(i + 1) + " ('" + l.name + "')";
    if (!(l.cosine > 0.0 && l.cosine <= 1.0)) invalid(at + ": cosine must lie in (0, 1]");
    if (!(l.tone >= 0.0 && l.tone < 1.0)) invalid(at + ": tone must lie in [0, 1)");
    if (l.families < 0 || l.families > kMaxFamilies) invalid(at + ": families must be 0, 1, 2 or 3");
    if (l.families == 0 && l.tone != 0.0) invalid(at + ": a level without families has tone 0");
    if (l.families > 0 && l.tone <= 0.0) invalid(at + ": a level with families needs a tone above 0");
    if (i == 0) continue;
    const ToneMapLevel& p = map.levels[i - 1];
    if (!(l.cosine < p.cosine)) invalid(at + ": cosines must fall from level to level");
    if (l.tone < p.tone) invalid(at + ": tones must not fall from level to level");
    if (l.families < p.families) invalid(at + ": families must not fall from level to level");
  }
  if (!(map.darkest >= map.levels.back().tone && map.darkest < 1.0))
    invalid("darkest must lie between the last level's tone and 1");
}

int toneLevelAt(const ToneMap& map, double d) {
  d = std::clamp(d, 0.0, 1.0);
  int i = 0;
  while (i + 1 < static_cast<int>(map.levels.size()) && d <= map.levels[static_cast<size_t>(i) + 1].cosine) ++i;
  return i;
}

double targetTone(const ToneMap& map, double d) {
  d = std::clamp(d, 0.0, 1.0);
  const size_t i = static_cast<size_t>(toneLevelAt(map, d));
  const ToneMapLevel& l = map.levels[i];
  if (map.blend == ToneBlend::Steps || l.families == 0) return l.tone;
  const bool last = i + 1 == map.levels.size();
  const double endCosine = last ? 0.0 : map.levels[i + 1].cosine;
  const double endTone = last ? map.darkest : map.levels[i + 1].tone;
  const double f = l.cosine > endCosine ? (l.cosine - d) / (l.cosine - endCosine) : 1.0;
  return l.tone + std::clamp(f, 0.0, 1.0) * (endTone - l.tone);
}

int familiesAt(const ToneMap& map, double d) { return map.levels[static_cast<size_t>(toneLevelAt(map, d))].families; }

FamilyCoverage::FamilyCoverage(const ToneMap& map) : map_(&map) {
  const std::array<double, kMaxFamilies> frozen = frozenCoverage(map);
  std::copy(frozen.begin(), frozen.end(), frozen_.begin());
  double kept = 1.0;
  for (int j = 1; j <= kMaxFamilies; ++j) {
    kept_[static_cast<size_t>(j)] = kept;
    kept *= 1.0 - frozen_[static_cast<size_t>(j) - 1];
  }
}

double FamilyCoverage::operator()(double d, int family) const {
  const int k = familiesAt(*map_, d);
  if (family < 1 || family > k) return 0.0;
  if (family < k) return frozen_[static_cast<size_t>(family) - 1];
  return std::clamp(1.0 - (1.0 - targetTone(*map_, d)) / kept_[static_cast<size_t>(family)], 0.0, 1.0);
}

double familyCoverage(const ToneMap& map, double d, int family) { return FamilyCoverage(map)(d, family); }

double familyStart(const ToneMap& map, int family) {
  for (const ToneMapLevel& l : map.levels)
    if (l.families >= family) return l.cosine;
  return 0.0;
}

std::string describeToneMap(const ToneMap& map) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(6);
  auto word = [](std::string w) {  // one token: no spaces or separators
    for (char& c : w)
      if (c == ' ' || c == ',' || c == ';' || c == '=') c = '_';
    return w;
  };
  s << word(map.name) << ';' << (map.blend == ToneBlend::Steps ? "steps" : "smooth") << ";darkest," << map.darkest;
  for (const ToneMapLevel& l : map.levels) s << ';' << word(l.name) << ',' << l.cosine << ',' << l.tone << ',' << l.families;
  return s.str();
}

ToneMap parseToneMap(const std::string& text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(Error::Kind::Input, source, std::string(e.description()), static_cast<long>(e.source().begin.line));
  }
  auto fail = [&](const std::string& why, const toml::node* at) -> void {
    throw Error(Error::Kind::Input, source, why, at ? static_cast<long>(at->source().begin.line) : 0);
  };
  ToneMap map;
  map.name = table["name"].value_or(std::string("custom"));
  const std::string blend = table["blend"].value_or(std::string("smooth"));
  if (blend != "steps" && blend != "smooth") fail("blend must be 'steps' or 'smooth'", table.get("blend"));
  map.blend = blend == "steps" ? ToneBlend::Steps : ToneBlend::Smooth;
  for (auto&& [key, node] : table) {
    const std::string k(key.str());
    if (k != "name" && k != "blend" && k != "darkest" && k != "level") fail("unknown key '" + k + "'", &node);
  }
  const toml::array* levels = table["level"].as_array();
  if (!levels) fail("no [[level]] tables", nullptr);
  for (const toml::node& node : *levels) {
    const toml::table* t = node.as_table();
    if (!t) fail("[[level]] must be a table", &node);
    ToneMapLevel l;
    l.name = (*t)["name"].value_or(std::string("level ") + std::to_string(map.levels.size() + 1));
    const std::optional<double> cosine = (*t)["cosine"].value<double>(), tone = (*t)["tone"].value<double>();
    const std::optional<int64_t> families = (*t)["families"].value<int64_t>();
    if (!cosine || !tone || !families) fail("a level needs cosine, tone and families", &node);
    for (auto&& [key, value] : *t) {
      const std::string k(key.str());
      if (k != "name" && k != "cosine" && k != "tone" && k != "families") fail("unknown key '" + k + "'", &value);
    }
    l.cosine = *cosine;
    l.tone = *tone;
    l.families = static_cast<int>(*families);
    map.levels.push_back(l);
  }
  map.darkest = table["darkest"].value_or(map.levels.empty() ? 0.0 : map.levels.back().tone);
  try {
    validateToneMap(map);
  } catch (const Error& e) {
    throw Error(Error::Kind::Input, source, e.cause());
  }
  return map;
}

ToneMap loadToneMap(const std::string& nameOrFile, double theta1, double theta2, double penWidth, double spacing,
                    double crossSpacing) {
  const bool isPath = nameOrFile.find('/') != std::string::npos || (nameOrFile.size() > 5 &&
                      nameOrFile.compare(nameOrFile.size() - 5, 5, ".toml") == 0);
  if (!isPath) return builtinToneMap(nameOrFile, theta1, theta2, penWidth, spacing, crossSpacing);
  std::ifstream in(nameOrFile, std::ios::binary);
  if (!in) throw Error(Error::Kind::Input, nameOrFile, "cannot read the tone map");
  std::stringstream text;
  text << in.rdbuf();
  return parseToneMap(text.str(), nameOrFile);
}

}  // namespace hatch
