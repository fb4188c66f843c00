#pragma once
// A uniform grid over the drawing holding the samples of the hatching lines traced
// so far, for the Jobard & Lefer (1997) distance tests. Internal to illustrate.
// Coordinates and distances are drawing units; points outside the drawing fall in
// the border cells. Queries are exact (every sample within the radius is seen).

#include <algorithm>
#include <vector>

#include "hatch/core/types.h"

namespace hatch::detail {

class DrawingGrid {
 public:
  DrawingGrid(double width, double height, double cell);

  // `reach`: how close the sample lets other lines come (its line's d_test there; nearEither).
  void insert(const Vec2& p, int line, double arc, double reach = 0.0);
  // Some sample closer than r to p, ignoring the samples of `line` whose arc length
  // differs from `arc` by less than `arcGap` (a line's own recent samples).
  bool near(const Vec2& p, double r, int line, double arc, double arcGap) const;
  // The same, a sample counting only when also closer than its own reach: two lines keep
  // the smaller of their two d_test apart, so a line entering a denser region runs on up
  // to the denser lines' spacing instead of stopping at its own and leaving a white band.
  bool nearEither(const Vec2& p, double r, int line, double arc, double arcGap) const;
  // Removes the samples of `line` inserted at `points`; `line` must be the last line
  // inserted (its samples are then the tails of their cells).
  void removeLast(int line, const std::vector<Vec2>& points);

 private:
  struct Entry {
    Vec2 p;
    int line;
    float reach;
    double arc;
  };
  // Monotone in v, so a query's cell range holds every sample within its radius.
  int cellOf(double v, int n) const {
    if (!(v > 0.0)) return 0;  // also NaN
    return std::min(n - 1, static_cast<int>(v * inverseCell_));
  }
  size_t index(const Vec2& p) const;
  template <bool kEither>
  bool nearAny(const Vec2& p, double r, int line, double arc, double arcGap) const;

  int cols_ = 1, rows_ = 1;
  double cell_ = 1.0, inverseCell_ = 1.0;
  std::vector<std::vector<Entry>> cells_;
};

}  // namespace hatch::detail
