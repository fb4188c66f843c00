#pragma once
// The options that say what a run produces: formats now, batch work later in this file.

#include <string>
#include <vector>

namespace CLI {
class App;
}

struct BatchCli {
  std::string formats;  // "svg,pdf,png"; empty: the extension of -o
};

void defineBatchOptions(CLI::App& app, BatchCli& opt);

// The files one drawing is written to: `output` itself without --format, else
// `output` with its extension (if any) replaced by each format's, in the order
// given. Throws hatch::Error(Usage) on an unknown or repeated format.
std::vector<std::string> outputPaths(const std::string& output, const std::string& formats);
