#pragma once
// Writers: SVG (our own, plotter-ready), HPGL, PDF and PNG (cairo), chosen by extension.
// Every file is written atomically: temporary file in the same folder + rename,
// so a failed run leaves no file and never truncates an existing one.
//
// Input: a Drawing in drawing units (draw/drawing.h: y down, origin top-left).
// Physical size = Drawing::width/height x inchesPerUnit(unit). Layers are written
// in order; an empty layer is still declared in SVG (so plotter tools see every
// pen) and simply draws nothing in PDF/PNG. Strokes with fewer than two points
// are skipped. A drawing with no layers gives a blank page.
// Errors: Error(Usage) for an unknown extension, a non-positive or non-finite page
// size or a PNG over 32767 pixels a side; Error(Runtime) for a non-finite point;
// Error(Output, path, cause) when the file cannot be written.

#include <string>
#include <vector>

#include "hatch/draw/drawing.h"

namespace hatch {

struct OutputParams {
  double dpi = 96;        // PNG resolution, pixels per inch
  int precision = 3;      // SVG: decimals of every coordinate (clamped to 0..12)
  bool previewTravel = false;  // PDF/PNG: pen-up moves (home, strokes in order, home) drawn thin in pink
};

enum class OutputFormat { Svg, Pdf, Png, Hpgl };
// From the extension (case-insensitive); throws Error(Usage) on an unknown one.
OutputFormat outputFormatFor(const std::string& path);

void writeDrawing(const Drawing& drawing, const std::string& path, const OutputParams& options);
// The SVG document: root-level Inkscape layer groups (label "<pen> <name>") carrying
// fill/stroke attributes, one <path> of straight segments per stroke, numbers with
// options.precision decimals (trailing zeros trimmed, no "-0", locale-independent),
// no dates, stable order. Per-point widths are ignored (one pen per layer).
std::string svgString(const Drawing& drawing, const OutputParams& options);
// HPGL (.hpgl, .plt) for an HP 7475A-style plotter: IN, SP<pen> per layer, PU/PD per
// stroke in plotter units of 0.025 mm with the origin at the page's lower-left
// corner and Y up (src/output/hpgl_writer.cpp has the mapping). Needs a page in
// physical units (mm or in; px is taken at 96 per inch).
std::string hpglString(const Drawing& drawing);
// The PDF (page in points, 1 pt = 1/72 in) and PNG (white background, pixel size =
// physical size x options.dpi) file contents, drawn with cairo: round caps and
// joins; per-point widths drawn segment by segment with each segment's average
// width (grouped in steps of 1% of the pen width). PDF: one path per layer and
// width group; PNG/raster: the same, stroked 256 sub-paths at a time (speed). The PDF has no creation date
// (byte-identical run to run) and carries the title and description as Title and Subject metadata.
std::string pdfBytes(const Drawing& drawing, const OutputParams& options);
std::string pngBytes(const Drawing& drawing, const OutputParams& options);
// Writes `text` to `path` atomically (used for --camera-out too): a temporary
// ".<name>.tmp-<pid>-<random>" in the same directory, fsync, rename. On failure the
// temporary is removed, an existing `path` is left untouched, and Error(Output,
// path, cause) says why (missing directory, parent not a directory, permission,
// target is a directory, disk full...). An existing file keeps its permission
// bits; a symbolic link to a file is written through (the link stays).
void writeFileAtomic(const std::string& path, const std::string& text);

// SVG number: `precision` decimals (0..12), trailing zeros and a bare "." trimmed,
// "-0" written as "0". Throws Error(Runtime) for NaN or infinity.
std::string formatNumber(double value, int precision);
// XML text/attribute escaping of & < > " ' ; characters XML 1.0 forbids (C0
// controls other than tab/LF/CR) are dropped, invalid UTF-8 becomes U+FFFD.
std::string xmlEscape(const std::string& text);

// An 8-bit grey raster of the drawing (255 = paper, 0 = ink), row-major, for tests
// and quality checks. `pixelsPerUnit` pixels per drawing unit; cols/rows =
// round(width/height x pixelsPerUnit), at least 1. Drawn exactly like the PNG
// (same cairo path code, antialiased coverage: 255 - 255 x covered fraction), so
// sum(255 - p) / 255 / pixelsPerUnit^2 is the inked area in square drawing units.
struct GrayImage {
  int cols = 0, rows = 0;
  std::vector<unsigned char> pixels;
  unsigned char at(int x, int y) const { return pixels[static_cast<size_t>(y) * cols + x]; }
};
GrayImage rasterize(const Drawing& drawing, double pixelsPerUnit);

// An 8-bit grey PNG of `ink` (cols x rows, row-major, 0 paper .. 1 full ink, written
// as 255 .. 0: black = full ink). Throws Error(Usage) on an empty or mis-sized image.
std::string greyPngBytes(int cols, int rows, const std::vector<float>& ink);

}  // namespace hatch
