// hatch compare: layers matched by name, strokes and ink per layer, and the blurred
// ink density of each layer on a raster of the page (cairo coverage, Gaussian blur).

#include "hatch/compare/compare.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/gaussian_blur.h"
#include "hatch/core/error.h"
#include "hatch/output/write.h"

namespace hatch {
namespace {

using Image = std::vector<float>;  // row-major, cols x rows of the Raster

struct Raster {
  int cols = 0, rows = 0;
  double pixelsPerMm = 0;
};

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// The raster for `layers` densities of `page` (kMaxRasterSide, kMaxRasterWork).
Raster rasterFor(const PlotDrawing& page, const CompareParams& p, size_t layers = 1) {
  const double w = std::max(page.width, 1.0), h = std::max(page.height, 1.0);
  const double side = std::min(p.pixelsPerMm, kMaxRasterSide / std::max(w, h));
  const double work = std::sqrt(kMaxRasterWork / (double(std::max<size_t>(layers, 1)) * w * h));
  if (work < side && work < kMinPixelsPerMm) {
    const std::string job = std::to_string(layers) + (layers == 1 ? " layer" : " layers") + " on a " + fmt("%g", w) +
                            " x " + fmt("%g", h) + " mm page";
    throw Error(Error::Kind::Input, "", job + ": the densities need more than " + fmt("%.0f", kMaxRasterWork) +
                                            " raster pixels even at " + fmt("%g", kMinPixelsPerMm) + " px/mm");
  }
  Raster r;
  r.pixelsPerMm = std::min(side, work);
  r.cols = std::max(1, static_cast<int>(std::lround(std::max(page.width, 1.0) * r.pixelsPerMm)));
  r.rows = std::max(1, static_cast<int>(std::lround(std::max(page.height, 1.0) * r.pixelsPerMm)));
  return r;
}

// Ink coverage in [0, 1] of one layer's strokes drawn inkWidthMm wide (the output
// module's rasterizer, so round caps and joins as in hatch's own PNGs).
Image coverage(const PlotLayer* layer, const Raster& r, const CompareParams& p) {
  Drawing d;
  d.width = r.cols / r.pixelsPerMm;
  d.height = r.rows / r.pixelsPerMm;
  d.unit = "mm";
  Layer l;
  l.width = p.inkWidthMm;
  if (layer)
    for (const auto& s : layer->strokes) l.strokes.push_back({s.size() == 1 ? std::vector<Vec2>{s[0], s[0]} : s, {}});
  d.layers.push_back(std::move(l));
  const GrayImage g = rasterize(d, r.pixelsPerMm);
  Image img(static_cast<size_t>(r.cols) * r.rows, 0.0f);
  for (int y = 0; y < std::min(g.rows, r.rows); ++y)
    for (int x = 0; x < std::min(g.cols, r.cols); ++x)
      img[static_cast<size_t>(y) * r.cols + x] = (255 - g.at(x, y)) / 255.0f;
  return img;
}

// Separable Gaussian blur (sigma in pixels, zero outside the page; float sums).
Image blur(const Image& in, const Raster& r, double sigma) {
  return detail::gaussianBlur<float>(in, r.cols, r.rows, sigma);
}

const PlotLayer* find(const PlotDrawing& d, const std::string& name) {
  for (const PlotLayer& l : d.layers)
    if (l.name == name) return &l;
  return nullptr;
}

double relative(double a, double b) { return std::max(a, b) > 0 ? std::abs(a - b) / std::max(a, b) : 0.0; }

// Fills `beyond` with the first measure past its tolerance.
void judge(LayerComparison& c, double t) {
  const double strokes = relative(double(c.strokesA), double(c.strokesB));
  const double strokeGap = std::abs(double(c.strokesA) - double(c.strokesB));
  if (!c.inA || !c.inB) c.beyond = c.inA ? "only in A" : "only in B";
  else if (relative(c.inkA, c.inkB) > t)
    c.beyond = "ink length differs by " + fmt("%.1f%%", 100 * relative(c.inkA, c.inkB));
  else if (strokes > 4 * t && strokeGap > 2) c.beyond = "stroke count differs by " + fmt("%.1f%%", 100 * strokes);
  else if (c.maxDiff > t) c.beyond = "max density difference " + fmt("%.3f", c.maxDiff) + " > " + fmt("%g", t);
  else if (c.meanDiff > t / 10)
    c.beyond = "mean density difference " + fmt("%.4f", c.meanDiff) + " > " + fmt("%g", t / 10);
}

void measureDensity(LayerComparison& c, const PlotLayer* a, const PlotLayer* b, const Raster& r,
                    const CompareParams& p) {
  const Image da = blur(coverage(a, r, p), r, p.blurMm * r.pixelsPerMm);
  const Image db = blur(coverage(b, r, p), r, p.blurMm * r.pixelsPerMm);
  double sum = 0, peak = 0;
  for (size_t i = 0; i < da.size(); ++i) {
    const double d = std::abs(double(da[i]) - double(db[i]));
    sum += d;
    peak = std::max(peak, d);
  }
  c.meanDiff = sum / double(da.size());
  c.maxDiff = peak;
}

}  // namespace

bool Comparison::within() const {
  if (!samePage || !sameOrder) return false;
  return std::all_of(layers.begin(), layers.end(), [](const LayerComparison& l) { return l.beyond.empty(); });
}

Comparison compareDrawings(const PlotDrawing& a, const PlotDrawing& b, const CompareParams& p) {
  if (!(p.tolerance >= 0) || !(p.pixelsPerMm > 0) || !(p.blurMm > 0) || !(p.inkWidthMm > 0))
    throw Error(Error::Kind::Usage, "", "compare: the tolerance must be >= 0 and the raster parameters positive");
  Comparison c;
  c.widthA = a.width, c.heightA = a.height, c.widthB = b.width, c.heightB = b.height;
  c.samePage = relative(a.width, b.width) <= 1e-3 && relative(a.height, b.height) <= 1e-3;
  std::vector<std::string> names, orderA, orderB;
  for (const PlotLayer& l : a.layers) names.push_back(l.name);
  for (const PlotLayer& l : b.layers)
    if (!find(a, l.name)) names.push_back(l.name);
    else orderB.push_back(l.name);
  for (const PlotLayer& l : a.layers)
    if (find(b, l.name)) orderA.push_back(l.name);
  c.sameOrder = orderA == orderB;
  const Raster r = rasterFor(a, p, names.size());
  for (const std::string& name : names) {
    const PlotLayer *la = find(a, name), *lb = find(b, name);
    LayerComparison l;
    l.name = name;
    l.inA = la != nullptr, l.inB = lb != nullptr;
    l.strokesA = la ? la->strokes.size() : 0, l.strokesB = lb ? lb->strokes.size() : 0;
    l.inkA = la ? inkLength(*la) : 0, l.inkB = lb ? inkLength(*lb) : 0;
    measureDensity(l, la, lb, r, p);
    judge(l, p.tolerance);
    c.layers.push_back(std::move(l));
  }
  return c;
}

std::string formatComparison(const Comparison& c, const CompareParams& p) {
  std::string out;
  auto page = [](double w, double h) { return fmt("%.2f", w) + " x " + fmt("%.2f", h) + " mm"; };
  if (!c.samePage) out += "page: A " + page(c.widthA, c.heightA) + ", B " + page(c.widthB, c.heightB) + ": DIFFERENT\n";
  if (!c.sameOrder) out += "layer order: DIFFERENT\n";
  size_t beyond = 0;
  for (const LayerComparison& l : c.layers) {
    beyond += !l.beyond.empty();
    out += "layer \"" + (l.name.empty() ? std::string("(outside layers)") : l.name) + "\": strokes " +
           std::to_string(l.strokesA) + " / " + std::to_string(l.strokesB) + ", ink " + fmt("%.1f", l.inkA) + " / " +
           fmt("%.1f", l.inkB) + " mm, density difference mean " + fmt("%.4f", l.meanDiff) + " max " +
           fmt("%.3f", l.maxDiff) + ": " + (l.beyond.empty() ? "within" : "BEYOND (" + l.beyond + ")") + "\n";
  }
  const std::string t = fmt("%g", p.tolerance);
  if (c.within()) out += "same within tolerance " + t + "\n";
  else
    out += "DIFFERENT: " + std::to_string(beyond) + " of " + std::to_string(c.layers.size()) +
           " layers beyond tolerance " + t + (c.samePage ? "" : ", pages differ") +
           (c.sameOrder ? "" : ", layer order differs") + "\n";
  return out;
}

void writeDifferencePng(const PlotDrawing& a, const PlotDrawing& b, const std::string& path, const CompareParams& p) {
  const Raster r = rasterFor(a, p);
  PlotLayer allA, allB;
  for (const PlotLayer& l : a.layers) allA.strokes.insert(allA.strokes.end(), l.strokes.begin(), l.strokes.end());
  for (const PlotLayer& l : b.layers) allB.strokes.insert(allB.strokes.end(), l.strokes.begin(), l.strokes.end());
  const Image ia = coverage(&allA, r, p), ib = coverage(&allB, r, p);
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, r.cols, r.rows);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < r.rows; ++y)
    for (int x = 0; x < r.cols; ++x) {
      const float ca = ia[size_t(y) * r.cols + x], cb = ib[size_t(y) * r.cols + x];
      auto byte = [](float v) { return static_cast<uint32_t>(std::lround(255 * std::clamp(v, 0.0f, 1.0f))); };
      const uint32_t red = byte(1 - cb), green = byte(1 - std::max(ca, cb)), blue = byte(1 - ca);
      reinterpret_cast<uint32_t*>(data + size_t(y) * stride)[x] = (red << 16) | (green << 8) | blue;
    }
  cairo_surface_mark_dirty(s);
  std::string bytes;
  auto append = [](void* closure, const unsigned char* d, unsigned int n) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(d), n);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t status = cairo_surface_write_to_png_stream(s, append, &bytes);
  cairo_surface_destroy(s);
  if (status != CAIRO_STATUS_SUCCESS) throw Error(Error::Kind::Output, path, cairo_status_to_string(status));
  writeFileAtomic(path, bytes);
}

}  // namespace hatch
