#include "batch_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "hatch/core/error.h"

namespace {

std::vector<std::string> splitList(const std::string& text, char sep) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, sep);) items.push_back(item);
  return items;
}

hatch::ViewAngles parseView(const std::string& text) {
  auto parts = splitList(text, ',');
  hatch::ViewAngles v;
  std::istringstream az(parts.size() == 2 ? parts[0] : ""), el(parts.size() == 2 ? parts[1] : "");
  az.imbue(std::locale::classic());
  el.imbue(std::locale::classic());
  char rest;
  if (!(az >> v.azimuthDeg) || (az >> rest) || !(el >> v.elevationDeg) || (el >> rest) ||
      !std::isfinite(v.azimuthDeg) || !std::isfinite(v.elevationDeg))
    hatch::usageError("--views: expected AZ,EL;AZ,EL;... in degrees, got '" + text + "'");
  return v;
}

}  // namespace

void defineBatchOptions(CLI::App& app, BatchCli& o) {
  app.add_option("--format", o.formats,
                 "Formats to write from one drawing, comma-separated: svg, hpgl, pdf, png (default: the extension of -o; "
                 "svg for a folder)");
  app.add_option("--views", o.views,
                 "Several views AZ,EL;AZ,EL;... in degrees (outputs NAME-azAAA-elEE.EXT; default: the one --view)");
  app.add_option("--turntable", o.turntable,
                 "K views at azimuths evenly spaced from --view's, at its elevation (count; default: off)")
      ->check(CLI::PositiveNumber);
  app.add_option("-j,--jobs", o.jobs, "Models, or views of fewer models, rendered at once in a batch (0: all cores; "
                 "above 1 each on one thread)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--shard", o.shard,
                 "Render only the K-th of N slices K/N (1-based) of the sorted work list (default: 1/1, all)");
  app.add_option("--report", o.report,
                 "Write a JSON record per model and view (input, outputs, status, error, stats) to this file "
                 "(default: none)");
  app.add_flag("--skip-existing", o.skipExisting,
               "Skip a view whose outputs exist and were made from the same input and options");
  app.add_flag("-q,--quiet", o.quiet, "No progress line on stderr");
}

std::vector<hatch::ViewAngles> viewList(const BatchCli& o, const hatch::ViewAngles& first, bool* several) {
  *several = !o.views.empty() || o.turntable > 0;
  if (!o.views.empty() && o.turntable > 0) hatch::usageError("--views and --turntable exclude each other");
  if (o.turntable > 0) return hatch::turntable(o.turntable, first);
  if (o.views.empty()) return {first};
  std::vector<hatch::ViewAngles> views;
  for (const std::string& item : splitList(o.views, ';')) views.push_back(parseView(item));
  if (views.empty()) hatch::usageError("--views: name at least one view");
  return views;
}

std::string outputStem(const std::string& output) {
  std::filesystem::path stem(output);
  std::string ext = stem.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg" || ext == ".hpgl" || ext == ".pdf" || ext == ".png") stem.replace_extension();
  return stem.string();
}

std::vector<std::string> outputPaths(const std::string& stem, const std::string& suffix, const std::string& formats,
                                     const std::string& defaultExtension) {
  if (formats.empty()) return {stem + suffix + defaultExtension};
  std::vector<std::string> paths;
  for (const std::string& format : splitList(formats, ',')) {
    if (format != "svg" && format != "hpgl" && format != "pdf" && format != "png")
      hatch::usageError("--format: unknown format '" + format + "' (use svg, hpgl, pdf, png)");
    std::string path = stem + suffix + "." + format;
    if (std::find(paths.begin(), paths.end(), path) != paths.end())
      hatch::usageError("--format: '" + format + "' given twice");
    paths.push_back(path);
  }
  if (paths.empty()) hatch::usageError("--format: name at least one format");
  return paths;
}
