// Plot time on cases known in closed form: a long line (accelerate, cruise,
// decelerate), a short one (triangle), a square (90 degree junctions), N dots
// (lifts dominate), and the AxiDraw guide's stipple example as a sanity check.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hatch/plot/plot_time.h"

namespace hatch {
namespace {

PlotterProfile machine() {
  PlotterProfile p;
  p.name = "test";
  p.drawSpeed = 50;
  p.travelSpeed = 150;
  p.drawAcceleration = 800;
  p.travelAcceleration = 1200;
  p.junctionDeviation = 0.05;
  p.penLift = 0.13;
  p.penLower = 0.15;
  p.envelopeWidth = 300;
  p.envelopeHeight = 218;
  p.resolution = 0.01;
  return p;
}

Layer layerOf(std::vector<std::vector<Vec2>> strokes) {
  Layer layer;
  for (auto& points : strokes) layer.strokes.push_back({std::move(points), {}});
  return layer;
}

// Rest to rest over L at top speed v, acceleration a, when L > v^2 / a.
double trapezoid(double L, double v, double a) { return L / v + v / a; }
// Rest to rest over L when L <= v^2 / a: accelerate half way, brake the other half.
double triangle(double L, double a) { return 2.0 * std::sqrt(L / a); }

TEST(PlotTime, LongLineAcceleratesCruisesAndDecelerates) {
  const PlotterProfile m = machine();
  const double L = 200;  // ramps take v^2/a = 3.1 mm
  ASSERT_GT(L, m.drawSpeed * m.drawSpeed / m.drawAcceleration);
  EXPECT_NEAR(polylineSeconds({{0, 0}, {L, 0}}, m.drawSpeed, m.drawAcceleration, m.junctionDeviation, m.resolution),
              trapezoid(L, m.drawSpeed, m.drawAcceleration), 1e-12);
  // Many collinear points: no corner slows it
  std::vector<Vec2> dense;
  for (int i = 0; i <= 400; ++i) dense.push_back({0.5 * i, 0});
  EXPECT_NEAR(polylineSeconds(dense, m.drawSpeed, m.drawAcceleration, m.junctionDeviation, m.resolution),
              trapezoid(L, m.drawSpeed, m.drawAcceleration), 1e-9);
}

TEST(PlotTime, ShortLineNeverReachesCruise) {
  const PlotterProfile m = machine();
  const double L = 2.0;  // < v^2 / a = 3.125 mm
  const double t = polylineSeconds({{5, 5}, {5 + L, 5}}, m.drawSpeed, m.drawAcceleration, 0.05, 0.01);
  EXPECT_NEAR(t, triangle(L, m.drawAcceleration), 1e-12);
  EXPECT_GT(t, L / m.drawSpeed);  // slower than at top speed all the way
  // Exactly at the boundary both formulas agree
  const double Lb = m.drawSpeed * m.drawSpeed / m.drawAcceleration;
  EXPECT_NEAR(moveSeconds(Lb, 0, 0, m.drawSpeed, m.drawAcceleration), triangle(Lb, m.drawAcceleration), 1e-12);
  EXPECT_NEAR(moveSeconds(Lb, 0, 0, m.drawSpeed, m.drawAcceleration), trapezoid(Lb, m.drawSpeed, m.drawAcceleration),
              1e-12);
}

TEST(PlotTime, SquareSlowsAtEachRightAngle) {
  const PlotterProfile m = machine();
  const double s = 40, a = m.drawAcceleration, v = m.drawSpeed;
  // GRBL junction speed at 90 degrees: sin(45) / (1 - sin(45)) = 1 + sqrt(2)
  const double vj = std::sqrt(a * m.junctionDeviation * (1.0 + std::sqrt(2.0)));
  ASSERT_LT(vj, v);
  // A side entered at vin and left at vout, long enough to cruise
  auto side = [&](double vin, double vout) {
    return (v - vin) / a + (v - vout) / a + (s - (2 * v * v - vin * vin - vout * vout) / (2 * a)) / v;
  };
  const double expected = side(0, vj) + 2 * side(vj, vj) + side(vj, 0);
  const std::vector<Vec2> square = {{10, 10}, {10 + s, 10}, {10 + s, 10 + s}, {10, 10 + s}, {10, 10}};
  EXPECT_NEAR(polylineSeconds(square, v, a, m.junctionDeviation, m.resolution), expected, 1e-9);
  // Slower than a straight line of the same length, faster than stopping at every corner
  EXPECT_GT(expected, trapezoid(4 * s, v, a));
  EXPECT_LT(expected, 4 * trapezoid(s, v, a));
  // The whole layer: travel home -> corner -> home, one lift
  const PlotTime t = estimatePlot(layerOf({square}), 1.0, m);
  const double home = std::hypot(10.0, 10.0);
  EXPECT_EQ(t.lifts, 1u);
  EXPECT_NEAR(t.drawnMm, 4 * s, 1e-9);
  EXPECT_NEAR(t.travelMm, 2 * home, 1e-9);
  EXPECT_NEAR(t.seconds, expected + m.penLift + m.penLower + 2 * moveSeconds(home, 0, 0, m.travelSpeed,
                                                                               m.travelAcceleration), 1e-9);
}

TEST(PlotTime, ReversalStopsAndJunctionsNeverExceedTopSpeed) {
  const PlotterProfile m = machine();
  // Out and back: the pen stops at the far end, as two separate lines would
  const double t = polylineSeconds({{0, 0}, {100, 0}, {0, 0}}, m.drawSpeed, m.drawAcceleration, 0.05, 0.01);
  EXPECT_NEAR(t, 2 * trapezoid(100, m.drawSpeed, m.drawAcceleration), 1e-9);
  // A huge junction deviation cannot push a corner past the top speed
  const double loose = polylineSeconds({{0, 0}, {100, 0}, {100, 100}}, m.drawSpeed, m.drawAcceleration, 1e6, 0.01);
  EXPECT_NEAR(loose, trapezoid(200, m.drawSpeed, m.drawAcceleration), 1e-9);
}

TEST(PlotTime, DotsAreLiftsAndTravel) {
  const PlotterProfile m = machine();
  const int n = 50;
  const double d = 2.0;  // dot spacing, triangular travel moves
  std::vector<std::vector<Vec2>> dots;
  for (int i = 1; i <= n; ++i) dots.push_back({{d * i, 0}, {d * i, 0}});
  const PlotTime t = estimatePlot(layerOf(dots), 1.0, m);
  const double back = n * d;
  const double expected = n * (m.penLift + m.penLower) + n * triangle(d, m.travelAcceleration) +
                          moveSeconds(back, 0, 0, m.travelSpeed, m.travelAcceleration);
  EXPECT_EQ(t.lifts, static_cast<size_t>(n));
  EXPECT_EQ(t.drawnMm, 0.0);
  EXPECT_NEAR(t.travelMm, 2 * back, 1e-9);
  EXPECT_NEAR(t.seconds, expected, 1e-9);
  EXPECT_GT(n * (m.penLift + m.penLower), 0.5 * t.seconds);  // lifts dominate
}

TEST(PlotTime, DrawingUnitsAreConvertedAndSubResolutionMotionIsSkipped) {
  const PlotterProfile m = machine();
  const Layer px = layerOf({{{0, 0}, {96, 0}}});  // one inch in px
  const PlotTime t = estimatePlot(px, 25.4 / 96.0, m);
  EXPECT_NEAR(t.drawnMm, 25.4, 1e-9);
  // A jitter below the resolution costs no time
  EXPECT_NEAR(polylineSeconds({{0, 0}, {50, 0}, {50.001, 0.001}, {100, 0}}, 50, 800, 0.05, 0.01),
              trapezoid(100, 50, 800), 1e-6);
  PlotTime sum = t;
  sum += t;
  EXPECT_EQ(sum.lifts, 2u);
  EXPECT_NEAR(sum.seconds, 2 * t.seconds, 1e-12);
}

// The AxiDraw guide (v5.5, section 10, "Plot optimization") plots 2,000 stipples: 16.26 m
// of ink, 19:03 with 10.96 m of pen-up travel (ordered), 37:14 with 253.35 m (unordered).
// Stipples as small circles of the same total ink, travel of the same lengths, on the
// axidraw-v3 profile's figures (driver 3.9 defaults). Measured: ordered 1303 s (+14%),
// unordered 2972 s (+33%). The guide's extra 242 m of travel took 1091 s, 222 mm/s on
// average, above this profile's 150.6 mm/s pen-up top speed: the guide's plot ran
// faster pen-up moves than today's default (docs/plotting.md). Checked: the ordered
// time within 20%, the unordered within 35%, the ratio about two; and the difference,
// which is pen-up travel only, within 10% of the guide's at the driver's low-resolution
// pen-up speed (75% of speed_lim_xy_lr 15 in/s over 110 = 259.7 mm/s): 1153 s.
TEST(PlotTime, AxiDrawGuideStippleExample) {
  PlotterProfile m = machine();
  m.drawSpeed = 50.22, m.travelSpeed = 150.6, m.drawAcceleration = 762, m.travelAcceleration = 1143;
  m.junctionDeviation = 0.0508, m.penLift = 0.131, m.penLower = 0.146, m.resolution = 0.00884;
  const int n = 2000, sides = 16;
  const double r = 16260.0 / n / (2 * sides * std::sin(M_PI / sides));  // circle of 8.13 mm of ink
  auto plot = [&](double hop) {  // every dot one `hop` from the last, back and forth
    std::vector<std::vector<Vec2>> dots;
    for (int i = 0; i < n; ++i) {
      const Vec2 c(10 + hop * (i % 2), 10);
      std::vector<Vec2> circle;
      for (int k = 0; k <= sides; ++k)
        circle.push_back(c + r * Vec2(std::cos(2 * M_PI * k / sides), std::sin(2 * M_PI * k / sides)));
      dots.push_back(circle);
    }
    return estimatePlot(layerOf(dots), 1.0, m);
  };
  const PlotTime ordered = plot(10960.0 / n), unordered = plot(253350.0 / n);
  EXPECT_NEAR(ordered.drawnMm, 16260, 1);
  EXPECT_NEAR(ordered.seconds, 19 * 60 + 3, 0.2 * (19 * 60 + 3));
  EXPECT_NEAR(unordered.seconds, 37 * 60 + 14, 0.35 * (37 * 60 + 14));
  EXPECT_NEAR(unordered.seconds / ordered.seconds, (37 * 60 + 14) / (19.0 * 60 + 3), 0.6);
  std::printf("guide example: ordered %.0f s (guide 1143 s), unordered %.0f s (guide 2234 s)\n", ordered.seconds,
              unordered.seconds);
  m.travelSpeed = 259.7;
  const double travelOnly = plot(253350.0 / n).seconds - plot(10960.0 / n).seconds;
  EXPECT_NEAR(travelOnly, (37 * 60 + 14) - (19 * 60 + 3), 0.1 * ((37 * 60 + 14) - (19 * 60 + 3)));
}

}  // namespace
}  // namespace hatch
