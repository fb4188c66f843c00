#pragma once
// Tonal value maps (Yuan et al., Vis Comput 2009, the journal version of the paper:
// "target tones are matched by tonal value maps"): the tone levels a style can draw,
// each with what draws it.
//
// A map is a list of levels ordered from light to dark. Level i starts where the tone
// cosine d (the paper's d_i = -<d_view, n>, or the light's cosine with --light) falls
// to `cosine`, and draws `families` hatching families there: 0 none (a highlight),
// 1 the direction field, 2 + the cross field, 3 + the diagonal between them. Its
// `tone` is the ink coverage it aims at, seen from afar (0 paper, 1 solid ink):
//   steps:  the level's tone holds over the whole level (the paper's rule);
//   smooth: the tone runs linearly in d from the level's tone at its start to the
//           next level's at the next start (to `darkest` at d = 0 on the last level);
//           a level without families stays white.
// The strokes realise the tone per family: the families that start at lighter levels
// keep the coverage they reached there, and the newest family carries the rest, so
// that 1 - tone = prod_j (1 - c_j) and no family's coverage ever falls with darkness
// (evenly spaced lines can densify along their flow but cannot thin out).

#include <array>
#include <string>
#include <vector>

namespace hatch {

enum class ToneBlend { Steps, Smooth };

struct ToneMapLevel {
  std::string name;
  double cosine = 1.0;  // the level starts where d <= cosine (the first level: 1)
  double tone = 0.0;    // ink coverage, [0, 1)
  int families = 0;     // 0..3
};

struct ToneMap {
  std::string name;
  ToneBlend blend = ToneBlend::Smooth;
  double darkest = 0.0;  // smooth: the tone at d = 0
  std::vector<ToneMapLevel> levels;
};

// The maps hatch ships, from the tone thresholds and pen sizes (mm) of the style:
//   "paper":  the paper's levels in steps: highlight above theta1, single hatching at
//             `spacing` (tone = pen / spacing), below theta2 cross-hatching at
//             `crossSpacing` added;
//   "smooth": the same levels with the tone running from pen / (2 spacing) at theta1
//             to 1.5 pen / spacing at theta2 and 0.75 at d = 0;
//   "triple": smooth, single hatching from pen / (2 spacing) at theta1, cross-hatching
//             from 1.2 pen / spacing halfway to theta2, a third family from 0.55 at
//             theta2, 0.85 at d = 0.
// Throws Error(Usage) for another name.
ToneMap builtinToneMap(const std::string& name, double theta1, double theta2, double penWidth, double spacing,
                       double crossSpacing);
extern const char* const kToneMapNames;  // "paper, smooth, triple"

// A map from TOML text (`source` names it in errors):
//   name = "..."  blend = "steps" | "smooth"  darkest = 0.8 (smooth)
//   [[level]] name = "...", cosine = 1.0, tone = 0.0, families = 0   (light to dark)
// Throws Error(Input) naming the source and line on malformed text or an invalid map.
ToneMap parseToneMap(const std::string& text, const std::string& source);
// A built-in name, or a TOML file (a path: contains '/' or ends in .toml).
ToneMap loadToneMap(const std::string& nameOrFile, double theta1, double theta2, double penWidth, double spacing,
                    double crossSpacing);

// Throws Error(Usage) unless: at least one level, the first at cosine 1, cosines
// strictly falling and above 0, tones in [0, 1) and not falling, families in 0..3 and
// not falling, a level with no families has tone 0, darkest in [last tone, 1).
void validateToneMap(const ToneMap& map);

// Index of the level at tone cosine d (clamped to [0, 1]).
int toneLevelAt(const ToneMap& map, double d);
// The target ink coverage at d.
double targetTone(const ToneMap& map, double d);
// Number of families drawn at d.
int familiesAt(const ToneMap& map, double d);
// Coverage family j (1-based) must give at d (0 where it is not drawn), by the rule above.
double familyCoverage(const ToneMap& map, double d, int family);
// familyCoverage with what depends on the map alone (the coverage each lighter family
// keeps) computed once; the same values. Refers to `map`, which must outlive it.
class FamilyCoverage {
 public:
  explicit FamilyCoverage(const ToneMap& map);
  double operator()(double d, int family) const;

 private:
  const ToneMap* map_;
  std::array<double, 3> frozen_{};  // the coverage family j keeps once family j + 1 has started
  std::array<double, 4> kept_{};    // prod_{i < j} (1 - frozen_i): the paper the lighter families leave
};
// The cosine where family j starts (0 when the map never draws it).
double familyStart(const ToneMap& map, int family);
// Canonical text of the map without spaces (provenance): name;blend;darkest,T;level,cosine,tone,families;...
std::string describeToneMap(const ToneMap& map);

}  // namespace hatch
