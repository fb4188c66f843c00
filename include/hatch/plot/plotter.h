#pragma once
// Plotter and paper profiles (--plotter, --paper). Every length is millimetres,
// every time seconds. A profile is a TOML file (data/plotters/*.toml); every key
// below is required, unknown keys are errors (a typo never falls back silently).

#include <string>
#include <vector>

namespace hatch {

struct PlotterProfile {
  std::string name;                // file stem, e.g. "axidraw-v3"
  double drawSpeed = 0;            // mm/s: top speed with the pen down
  double travelSpeed = 0;          // mm/s: top speed with the pen up
  double drawAcceleration = 0;     // mm/s^2, pen down
  double travelAcceleration = 0;   // mm/s^2, pen up
  double junctionDeviation = 0;    // mm: cornering tolerance of the junction speed (GRBL $11)
  double penLift = 0;              // s: raising the pen, XY motion paused
  double penLower = 0;             // s: lowering the pen, XY motion paused
  double envelopeWidth = 0;        // mm: X travel (the page's width axis)
  double envelopeHeight = 0;       // mm: Y travel
  double resolution = 0;           // mm: one motor step; shorter motions are not made
};

// The profile in `text` (TOML). `source` names the file in errors. Throws
// Error(Input, source, cause, line) on a syntax error, a missing, unknown,
// non-numeric or non-positive key (penLift/penLower may be 0).
PlotterProfile parsePlotterProfile(const std::string& text, const std::string& source);

// `nameOrFile`: a path (contains '/' or ends in ".toml") is read as is; a bare
// name is looked up as <dir>/<name>.toml in `searchDirs`, first match wins.
// Throws Error(Usage) for an unknown name (listing the directories searched),
// Error(Input, file, ...) for an unreadable or malformed file.
PlotterProfile loadPlotterProfile(const std::string& nameOrFile, const std::vector<std::string>& searchDirs);

struct PaperSize {
  double width = 0, height = 0;  // mm, as the page is drawn (landscape swaps them)
  std::string name;              // the text it was parsed from, e.g. "a4,landscape"
};

// "a4", "a3", "letter", or "WxHmm" (e.g. "200x150mm"), optionally followed by
// ",landscape" (long side across) or ",portrait" (the default: long side down for the
// named sizes; WxH is taken as given). Throws Error(Usage) naming --paper otherwise.
PaperSize parsePaper(const std::string& text);

// True when the page lies within the plotter's envelope as drawn (no rotation).
bool paperFits(const PaperSize& paper, const PlotterProfile& plotter);

}  // namespace hatch
