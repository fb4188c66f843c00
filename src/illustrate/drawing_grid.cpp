// Uniform drawing-space grid for the Jobard & Lefer (1997) separation tests.
#include "drawing_grid.h"

#include <algorithm>
#include <cmath>

namespace hatch::detail {

DrawingGrid::DrawingGrid(double width, double height, double cell) {
  cell_ = cell > 0.0 ? cell : 1.0;
  cols_ = std::clamp(static_cast<int>(std::ceil(std::max(width, cell_) / cell_)), 1, 1 << 14);
  rows_ = std::clamp(static_cast<int>(std::ceil(std::max(height, cell_) / cell_)), 1, 1 << 14);
  cell_ = std::max(cell_, std::max(width / cols_, height / rows_));
  inverseCell_ = 1.0 / cell_;
  cells_.resize(static_cast<size_t>(cols_) * rows_);
}

size_t DrawingGrid::index(const Vec2& p) const {
  return static_cast<size_t>(cellOf(p.y(), rows_)) * cols_ + cellOf(p.x(), cols_);
}

void DrawingGrid::insert(const Vec2& p, int line, double arc, double reach) {
  cells_[index(p)].push_back({p, line, static_cast<float>(reach), arc});
}

template <bool kEither>
bool DrawingGrid::nearAny(const Vec2& p, double r, int line, double arc, double arcGap) const {
  const double r2 = r * r;
  const int x0 = cellOf(p.x() - r, cols_), x1 = cellOf(p.x() + r, cols_);
  const int y0 = cellOf(p.y() - r, rows_), y1 = cellOf(p.y() + r, rows_);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (const Entry& e : cells_[static_cast<size_t>(y) * cols_ + x]) {
        const double d2 = (e.p - p).squaredNorm();
        if (d2 >= r2) continue;
        if (kEither && d2 >= static_cast<double>(e.reach) * e.reach) continue;
        if (e.line == line && std::abs(e.arc - arc) < arcGap) continue;
        return true;
      }
  return false;
}

bool DrawingGrid::near(const Vec2& p, double r, int line, double arc, double arcGap) const {
  return nearAny<false>(p, r, line, arc, arcGap);
}

bool DrawingGrid::nearEither(const Vec2& p, double r, int line, double arc, double arcGap) const {
  return nearAny<true>(p, r, line, arc, arcGap);
}

void DrawingGrid::removeLast(int line, const std::vector<Vec2>& points) {
  for (const Vec2& p : points) {
    auto& c = cells_[index(p)];
    while (!c.empty() && c.back().line == line) c.pop_back();
  }
}

}  // namespace hatch::detail
