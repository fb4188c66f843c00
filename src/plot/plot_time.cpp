// Plot time: trapezoidal speed profiles with GRBL-style junction speeds
// (include/hatch/plot/plot_time.h states the model; docs/plotting.md derives it).
#include "hatch/plot/plot_time.h"

#include <algorithm>
#include <cmath>

namespace hatch {
namespace {

// The points a machine with step `resolution` actually visits: each kept point is
// at least `resolution` from the previous kept one; the last point is always kept
// (replacing the previous kept one when they are closer than that).
std::vector<Vec2> reachablePoints(const std::vector<Vec2>& points, double resolution) {
  std::vector<Vec2> kept;
  if (points.empty()) return kept;
  kept.push_back(points.front());
  for (size_t i = 1; i < points.size(); ++i)
    if ((points[i] - kept.back()).norm() >= resolution) kept.push_back(points[i]);
  if (kept.size() > 1 && (points.back() - kept.back()).norm() > 0) {
    if ((points.back() - kept[kept.size() - 2]).norm() >= resolution) kept.back() = points.back();
  }
  return kept;
}

// Junction speed limit between unit directions `in` and `out` (GRBL planner).
double junctionSpeed(const Vec2& in, const Vec2& out, double vmax, double accel, double delta) {
  const double cosTheta = std::clamp(-in.dot(out), -1.0, 1.0);
  const double sinHalf = std::sqrt(0.5 * (1.0 - cosTheta));
  if (1.0 - sinHalf < 1e-9) return vmax;  // straight on
  return std::min(vmax, std::sqrt(accel * delta * sinHalf / (1.0 - sinHalf)));
}

}  // namespace

PlotTime& PlotTime::operator+=(const PlotTime& o) {
  seconds += o.seconds;
  drawnMm += o.drawnMm;
  travelMm += o.travelMm;
  lifts += o.lifts;
  return *this;
}

double moveSeconds(double length, double v0, double v1, double vmax, double accel) {
  if (length <= 0) return 0;
  const double peakSq = accel * length + 0.5 * (v0 * v0 + v1 * v1);  // speed where the ramps meet
  if (peakSq <= vmax * vmax) return (2.0 * std::sqrt(peakSq) - v0 - v1) / accel;  // triangle
  const double rampLength = (2.0 * vmax * vmax - v0 * v0 - v1 * v1) / (2.0 * accel);
  return (2.0 * vmax - v0 - v1) / accel + (length - rampLength) / vmax;  // trapezoid
}

double polylineSeconds(const std::vector<Vec2>& points, double vmax, double accel, double junctionDeviation,
                       double resolution) {
  const std::vector<Vec2> p = reachablePoints(points, resolution);
  if (p.size() < 2) return 0;
  const size_t n = p.size() - 1;  // segments
  std::vector<double> length(n), v(n + 1, 0.0);
  std::vector<Vec2> dir(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 d = p[i + 1] - p[i];
    length[i] = d.norm();
    dir[i] = d / length[i];
  }
  // Speed limits at vertices: corners, then what the segments allow braking into and accelerating out of
  for (size_t i = 1; i < n; ++i) v[i] = junctionSpeed(dir[i - 1], dir[i], vmax, accel, junctionDeviation);
  for (size_t i = n; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * accel * length[i]));
  for (size_t i = 0; i < n; ++i) v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2.0 * accel * length[i]));
  double seconds = 0;
  for (size_t i = 0; i < n; ++i) seconds += moveSeconds(length[i], v[i], v[i + 1], vmax, accel);
  return seconds;
}

PlotTime estimatePlot(const Layer& layer, double mmPerUnit, const PlotterProfile& plotter) {
  PlotTime t;
  Vec2 pen(0, 0);  // home, mm
  std::vector<Vec2> mm;
  auto travelTo = [&](const Vec2& target) {
    const double d = (target - pen).norm();
    t.travelMm += d;
    if (d >= plotter.resolution) t.seconds += moveSeconds(d, 0, 0, plotter.travelSpeed, plotter.travelAcceleration);
    pen = target;
  };
  for (const Stroke& s : layer.strokes) {
    if (s.points.empty()) continue;
    mm.clear();
    for (const Vec2& q : s.points) mm.push_back(q * mmPerUnit);
    travelTo(mm.front());
    for (size_t i = 1; i < mm.size(); ++i) t.drawnMm += (mm[i] - mm[i - 1]).norm();
    t.seconds += plotter.penLower + plotter.penLift;
    t.seconds += polylineSeconds(mm, plotter.drawSpeed, plotter.drawAcceleration, plotter.junctionDeviation,
                                 plotter.resolution);
    ++t.lifts;
    pen = mm.back();
  }
  travelTo(Vec2(0, 0));
  return t;
}

}  // namespace hatch
