// The `hatch compare` subcommand: parse, read both drawings, compare, print the
// report on stdout, map the verdict and errors to exit codes.

#include "compare_cli.h"

#include <CLI/CLI.hpp>

#include <iostream>

#include "hatch/compare/compare.h"
#include "hatch/core/error.h"

namespace {
// As diff(1) and cmp(1): 2 is any trouble (unreadable input, bad usage, the difference image not
// written), so a script never mistakes a failure to compare for a verdict.
constexpr int kWithin = 0, kBeyond = 1, kTrouble = 2;
}

int runCompare(int argc, char** argv) {
  std::string a, b, diffPng;
  hatch::CompareParams params;
  CLI::App app{"hatch compare: compare two plotter SVGs layer by layer (strokes, ink length, blurred ink density).\n"
               "Exit codes: 0 within tolerance, 1 beyond it, 2 unreadable input, bad usage or an unwritable "
               "--diff-png."};
  app.name("hatch compare");
  app.add_option("A", a, "Reference SVG")->required();
  app.add_option("B", b, "SVG to compare with it")->required();
  app.add_option("--tolerance", params.tolerance,
                 "T: per layer, ink length within T (relative), stroke count within 4 T, blurred ink density within T "
                 "(max) and T / 10 (mean)")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--diff-png", diffPng, "Write a difference image: ink only in A red, only in B blue, in both black");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kWithin;
  } catch (const CLI::ParseError& e) {
    std::cerr << "hatch compare: " << e.what() << " (see hatch compare --help)\n";
    return kTrouble;
  }
  try {
    const hatch::PlotDrawing da = hatch::readPlotSvg(a), db = hatch::readPlotSvg(b);
    const hatch::Comparison c = hatch::compareDrawings(da, db, params);
    std::cout << hatch::formatComparison(c, params);
    if (!diffPng.empty()) hatch::writeDifferencePng(da, db, diffPng, params);
    return c.within() ? kWithin : kBeyond;
  } catch (const hatch::Error& e) {
    std::cerr << "hatch compare: " << e.what() << "\n";
    return kTrouble;
  } catch (const std::exception& e) {
    std::cerr << "hatch compare: " << e.what() << "\n";
    return kTrouble;
  }
}
