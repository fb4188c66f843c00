#include "batch_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "hatch/core/error.h"
#include "hatch/output/write.h"

namespace {

std::vector<std::string> splitList(const std::string& text, char sep) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, sep);) items.push_back(item);
  return items;
}

}  // namespace

void defineBatchOptions(CLI::App& app, BatchCli& o) {
  app.add_option("--format", o.formats,
                 "Formats to write from one drawing, comma-separated: svg, hpgl, pdf, png "
                 "(default: the extension of -o)");
}

std::vector<std::string> outputPaths(const std::string& output, const std::string& formats) {
  if (formats.empty()) return {output};
  std::filesystem::path base(output);
  std::string ext = base.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg" || ext == ".hpgl" || ext == ".pdf" || ext == ".png") base.replace_extension();
  std::vector<std::string> paths;
  for (const std::string& format : splitList(formats, ',')) {
    if (format != "svg" && format != "hpgl" && format != "pdf" && format != "png")
      hatch::usageError("--format: unknown format '" + format + "' (use svg, hpgl, pdf, png)");
    std::string path = base.string() + "." + format;
    if (std::find(paths.begin(), paths.end(), path) != paths.end())
      hatch::usageError("--format: '" + format + "' given twice");
    paths.push_back(path);
  }
  if (paths.empty()) hatch::usageError("--format: name at least one format");
  return paths;
}
