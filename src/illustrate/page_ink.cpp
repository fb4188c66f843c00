// The page's ink seen from afar, for the lines style's tone (page_ink.h).
#include "page_ink.h"

#include <algorithm>
#include <cmath>

#include "core/gaussian_blur.h"

namespace hatch::detail {
namespace {

// A layer's blurred coverage is kept below full ink so that the paper it leaves,
// 1 - c, never divides by zero when the next family reads it.
constexpr double kMaxCoverage = 0.95;

}  // namespace

PageInk::PageInk(double width, double height, double cell, double blur, const DepthBuffer& depth) {
  cell_ = cell > 0.0 ? cell : 1.0;
  cols_ = std::clamp(static_cast<int>(std::ceil(std::max(width, cell_) / cell_)), 1, 1 << 13);
  rows_ = std::clamp(static_cast<int>(std::ceil(std::max(height, cell_) / cell_)), 1, 1 << 13);
  cell_ = std::max(cell_, std::max(width / cols_, height / rows_));
  sigma_ = std::max(0.5, blur / cell_);
  const size_t n = static_cast<size_t>(cols_) * rows_;
  mask_.assign(n, 0.0f);
  for (int y = 0; y < rows_; ++y)
    for (int x = 0; x < cols_; ++x)
      mask_[static_cast<size_t>(y) * cols_ + x] = depth.triangleAt((x + 0.5) * cell_, (y + 0.5) * cell_) >= 0;
  blurredMask_ = blurred(mask_);
  family_.assign(n, 0.0f);
  coverage_.assign(n, 0.0f);
}

PageInk::Corners PageInk::cornersOf(const Vec2& p) const {
  const double fx = std::clamp(p.x() / cell_ - 0.5, 0.0, cols_ - 1.0);
  const double fy = std::clamp(p.y() / cell_ - 0.5, 0.0, rows_ - 1.0);
  const int x0 = std::min(static_cast<int>(fx), cols_ - 1), y0 = std::min(static_cast<int>(fy), rows_ - 1);
  const int x1 = std::min(x0 + 1, cols_ - 1), y1 = std::min(y0 + 1, rows_ - 1);
  const double tx = fx - x0, ty = fy - y0;
  auto at = [&](int x, int y) { return static_cast<size_t>(y) * cols_ + x; };
  return {{at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1)},
          {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty}};
}

// `area` of ink at p, shared between the four nearest cell centres.
void PageInk::splat(const Vec2& p, double area) {
  const Corners c = cornersOf(p);
  for (int k = 0; k < 4; ++k) family_[c.cell[k]] += static_cast<float>(area * c.weight[k]);
}

void PageInk::add(const Stroke& stroke, double pen) {
  const std::vector<Vec2>& p = stroke.points;
  for (size_t i = 1; i < p.size(); ++i) {
    const double len = (p[i] - p[i - 1]).norm();
    const double w0 = stroke.widths.empty() ? pen : stroke.widths[i - 1];
    const double w1 = stroke.widths.empty() ? pen : stroke.widths[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil(2.0 * len / cell_)));
    for (int k = 0; k < pieces; ++k) {
      const double t = (k + 0.5) / pieces;
      splat(p[i - 1] + t * (p[i] - p[i - 1]), (w0 + t * (w1 - w0)) * len / pieces);
    }
  }
}

// The family's ink as coverage seen from afar: blurred over the model only (normalised by
// the blurred mask, so the paper outside the silhouette does not lighten the rim), 0 off
// it. Clears the family.
std::vector<float> PageInk::seenFamily() {
  const double area = cell_ * cell_;
  for (size_t i = 0; i < family_.size(); ++i) family_[i] = static_cast<float>(family_[i] / area * mask_[i]);
  std::vector<float> seen = blurred(family_);
  for (size_t i = 0; i < seen.size(); ++i) {
    const bool onModel = blurredMask_[i] > 1e-3f && mask_[i] > 0.0f;
    seen[i] = onModel ? seen[i] / blurredMask_[i] : 0.0f;
  }
  discard();
  return seen;
}

void PageInk::settle() {
  const std::vector<float> seen = seenFamily();
  for (size_t i = 0; i < coverage_.size(); ++i) {
    const double c = std::min(kMaxCoverage, static_cast<double>(seen[i]));
    coverage_[i] = static_cast<float>(1.0 - (1.0 - coverage_[i]) * (1.0 - c));
  }
}

void PageInk::settleAlone() { coverage_ = seenFamily(); }

void PageInk::discard() { std::fill(family_.begin(), family_.end(), 0.0f); }

double PageInk::at(const Vec2& xy) const {
  const Corners c = cornersOf(xy);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += c.weight[k] * coverage_[c.cell[k]];
  return sum;
}

// Only over the box of the nonzero cells grown by the kernel's radius (gaussian_blur.h):
// the ink is non-negative, so that is the full blur, bit for bit.
std::vector<float> PageInk::blurred(const std::vector<float>& in) const {
  return gaussianBlur<double>(in, cols_, rows_, sigma_, nonzeroBox(in, cols_, rows_));
}

}  // namespace hatch::detail
