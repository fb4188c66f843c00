// The PNG preview: layer ink colours and the pen-up travel (--preview-travel).
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstring>

#include "hatch/output/write.h"

namespace hatch {
namespace {

struct Rgb {
  int r, g, b;
};

cairo_status_t readFrom(void* closure, unsigned char* data, unsigned int length) {
  auto* s = static_cast<std::pair<const std::string*, size_t>*>(closure);
  if (s->second + length > s->first->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, s->first->data() + s->second, length);
  s->second += length;
  return CAIRO_STATUS_SUCCESS;
}

// The PNG's pixel at (x, y).
Rgb pixel(const std::string& png, int x, int y) {
  std::pair<const std::string*, size_t> src{&png, 0};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(readFrom, &src);
  cairo_surface_flush(s);
  std::uint32_t px;
  std::memcpy(&px, cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s) + 4 * x, 4);
  cairo_surface_destroy(s);
  return {int((px >> 16) & 255), int((px >> 8) & 255), int(px & 255)};
}

// 100 x 100 mm, one red stroke from (20,50) to (80,50): the travel runs home -> (20,50)
// and (80,50) -> home, through (10,25) and (40,25).
Drawing drawing() {
  Drawing d;
  d.width = d.height = 100;
  d.unit = "mm";
  Layer l = makeLayer(LayerRole::Hatch, 1.0);
  l.color = Vec3(1, 0, 0);
  l.strokes.push_back({{{20, 50}, {80, 50}}, {}});
  d.layers = {l};
  return d;
}

TEST(Preview, LayerColourAndTravel) {
  OutputParams options;
  options.dpi = 254;  // ten pixels per mm: the 0.1 mm travel is one pixel wide
  const std::string plain = pngBytes(drawing(), options);
  const Rgb ink = pixel(plain, 500, 500);
  EXPECT_GT(ink.r, 200);
  EXPECT_LT(ink.g, 60);
  EXPECT_LT(ink.b, 60);
  const Rgb paper = pixel(plain, 100, 250);
  EXPECT_EQ(paper.r + paper.g + paper.b, 3 * 255);
  options.previewTravel = true;
  const std::string travel = pngBytes(drawing(), options);
  for (auto [x, y] : {std::pair{100, 250}, std::pair{400, 250}}) {
    const Rgb t = pixel(travel, x, y);
    EXPECT_LT(t.r + t.g + t.b, 3 * 255 - 30) << x << "," << y;  // drawn
    EXPECT_GT(t.r, t.g) << x << "," << y;                       // pinkish
  }
  EXPECT_EQ(pixel(travel, 900, 100).r + pixel(travel, 900, 100).g, 2 * 255);  // nowhere else
}

}  // namespace
}  // namespace hatch
