#pragma once
// Internal to the library (the lines style's page ink, hatch compare's densities): a separable
// Gaussian blur of a row-major cols x rows raster, zero outside it. Kernel cut at 3 sigma
// (at least one cell), normalised to sum 1; `Scalar` is the kernel's and the sums' type (each
// caller's results depend on it bit for bit: float for compare, double for the page ink).

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace hatch::detail {

// Cells x0..x1, y0..y1 (inclusive); empty when x1 < x0.
struct CellBox {
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
};

// The box of the raster's nonzero cells (empty when all are zero).
inline CellBox nonzeroBox(const std::vector<float>& in, int cols, int rows) {
  CellBox b{cols, -1, rows, -1};
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      if (in[static_cast<size_t>(y) * cols + x] != 0.0f)
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
  return b;
}

// `sigma` in cells. With `box`, only the cells of `in` inside it are read (the others are
// taken as zero) and only the box grown by the kernel's radius is written: for a box that
// holds every nonzero cell of a non-negative raster that is the full blur, bit for bit
// (the sums skip only zero terms). Without it, the whole raster.
template <typename Scalar>
std::vector<float> gaussianBlur(const std::vector<float>& in, int cols, int rows, double sigma,
                                std::optional<CellBox> box = std::nullopt) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<Scalar> k(2 * static_cast<size_t>(r) + 1);
  double sum = 0.0;
  for (int i = -r; i <= r; ++i)
    sum += k[static_cast<size_t>(i + r)] = static_cast<Scalar>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (Scalar& v : k) v = static_cast<Scalar>(v / sum);
  const CellBox b = box.value_or(CellBox{0, cols - 1, 0, rows - 1});
  std::vector<float> tmp(in.size(), 0.0f), out(in.size(), 0.0f);
  if (b.x1 < b.x0 || b.y1 < b.y0) return out;
  const int xa = std::max(0, b.x0 - r), xb = std::min(cols - 1, b.x1 + r);
  // Rows first (inside the box's rows), then columns.
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = xa; x <= xb; ++x) {
      Scalar acc = 0;
      for (int i = std::max(-r, b.x0 - x); i <= std::min(r, b.x1 - x); ++i)
        acc += k[static_cast<size_t>(i + r)] * in[static_cast<size_t>(y) * cols + x + i];
      tmp[static_cast<size_t>(y) * cols + x] = static_cast<float>(acc);
    }
  for (int y = std::max(0, b.y0 - r); y <= std::min(rows - 1, b.y1 + r); ++y)
    for (int x = xa; x <= xb; ++x) {
      Scalar acc = 0;
      for (int i = std::max(-r, b.y0 - y); i <= std::min(r, b.y1 - y); ++i)
        acc += k[static_cast<size_t>(i + r)] * tmp[static_cast<size_t>(y + i) * cols + x];
      out[static_cast<size_t>(y) * cols + x] = static_cast<float>(acc);
    }
  return out;
}

}  // namespace hatch::detail
