// Ink budgets: consecutive parts, none over the budget, strokes whole where they fit.

#include <gtest/gtest.h>

#include <random>

#include "hatch/core/error.h"
#include "hatch/plot/split_ink.h"

namespace hatch {
namespace {

double ink(const Stroke& s) {
  double l = 0;
  for (size_t i = 1; i < s.points.size(); ++i) l += (s.points[i] - s.points[i - 1]).norm();
  return l;
}
double ink(const Layer& layer) {
  double l = 0;
  for (const Stroke& s : layer.strokes) l += ink(s);
  return l;
}

Layer randomLayer(int strokes, unsigned seed) {
  Layer layer = makeLayer(LayerRole::Hatch, 0.3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 100);
  for (int i = 0; i < strokes; ++i) {
    Stroke s;
    for (int k = 0; k < 4; ++k) s.points.push_back({u(rng), u(rng)});
    layer.strokes.push_back(s);
  }
  return layer;
}

TEST(SplitInk, PartsAreConsecutiveNamedAndWithinBudget) {
  Drawing d;
  d.layers.push_back(makeLayer(LayerRole::Outline, 0.3));
  d.layers[0].strokes.push_back({{{0, 0}, {10, 0}}, {}});
  d.layers.push_back(randomLayer(200, 7));
  const Layer original = d.layers[1];
  const double budget = 2000;
  splitInk(d, budget);
  ASSERT_GT(d.layers.size(), 3u);
  EXPECT_EQ(layerLabel(d.layers[0]), "1 outline");  // within budget: unchanged
  const size_t parts = d.layers.size() - 1;
  std::vector<Stroke> joined;
  for (size_t i = 1; i < d.layers.size(); ++i) {
    const Layer& part = d.layers[i];
    EXPECT_EQ(layerLabel(part), "2 hatch (" + partLetters(i - 1) + " of " + partLetters(parts - 1) + ")");
    EXPECT_EQ(part.pen, 2);
    // The label's only digits are the pen's (vpype reads every digit as the layer number)
    std::string digits;
    for (char c : layerLabel(part)) if (c >= '0' && c <= '9') digits += c;
    EXPECT_EQ(digits, "2");
    EXPECT_LE(ink(part), budget + 1e-9);
    // Greedy: the next part's first stroke would not have fitted
    if (i + 1 < d.layers.size()) {
      EXPECT_GT(ink(part) + ink(d.layers[i + 1].strokes.front()), budget);
    }
    joined.insert(joined.end(), part.strokes.begin(), part.strokes.end());
  }
  ASSERT_EQ(joined.size(), original.strokes.size());  // cut only at stroke boundaries
  for (size_t i = 0; i < joined.size(); ++i) EXPECT_EQ(joined[i].points, original.strokes[i].points);
}

TEST(SplitInk, AStrokeLongerThanTheBudgetIsCutInside) {
  Drawing d;
  d.layers.push_back(makeLayer(LayerRole::Silhouette, 0.5));
  Stroke s{{{0, 0}, {100, 0}, {100, 50}}, {1, 2, 3}};
  d.layers[0].strokes.push_back(s);
  splitInk(d, 60);
  ASSERT_EQ(d.layers.size(), 3u);  // 150 mm of ink in 60 + 60 + 30
  EXPECT_NEAR(ink(d.layers[0]), 60, 1e-9);
  EXPECT_NEAR(ink(d.layers[1]), 60, 1e-9);
  EXPECT_NEAR(ink(d.layers[2]), 30, 1e-9);
  EXPECT_EQ(d.layers[0].strokes[0].points.back(), d.layers[1].strokes[0].points.front());  // continuous
  EXPECT_NEAR(d.layers[0].strokes[0].widths.back(), 1.6, 1e-9);                            // interpolated
  EXPECT_EQ(d.layers[2].name, "silhouette (C of C)");
  EXPECT_THROW(splitInk(d, 0), Error);
}

TEST(SplitInk, PartLettersCountInBijectiveBase26) {
  EXPECT_EQ(partLetters(0), "A");
  EXPECT_EQ(partLetters(25), "Z");
  EXPECT_EQ(partLetters(26), "AA");
  EXPECT_EQ(partLetters(27), "AB");
  EXPECT_EQ(partLetters(26 + 26 * 26), "AAA");
}

TEST(SplitInk, Lengths) {
  EXPECT_DOUBLE_EQ(parseInkLength("50m"), 50000);
  EXPECT_DOUBLE_EQ(parseInkLength("500mm"), 500);
  EXPECT_DOUBLE_EQ(parseInkLength("2.5m"), 2500);
  for (const char* bad : {"50", "m", "-3m", "0m", "10 parsecs", "5mx"}) EXPECT_THROW(parseInkLength(bad), Error) << bad;
}

}  // namespace
}  // namespace hatch
