// PDF, PNG and grey rasters through cairo. One painter draws the drawing for all
// three, so rasterize() measures exactly what the PNG shows.
#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "hatch/core/error.h"
#include "hatch/output/write.h"
#include "output_common.h"

namespace hatch {

namespace {

constexpr int kMaxPixels = 32767;  // cairo image surfaces are limited to 2^15 - 1 a side

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void checkCairo(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(Error::Kind::Output, "", std::string(what) + ": " + cairo_status_to_string(status));
}

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void addPolyline(cairo_t* cr, const std::vector<Vec2>& points, size_t first, size_t last) {
  cairo_move_to(cr, points[first].x(), points[first].y());
  for (size_t i = first + 1; i <= last; ++i) cairo_line_to(cr, points[i].x(), points[i].y());
}

// Segment widths are grouped in steps of 1% of the pen width (at least 1e-6 units),
// so a taper costs a few hundred strokes, not one per segment.
double widthStep(const Layer& layer) { return std::max(0.01 * layer.width, 1e-6); }

// Runs of consecutive segments of the same (quantised) average width, as sub-paths
// keyed by width step. Non-positive widths draw nothing.
using WidthGroups = std::map<long long, std::vector<std::pair<const Stroke*, std::pair<size_t, size_t>>>>;
void groupTaperedStroke(const Stroke& s, double step, WidthGroups& groups) {
  size_t runStart = 0;
  long long runKey = 0;
  for (size_t i = 0; i + 1 < s.points.size(); ++i) {
    const long long key = std::llround(0.5 * (s.widths[i] + s.widths[i + 1]) / step);
    if (i == 0) runKey = key;
    if (key != runKey) {
      if (runKey > 0) groups[runKey].push_back({&s, {runStart, i}});
      runStart = i;
      runKey = key;
    }
  }
  if (runKey > 0) groups[runKey].push_back({&s, {runStart, s.points.size() - 1}});
}

// Stroke the current path every `batch` sub-paths: raster surfaces scan-convert
// huge paths superlinearly (100k strokes: 3.1 s as one path, 1.0 s in batches of
// 256, ink equal to 0.005%), while PDF keeps one path per width group.
struct Batcher {
  cairo_t* cr;
  size_t batch;
  size_t pending = 0;
  void added() {
    if (++pending >= batch) flush();
  }
  void flush() {
    if (pending > 0) cairo_stroke(cr);
    cairo_new_path(cr);
    pending = 0;
  }
};

// Draws one layer in black: all pen-width strokes as one path, then one path per
// width group of the strokes with per-point widths.
void paintLayer(cairo_t* cr, const Layer& layer, size_t batch) {
  Batcher out{cr, batch};
  cairo_set_line_width(cr, layer.width);
  for (const Stroke& s : layer.strokes) {
    if (s.points.size() < 2 || s.widths.size() == s.points.size()) continue;
    detail::checkStroke(s, layer);
    if (layer.width <= 0) continue;
    addPolyline(cr, s.points, 0, s.points.size() - 1);
    out.added();
  }
  out.flush();
  const double step = widthStep(layer);
  WidthGroups groups;
  for (const Stroke& s : layer.strokes) {
    if (s.points.size() < 2 || s.widths.size() != s.points.size()) continue;
    detail::checkStroke(s, layer);
    groupTaperedStroke(s, step, groups);
  }
  for (const auto& [key, runs] : groups) {
    cairo_set_line_width(cr, static_cast<double>(key) * step);
    for (const auto& [stroke, range] : runs) {
      addPolyline(cr, stroke->points, range.first, range.second);
      out.added();
    }
    out.flush();
  }
}

// The pen-up moves of each layer as the plotter makes them: from home (0,0) to
// each stroke's start in order, and home again; 0.1 mm wide, pink (AxiDraw's own
// preview colour for pen-up travel, LightPink, darkened to show on white).
void paintTravel(cairo_t* cr, const Drawing& drawing, size_t batch) {
  const double mm = 1.0 / (25.4 * inchesPerUnit(drawing.unit));  // drawing units per mm
  cairo_set_source_rgba(cr, 0.93, 0.35, 0.50, 0.8);
  cairo_set_line_width(cr, 0.1 * mm);
  Batcher out{cr, batch};
  for (const Layer& layer : drawing.layers) {
    Vec2 pen(0, 0);
    for (const Stroke& s : layer.strokes) {
      if (s.points.size() < 2) continue;
      cairo_move_to(cr, pen.x(), pen.y());
      cairo_line_to(cr, s.points.front().x(), s.points.front().y());
      out.added();
      pen = s.points.back();
    }
    cairo_move_to(cr, pen.x(), pen.y());
    cairo_line_to(cr, 0, 0);
    out.added();
  }
  out.flush();
}

// Paints the drawing with `scale` device units per drawing unit: each layer in its
// ink colour, then (previewTravel) the pen-up moves over it.
void paintDrawing(cairo_t* cr, const Drawing& drawing, double scale, size_t batch, bool previewTravel = false) {
  cairo_scale(cr, scale, scale);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Layer& layer : drawing.layers) {
    cairo_set_source_rgb(cr, layer.color.x(), layer.color.y(), layer.color.z());
    paintLayer(cr, layer, batch);
  }
  if (previewTravel) paintTravel(cr, drawing, batch);
  checkCairo(cairo_status(cr), "drawing failed");
}

constexpr size_t kOnePath = static_cast<size_t>(-1);
constexpr size_t kRasterBatch = 256;

// Pixel count for `units` drawing units at `scale` pixels per unit.
int pixelCount(double units, double scale, const char* what) {
  const double px = std::round(units * scale);
  if (!(px <= kMaxPixels))
    throw Error(Error::Kind::Usage, "", std::string(what) + " would be " + std::to_string(px) + " pixels (max " +
                                            std::to_string(kMaxPixels) + "): lower the resolution");
  return std::max(1, static_cast<int>(px));
}

}  // namespace

std::string pdfBytes(const Drawing& drawing, const OutputParams& options) {
  detail::checkPage(drawing);
  const double scale = inchesPerUnit(drawing.unit) * 72.0;  // points per drawing unit
  std::string bytes;
  Surface surface(cairo_pdf_surface_create_for_stream(appendToString, &bytes, drawing.width * scale,
                                                      drawing.height * scale),
                  cairo_surface_destroy);
  checkCairo(cairo_surface_status(surface.get()), "cannot create the PDF");
  // No /CreationDate: byte-identical output run to run (DEPENDENCIES.md, cairo)
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
  const std::string title = detail::toValidText(drawing.title);
  const std::string subject = detail::toValidText(drawing.description);
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
  if (!subject.empty()) cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_SUBJECT, subject.c_str());
  {
    Context cr(cairo_create(surface.get()), cairo_destroy);
    paintDrawing(cr.get(), drawing, scale, kOnePath, options.previewTravel);
    cairo_show_page(cr.get());
  }
  cairo_surface_finish(surface.get());
  checkCairo(cairo_surface_status(surface.get()), "cannot write the PDF");
  return bytes;
}

std::string pngBytes(const Drawing& drawing, const OutputParams& options) {
  detail::checkPage(drawing);
  if (!(std::isfinite(options.dpi) && options.dpi > 0))
    throw Error(Error::Kind::Usage, "",
                "the PNG resolution must be positive (dpi " + std::to_string(options.dpi) + ")");
  const double scale = inchesPerUnit(drawing.unit) * options.dpi;  // pixels per drawing unit
  const int cols = pixelCount(drawing.width, scale, "the PNG width");
  const int rows = pixelCount(drawing.height, scale, "the PNG height");
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, cols, rows), cairo_surface_destroy);
  checkCairo(cairo_surface_status(surface.get()), "cannot create the PNG image");
  {
    Context cr(cairo_create(surface.get()), cairo_destroy);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);  // paper
    cairo_paint(cr.get());
    paintDrawing(cr.get(), drawing, scale, kRasterBatch, options.previewTravel);
  }
  std::string bytes;
  checkCairo(cairo_surface_write_to_png_stream(surface.get(), appendToString, &bytes), "cannot encode the PNG");
  return bytes;
}

std::string greyPngBytes(int cols, int rows, const std::vector<float>& ink) {
  if (cols < 1 || rows < 1 || ink.size() != static_cast<size_t>(cols) * rows)
    throw Error(Error::Kind::Usage, "", "a grey image needs cols x rows values");
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, cols, rows), cairo_surface_destroy);
  checkCairo(cairo_surface_status(surface.get()), "cannot create the PNG image");
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < rows; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < cols; ++x) {
      const double v = std::clamp(1.0 - static_cast<double>(ink[static_cast<size_t>(y) * cols + x]), 0.0, 1.0);
      const auto g = static_cast<std::uint32_t>(std::lround(255.0 * v));
      row[x] = g << 16 | g << 8 | g;
    }
  }
  cairo_surface_mark_dirty(surface.get());
  std::string bytes;
  checkCairo(cairo_surface_write_to_png_stream(surface.get(), appendToString, &bytes), "cannot encode the PNG");
  return bytes;
}

GrayImage rasterize(const Drawing& drawing, double pixelsPerUnit) {
  detail::checkPage(drawing);
  if (!(std::isfinite(pixelsPerUnit) && pixelsPerUnit > 0))
    throw Error(Error::Kind::Usage, "", "rasterize: pixelsPerUnit must be positive");
  GrayImage image;
  image.cols = pixelCount(drawing.width, pixelsPerUnit, "the raster width");
  image.rows = pixelCount(drawing.height, pixelsPerUnit, "the raster height");
  // A8: the alpha channel is the ink coverage, starts at 0 (paper)
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, image.cols, image.rows), cairo_surface_destroy);
  checkCairo(cairo_surface_status(surface.get()), "cannot create the raster");
  {
    Context cr(cairo_create(surface.get()), cairo_destroy);
    paintDrawing(cr.get(), drawing, pixelsPerUnit, kRasterBatch);
  }
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  image.pixels.resize(static_cast<size_t>(image.cols) * image.rows);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.pixels[static_cast<size_t>(y) * image.cols + x] =
          static_cast<unsigned char>(255 - data[static_cast<size_t>(y) * stride + x]);
  return image;
}

}  // namespace hatch
