// Path optimisation: ink preserved, travel reduced, merging, dropping, determinism, speed.
#include "hatch/draw/paths.h"

#include "hatch/core/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <random>

namespace hatch {
namespace {

Stroke line(Vec2 a, Vec2 b) { return Stroke{{a, b}, {}}; }

double lengthOf(const Stroke& s) {
  double l = 0;
  for (size_t i = 1; i < s.points.size(); ++i) l += (s.points[i] - s.points[i - 1]).norm();
  return l;
}

// A wavy open polyline of n points (a sine along x), length well above 1.
std::vector<Vec2> wave(int n) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double x = 0.1 * i;
    p.emplace_back(x + 5.0, 20.0 + 3.0 * std::sin(x));
  }
  return p;
}

// Cuts `poly` into `pieces` strokes sharing their cut points, reverses every other
// piece and shuffles them.
std::vector<Stroke> cutAndShuffle(const std::vector<Vec2>& poly, int pieces, unsigned seed) {
  std::vector<Stroke> out;
  const size_t n = poly.size();
  for (int k = 0; k < pieces; ++k) {
    const size_t a = k * (n - 1) / pieces, b = (k + 1) * (n - 1) / pieces;
    Stroke s;
    s.points.assign(poly.begin() + static_cast<long>(a), poly.begin() + static_cast<long>(b) + 1);
    if (k % 2 == 1) std::reverse(s.points.begin(), s.points.end());
    out.push_back(s);
  }
  std::mt19937 rng(seed);
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

// rows x cols horizontal segments of length 0.8 on a unit grid, shuffled, random direction.
Layer shuffledGrid(int rows, int cols, unsigned seed) {
  Layer layer = makeLayer(LayerRole::Hatch, 0.3);
  std::mt19937 rng(seed);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      Stroke s = line(Vec2(c + 0.1, r + 0.5), Vec2(c + 0.9, r + 0.5));
      if (rng() % 2) std::reverse(s.points.begin(), s.points.end());
      layer.strokes.push_back(s);
    }
  std::shuffle(layer.strokes.begin(), layer.strokes.end(), rng);
  return layer;
}

TEST(Paths, EmptyLayerStaysEmpty) {
  Layer layer = makeLayer(LayerRole::Outline, 0.35);
  optimizePaths(layer, PathParams{});
  EXPECT_TRUE(layer.strokes.empty());
  const PathStats st = measurePaths(layer);
  EXPECT_EQ(st.strokes, 0u);
  EXPECT_EQ(st.ink, 0.0);
  EXPECT_EQ(st.travel, 0.0);
}

TEST(Paths, NonFinitePointsThrowAndLeaveTheLayerAlone) {
  Layer layer = makeLayer(LayerRole::Hatch, 0.3);
  layer.strokes = {line({0, 0}, {1, 0}), line({2, 0}, {std::nan(""), 1})};
  try {
    optimizePaths(layer, PathParams{});
    FAIL() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Runtime);
  }
  EXPECT_EQ(layer.strokes.size(), 2u);
  EXPECT_EQ(layer.strokes[0].points.size(), 2u);
}

TEST(Paths, MeasureCountsInkAndTravelFromOrigin) {
  Layer layer;
  layer.strokes = {line({0, 0}, {3, 4}), Stroke{{{6, 8}, {6, 9}, {7, 9}}, {}}};
  const PathStats st = measurePaths(layer);
  EXPECT_EQ(st.strokes, 2u);
  EXPECT_NEAR(st.ink, 5.0 + 2.0, 1e-12);
  EXPECT_NEAR(st.travel, 0.0 + 5.0, 1e-12);  // (0,0)->(0,0), then (3,4)->(6,8)
}

TEST(Paths, MergeRejoinsPolylineCutIntoReversedPieces) {
  const std::vector<Vec2> poly = wave(301);
  const double original = lengthOf(Stroke{poly, {}});
  for (const int pieces : {2, 7, 30}) {
    Layer layer = makeLayer(LayerRole::Outline, 0.35);
    layer.strokes = cutAndShuffle(poly, pieces, 11u + pieces);
    PathParams params;
    params.mergeTolerance = 1e-6;
    optimizePaths(layer, params);
    ASSERT_EQ(layer.strokes.size(), 1u) << pieces << " pieces";
    const Stroke& s = layer.strokes[0];
    ASSERT_EQ(s.points.size(), poly.size()) << "joint points must be stored once";
    EXPECT_NEAR(lengthOf(s), original, 1e-9);
    // The merged stroke is the original polyline, forwards or backwards
    const bool forward = s.points.front() == poly.front();
    for (size_t i = 0; i < poly.size(); ++i)
      ASSERT_EQ(s.points[i], forward ? poly[i] : poly[poly.size() - 1 - i]) << "point " << i;
    EXPECT_TRUE(s.widths.empty());
  }
}

TEST(Paths, MergeBridgesGapsWithinToleranceOnly) {
  // Three collinear unit segments with 0.01 gaps; one far segment with a 0.2 gap
  Layer layer = makeLayer(LayerRole::Outline, 0.35);
  layer.strokes = {line({0, 0}, {1, 0}), line({2.01, 0}, {1.01, 0}), line({2.02, 0}, {3.02, 0}),
                   line({3.22, 0}, {4.22, 0})};
  const double before = measurePaths(layer).ink;
  PathParams params;
  params.mergeTolerance = 0.05;
  optimizePaths(layer, params);
  ASSERT_EQ(layer.strokes.size(), 2u);
  const PathStats after = measurePaths(layer);
  // Two joints bridged: ink grows by exactly the two gaps
  EXPECT_NEAR(after.ink, before + 0.02, 1e-9);
  std::vector<size_t> sizes = {layer.strokes[0].points.size(), layer.strokes[1].points.size()};
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes[0], 2u);
  EXPECT_EQ(sizes[1], 6u);
}

TEST(Paths, MergeKeepsPerPointWidthsConsistent) {
  Layer layer = makeLayer(LayerRole::Hatch, 0.25);
  Stroke tapered{{{0, 0}, {1, 0}, {2, 0}}, {0.1, 0.5, 0.9}};
  Stroke plain{{{4, 0}, {3, 0}, {2, 0}}, {}};  // reversed, meets tapered's end
  layer.strokes = {plain, tapered};
  optimizePaths(layer, PathParams{});
  ASSERT_EQ(layer.strokes.size(), 1u);
  const Stroke& s = layer.strokes[0];
  ASSERT_EQ(s.points.size(), 5u);
  ASSERT_EQ(s.widths.size(), s.points.size());
  for (size_t i = 0; i < s.points.size(); ++i) {
    const double x = s.points[i].x();
    const double expected = x <= 2.0 ? 0.1 + 0.4 * x : 0.25;
    if (x == 2.0) {
      EXPECT_TRUE(s.widths[i] == 0.9 || s.widths[i] == 0.25) << s.widths[i];
    } else {
      EXPECT_NEAR(s.widths[i], expected, 1e-12) << "x = " << x;
    }
  }
}

TEST(Paths, MinLengthDropsShortStrokesAfterMerging) {
  Layer layer = makeLayer(LayerRole::Hatch, 0.3);
  layer.strokes = {line({0, 0}, {0.1, 0}),   line({10, 0}, {10.3, 0}), line({20, 0}, {20.6, 0}),
                   line({30, 0}, {31, 0}),    line({40, 0}, {40.3, 0}), line({40.3, 0}, {40.6, 0}),
                   Stroke{{{50, 0}}, {}}};  // a single point: no ink, always dropped
  PathParams params;
  params.minLength = 0.5;
  params.mergeTolerance = 1e-9;
  optimizePaths(layer, params);
  const PathStats st = measurePaths(layer);
  EXPECT_EQ(st.strokes, 3u);  // 0.6, 1.0 and the two 0.3 pieces merged into 0.6
  EXPECT_NEAR(st.ink, 0.6 + 1.0 + 0.6, 1e-9);
  for (const Stroke& s : layer.strokes) EXPECT_GE(lengthOf(s), 0.5 - 1e-12);
}

// A regular polygon with n vertices, open: the last vertex stops short of the first
// by `gap` along the perimeter's last edge.
Stroke ring(Vec2 c, double r, int n, double startAngle, double gap) {
  Stroke s;
  for (int i = 0; i < n; ++i) {
    const double a = startAngle + 2 * std::numbers::pi * i / n;
    s.points.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  const Vec2 first = s.points.front(), last = s.points.back();
  s.points.push_back(first + (last - first).normalized() * gap);
  return s;
}

TEST(Paths, LoopsAreClosedAndStartWhereThePenArrives) {
  std::mt19937 rng(9u);
  std::uniform_real_distribution<double> u(10.0, 190.0), angle(0.0, 6.28);
  Layer layer = makeLayer(LayerRole::Outline, 0.5);
  for (int i = 0; i < 60; ++i) layer.strokes.push_back(ring(Vec2(u(rng), u(rng)), 3.0, 48, angle(rng), 0.01));
  for (int i = 0; i < 60; ++i) {
    const Vec2 a(u(rng), u(rng));
    layer.strokes.push_back(line(a, a + Vec2(4, 1)));
  }
  const PathStats before = measurePaths(layer);
  PathParams params;
  params.mergeTolerance = 0.05;
  optimizePaths(layer, params);
  const PathStats after = measurePaths(layer);
  ASSERT_EQ(after.strokes, 120u);
  // Each ring closed exactly: its 0.01 gap became ink
  EXPECT_NEAR(after.ink, before.ink + 60 * 0.01, 1e-9);
  int closed = 0;
  Vec2 at = Vec2::Zero();
  for (size_t k = 0; k < layer.strokes.size(); ++k) {
    const Stroke& s = layer.strokes[k];
    if (s.points.front() == s.points.back()) {
      ++closed;
      // No other vertex gives a shorter jump in plus jump out
      const Vec2* next = k + 1 < layer.strokes.size() ? &layer.strokes[k + 1].points.front() : nullptr;
      const auto cost = [&](const Vec2& p) { return (p - at).norm() + (next ? (p - *next).norm() : 0.0); };
      for (const Vec2& p : s.points) EXPECT_GE(cost(p), cost(s.points.front()) - 1e-9) << "loop " << k;
    }
    at = s.points.back();
  }
  EXPECT_EQ(closed, 60);
  std::printf("[ paths ] 60 rings + 60 lines: travel %.1f -> %.1f\n", before.travel, after.travel);
  EXPECT_LT(after.travel, 0.15 * before.travel);
}

TEST(Paths, ShuffledGridTravelDropsToNearLowerBound) {
  Layer layer = shuffledGrid(100, 100, 7u);
  const PathStats before = measurePaths(layer);
  PathParams params;
  params.mergeTolerance = 0.05;  // grid gaps are 0.2: nothing merges
  Layer greedy = layer;
  PathParams greedyParams = params;
  greedyParams.improvePasses = 0;
  optimizePaths(greedy, greedyParams);
  optimizePaths(layer, params);
  const PathStats g = measurePaths(greedy), after = measurePaths(layer);
  // Every stroke after the first needs a jump of at least the 0.2 gap
  const double lowerBound = 0.2 * (before.strokes - 1);
  std::printf("[ paths ] grid 100x100: travel before %.1f, greedy %.1f, greedy+2opt %.1f (lower bound %.1f), "
              "ink %.3f -> %.3f\n",
              before.travel, g.travel, after.travel, lowerBound, before.ink, after.ink);
  EXPECT_EQ(after.strokes, before.strokes);
  EXPECT_NEAR(after.ink, before.ink, 1e-6);
  EXPECT_LE(after.travel, g.travel + 1e-9);
  EXPECT_LT(after.travel, 0.01 * before.travel);
  EXPECT_LT(after.travel, 1.6 * lowerBound);
}

// Canonical key of a stroke regardless of direction, for multiset comparison.
std::vector<double> strokeKey(const Stroke& s) {
  std::vector<Vec2> p = s.points;
  if (std::lexicographical_compare(p.back().data(), p.back().data() + 2, p.front().data(), p.front().data() + 2))
    std::reverse(p.begin(), p.end());
  std::vector<double> k;
  for (const Vec2& v : p) k.insert(k.end(), {v.x(), v.y()});
  return k;
}

TEST(Paths, OrderingIsAPermutationWithReversalAndDeterministic) {
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> u(0.0, 200.0), d(-2.0, 2.0);
  Layer layer = makeLayer(LayerRole::Cross, 0.3);
  for (int i = 0; i < 3000; ++i) {
    const Vec2 a(u(rng), u(rng));
    layer.strokes.push_back(Stroke{{a, a + Vec2(d(rng), d(rng)), a + Vec2(d(rng), d(rng))}, {0.1, 0.2, 0.3}});
  }
  PathParams params;
  params.mergeTolerance = -1;  // no merging: output must be the same strokes
  Layer a = layer, b = layer;
  optimizePaths(a, params);
  optimizePaths(b, params);
  ASSERT_EQ(a.strokes.size(), layer.strokes.size());
  for (size_t i = 0; i < a.strokes.size(); ++i) {
    ASSERT_EQ(a.strokes[i].points, b.strokes[i].points) << "not deterministic at " << i;
    ASSERT_EQ(a.strokes[i].widths, b.strokes[i].widths);
    // widths travel with their points when a stroke is reversed
    const bool reversed = a.strokes[i].widths.front() > a.strokes[i].widths.back();
    EXPECT_EQ(a.strokes[i].widths.front(), reversed ? 0.3 : 0.1);
  }
  std::vector<std::vector<double>> in, out;
  for (const Stroke& s : layer.strokes) in.push_back(strokeKey(s));
  for (const Stroke& s : a.strokes) out.push_back(strokeKey(s));
  std::sort(in.begin(), in.end());
  std::sort(out.begin(), out.end());
  EXPECT_EQ(in, out);
  const PathStats before = measurePaths(layer), after = measurePaths(a);
  // More improvement passes never travel more (each 2-opt / Or-opt move is a gain)
  double previous = before.travel;
  std::printf("[ paths ] 3000 random strokes: travel %.1f", before.travel);
  for (const int passes : {0, 1, 2, 4, 8}) {
    Layer c = layer;
    PathParams p = params;
    p.improvePasses = passes;
    optimizePaths(c, p);
    const double travel = measurePaths(c).travel;
    std::printf(" -> %.1f (%d passes)", travel, passes);
    EXPECT_LE(travel, previous + 1e-9) << passes << " passes";
    previous = travel;
  }
  std::printf("\n");
  EXPECT_LT(after.travel, 0.1 * before.travel);
}

TEST(Paths, OrderingNeverMakesAGoodOrderWorse) {
  // Greedy from the origin is trapped by this line of dots: 0 -> 1 -> 3 -> -1.5
  // travels 7.5, the given order 0 -> -1.5 -> 1 -> 3 only 6.
  Layer dots = makeLayer(LayerRole::Hatch, 0.3);
  for (const double x : {-1.5, 1.0, 3.0}) dots.strokes.push_back(line({x, 0}, {x, 0.001}));
  const double given = measurePaths(dots).travel;
  PathParams greedyOnly;
  greedyOnly.improvePasses = 0;
  optimizePaths(dots, greedyOnly);
  EXPECT_LE(measurePaths(dots).travel, given + 1e-12);
  EXPECT_LE(measurePaths(dots).travel, 6.0 + 0.002);  // not greedy's 7.5
  // An optimised layer optimised again never gets worse (random instances)
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 50.0);
    Layer layer = makeLayer(LayerRole::Hatch, 0.3);
    for (int i = 0; i < 40; ++i) {
      const Vec2 a(u(rng), u(rng));
      layer.strokes.push_back(line(a, a + Vec2(1, 0.5)));
    }
    optimizePaths(layer, PathParams{});
    const double once = measurePaths(layer).travel;
    optimizePaths(layer, greedyOnly);
    EXPECT_LE(measurePaths(layer).travel, once + 1e-9) << "seed " << seed;
  }
}

TEST(Paths, DegenerateInputsStayCorrect) {
  // 20k copies of one segment: every endpoint coincides with 20k others
  Layer same = makeLayer(LayerRole::Hatch, 0.3);
  for (int i = 0; i < 20000; ++i) same.strokes.push_back(line({0, 0}, {1, 0}));
  const std::clock_t c0 = std::clock();
  optimizePaths(same, PathParams{});
  const double seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("[ paths ] 20k coincident strokes: %.3f s CPU\n", seconds);
  // Speed is printed, never asserted (shared, noisy machine): scripts/bench.sh measures it.
  const PathStats st = measurePaths(same);
  EXPECT_NEAR(st.ink, 20000.0, 1e-6);
  EXPECT_EQ(st.travel, 0.0);  // one zig-zag chain starting at the origin
  // Zero-length strokes (pen dots) are kept unless minLength asks otherwise
  Layer dots = makeLayer(LayerRole::Hatch, 0.3);
  for (int i = 0; i < 100; ++i) dots.strokes.push_back(line({i * 1.0, 5}, {i * 1.0, 5}));
  optimizePaths(dots, PathParams{});
  EXPECT_EQ(dots.strokes.size(), 100u);
  EXPECT_NEAR(measurePaths(dots).travel, std::hypot(0.0, 5.0) + 99.0, 1e-9);
  PathParams noDots;
  noDots.minLength = 1e-9;
  optimizePaths(dots, noDots);
  EXPECT_TRUE(dots.strokes.empty());
}

TEST(Paths, HundredThousandStrokesTravelUnderTwoPercentInkKept) {
  // Hatch-like: 100k short parallel segments over a 300 x 300 page, shuffled
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> u(0.0, 300.0), len(0.5, 3.0);
  Layer layer = makeLayer(LayerRole::Hatch, 0.3);
  for (int i = 0; i < 100000; ++i) {
    const Vec2 a(u(rng), u(rng));
    const double t = std::numbers::pi / 4;
    layer.strokes.push_back(line(a, a + len(rng) * Vec2(std::cos(t), std::sin(t))));
  }
  const PathStats before = measurePaths(layer);
  // CPU time of this single-threaded call, best of three: the build machine is
  // shared (load 7 on 2 cores while measured), which inflates even CPU time
  double seconds = 1e9, wall = 1e9;
  Layer optimised;
  for (int run = 0; run < 3; ++run) {
    Layer copy = layer;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    optimizePaths(copy, PathParams{});
    seconds = std::min(seconds, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    wall = std::min(wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (run > 0) {
      ASSERT_EQ(copy.strokes.size(), optimised.strokes.size());
    }
    optimised = std::move(copy);
  }
  layer = std::move(optimised);
  const PathStats after = measurePaths(layer);
  std::printf(
      "[ paths ] 100k strokes: %.3f s CPU (%.3f s wall), strokes %zu -> %zu, travel %.0f -> %.0f, ink %.1f -> %.1f\n",
      seconds, wall, before.strokes, after.strokes, before.travel, after.travel, before.ink, after.ink);
  // Speed is printed, never asserted (shared, noisy machine): scripts/bench.sh measures it.
  EXPECT_LT(after.travel, 0.02 * before.travel);
  // Merging only bridges gaps below the tolerance: ink changes by < tol per joint
  EXPECT_GE(after.ink, before.ink - 1e-6);
  EXPECT_LE(after.ink, before.ink + 0.05 * static_cast<double>(before.strokes - after.strokes) + 1e-6);
}

}  // namespace
}  // namespace hatch
