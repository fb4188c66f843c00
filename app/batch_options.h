#pragma once
// The options that say what a run produces and how a batch runs: formats, views,
// workers, shards, report, skipping, progress.

#include <string>
#include <vector>

#include "hatch/batch/work_list.h"

namespace CLI {
class App;
}

struct BatchCli {
  std::string formats;      // "svg,pdf,png"; empty: the extension of -o (svg for a folder)
  std::string views;        // "AZ,EL;AZ,EL"
  int turntable = 0;        // K azimuths at the --view elevation
  int jobs = 0;             // models at once; 0: all cores
  std::string shard;        // "K/N"
  std::string report;       // JSON file
  bool skipExisting = false, quiet = false;
};

void defineBatchOptions(CLI::App& app, BatchCli& opt);

// The views to render: --views, else --turntable K from `first`, else just `first`.
// `several` is set when --views or --turntable was given (names then carry the view).
// Throws hatch::Error(Usage) on a malformed list or both options.
std::vector<hatch::ViewAngles> viewList(const BatchCli& opt, const hatch::ViewAngles& first, bool* several);

// `output` without a drawing extension (.svg, .pdf, .png, any case) if it has one.
std::string outputStem(const std::string& output);

// The files one view is written to: `stem` + `suffix` + "." + each format of `formats`
// (comma-separated), or + `defaultExtension` (with its dot) when `formats` is empty.
// Throws hatch::Error(Usage) on an unknown or repeated format.
std::vector<std::string> outputPaths(const std::string& stem, const std::string& suffix, const std::string& formats,
                                     const std::string& defaultExtension);
