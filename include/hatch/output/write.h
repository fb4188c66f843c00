#pragma once
// Writers: SVG (our own, plotter-ready), PDF and PNG (cairo), chosen by extension.
// Every file is written atomically: temporary file in the same folder + rename,
// so a failed run leaves no file and never truncates an existing one.

#include <string>
#include <vector>

#include "hatch/draw/drawing.h"

namespace hatch {

struct OutputOptions {
  double dpi = 96;        // PNG resolution
  int precision = 3;      // SVG: decimals of every coordinate
};

enum class OutputFormat { Svg, Pdf, Png };
// From the extension (case-insensitive); throws Error(Usage) on an unknown one.
OutputFormat outputFormatFor(const std::string& path);

void writeDrawing(const Drawing& drawing, const std::string& path, const OutputOptions& options);
std::string svgString(const Drawing& drawing, const OutputOptions& options);
// Writes `text` to `path` atomically (used for --camera-out too).
void writeFileAtomic(const std::string& path, const std::string& text);

// An 8-bit grey raster of the drawing (255 = paper, 0 = ink), row-major, for tests
// and quality checks. `pixelsPerUnit` pixels per drawing unit.
struct GrayImage {
  int cols = 0, rows = 0;
  std::vector<unsigned char> pixels;
  unsigned char at(int x, int y) const { return pixels[static_cast<size_t>(y) * cols + x]; }
};
GrayImage rasterize(const Drawing& drawing, double pixelsPerUnit);

}  // namespace hatch
