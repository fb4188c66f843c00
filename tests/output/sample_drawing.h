#pragma once
// Test drawings and small helpers shared by the output tests.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <cairo.h>

#include "hatch/draw/drawing.h"
#include "hatch/output/write.h"

namespace hatch::test {

// An A4 (mm) drawing with all four roles: an outline square, a hatch of parallel
// lines, a tapered cross stroke (per-point widths) and an EMPTY silhouette layer.
inline Drawing sampleDrawing() {
  Drawing d;
  d.width = 210;
  d.height = 297;
  d.unit = "mm";
  d.title = "bunny <test> & \"quotes\" 'apos'";
  d.description = "hatch bunny.obj -o out.svg --size 210,297mm --tone \"a<b\" && echo 'done'";
  Layer outline = makeLayer(LayerRole::Outline, 0.8);
  outline.strokes.push_back(Stroke{{{20, 20}, {190, 20}, {190, 277}, {20, 277}, {20, 20}}, {}});
  Layer hatch = makeLayer(LayerRole::Hatch, 0.5);
  for (int i = 0; i < 40; ++i) {
    const double y = 40 + 5.0 * i;
    hatch.strokes.push_back(Stroke{{{30, y}, {100.25 + 0.5 * i, y + 0.125}}, {}});
  }
  Layer cross = makeLayer(LayerRole::Cross, 0.5);
  Stroke taper;
  for (int i = 0; i <= 20; ++i) {
    taper.points.emplace_back(110 + 3.0 * i, 150 + 40 * std::sin(0.15 * i));
    taper.widths.push_back(0.3 + 0.1 * i);
  }
  cross.strokes.push_back(taper);
  cross.strokes.push_back(Stroke{{{120, 240}, {180, 260}}, {}});
  Layer silhouette = makeLayer(LayerRole::Silhouette, 0.7);  // deliberately empty
  d.layers = {outline, hatch, cross, silhouette};
  return d;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

// Ink of a grey raster: sum over pixels of (255 - p) / 255, in pixels.
inline double inkOf(const GrayImage& img) {
  double ink = 0;
  for (const unsigned char p : img.pixels) ink += (255.0 - p) / 255.0;
  return ink;
}

// A PNG file read back with cairo as grey (mean of R, G, B over white for alpha);
// cols = rows = 0 if it cannot be read.
inline GrayImage readPngGray(const std::string& path) {
  GrayImage img;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    img.cols = cairo_image_surface_get_width(s);
    img.rows = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const bool alpha = cairo_image_surface_get_format(s) == CAIRO_FORMAT_ARGB32;
    const unsigned char* data = cairo_image_surface_get_data(s);
    img.pixels.resize(static_cast<size_t>(img.cols) * img.rows);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        uint32_t px;
        std::memcpy(&px, data + static_cast<size_t>(y) * stride + 4 * x, 4);
        const int a = alpha ? int(px >> 24) : 255;  // premultiplied: over white adds 255 - a
        const int r = int((px >> 16) & 255) + 255 - a, g = int((px >> 8) & 255) + 255 - a, b = int(px & 255) + 255 - a;
        img.pixels[static_cast<size_t>(y) * img.cols + x] = static_cast<unsigned char>((r + g + b + 1) / 3);
      }
  }
  cairo_surface_destroy(s);
  return img;
}

}  // namespace hatch::test
