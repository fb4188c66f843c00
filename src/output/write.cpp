// Format dispatch: the extension picks the writer; every writer's bytes go through
// writeFileAtomic.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "hatch/core/error.h"
#include "hatch/output/write.h"

namespace hatch {

OutputFormat outputFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return OutputFormat::Svg;
  if (ext == ".pdf") return OutputFormat::Pdf;
  if (ext == ".png") return OutputFormat::Png;
  if (ext == ".hpgl" || ext == ".plt") return OutputFormat::Hpgl;
  const std::string shown = ext.empty() ? "no extension" : "extension '" + ext + "'";
  throw Error(Error::Kind::Usage, path, "unknown output format (" + shown + "): use .svg, .hpgl, .pdf or .png");
}

void writeDrawing(const Drawing& drawing, const std::string& path, const OutputParams& options) {
  const OutputFormat format = outputFormatFor(path);
  std::string bytes;
  try {
    switch (format) {
      case OutputFormat::Svg: bytes = svgString(drawing, options); break;
      case OutputFormat::Pdf: bytes = pdfBytes(drawing, options); break;
      case OutputFormat::Png: bytes = pngBytes(drawing, options); break;
      case OutputFormat::Hpgl: bytes = hpglString(drawing); break;
    }
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(e.kind(), path, e.cause(), e.line(), e.offset());  // name the file being written
  }
  writeFileAtomic(path, bytes);
}

}  // namespace hatch
