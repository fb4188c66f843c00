#pragma once
// Reading back a PNG that hatch wrote (a drawing or --tone-out), in a test.

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace hatch::test {

struct Rgb {
  int r, g, b;
};

// Pixels of a PNG file, rows top to bottom.
inline std::vector<std::vector<Rgb>> readPng(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  std::vector<std::vector<Rgb>> rows(static_cast<size_t>(h), std::vector<Rgb>(static_cast<size_t>(w)));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t px;
      std::memcpy(&px, cairo_image_surface_get_data(s) + y * stride + 4 * x, 4);
      rows[y][x] = {int((px >> 16) & 255), int((px >> 8) & 255), int(px & 255)};
    }
  cairo_surface_destroy(s);
  return rows;
}

}  // namespace hatch::test
