// Tonal value maps: the rules of tone_map.h on the built-in and shipped maps, TOML
// errors, and the drawing's ink against its own target tone image.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hatch/core/error.h"
#include "hatch/illustrate/illustrate.h"
#include "hatch/illustrate/tone_map.h"
#include "hatch/view/shading.h"
#include "mesh_suite.h"
#include "scene.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::kUnitsPerMm;

std::vector<ToneMap> builtins() {
  std::vector<ToneMap> maps;
  for (const char* name : {"paper", "smooth", "triple"}) maps.push_back(builtinToneMap(name, 0.9, 0.45, 0.35, 1.2, 1.2));
  return maps;
}

std::vector<ToneMap> shipped() {
  std::vector<ToneMap> maps;
  for (const auto& entry : fs::directory_iterator(std::string(HATCH_DATA_DIR) + "/tone-maps")) {
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    maps.push_back(parseToneMap(text.str(), entry.path().string()));
  }
  return maps;
}

// Every map: white highlight, tone never lighter as d falls, families never fewer,
// each family's coverage never falling, and the families together give the tone.
void checkRules(const ToneMap& map) {
  SCOPED_TRACE(map.name);
  EXPECT_EQ(targetTone(map, 1.0), 0.0);
  double lastTone = 0.0, lastCoverage[4] = {0, 0, 0, 0};
  int lastFamilies = 0;
  for (int k = 1000; k >= 0; --k) {
    const double d = k / 1000.0, t = targetTone(map, d);
    const int families = familiesAt(map, d);
    EXPECT_GE(t, lastTone - 1e-12) << d;
    EXPECT_GE(families, lastFamilies) << d;
    double paper = 1.0;
    for (int j = 1; j <= 3; ++j) {
      const double c = familyCoverage(map, d, j);
      EXPECT_GE(c, lastCoverage[j] - 1e-12) << "family " << j << " at d " << d;
      if (j > families) {
        EXPECT_EQ(c, 0.0) << "family " << j << " at d " << d;
      }
      lastCoverage[j] = c;
      paper *= 1.0 - c;
    }
    EXPECT_NEAR(1.0 - paper, t, 1e-9) << d;
    lastTone = t;
    lastFamilies = families;
  }
}

TEST(ToneMap, BuiltinAndShippedMapsFollowTheRules) {
  for (const ToneMap& m : builtins()) checkRules(m);
  const std::vector<ToneMap> files = shipped();
  EXPECT_GE(files.size(), 2u);
  for (const ToneMap& m : files) checkRules(m);
  // The shipped files write out the built-in maps at the default options.
  const IllustrationParams d;
  for (const ToneMap& file : files) {
    const ToneMap built = builtinToneMap(file.name == "paper-steps" ? "paper" : file.name, d.theta1, d.theta2,
                                         d.penWidth, d.spacing, d.crossSpacing);
    ASSERT_EQ(file.levels.size(), built.levels.size()) << file.name;
    EXPECT_EQ(file.blend, built.blend) << file.name;
    EXPECT_NEAR(file.darkest, built.darkest, 1e-6) << file.name;
    for (size_t i = 0; i < built.levels.size(); ++i) {
      EXPECT_NEAR(file.levels[i].cosine, built.levels[i].cosine, 1e-6) << file.name << " level " << i;
      EXPECT_NEAR(file.levels[i].tone, built.levels[i].tone, 1e-6) << file.name << " level " << i;
      EXPECT_EQ(file.levels[i].families, built.levels[i].families) << file.name << " level " << i;
    }
  }
}

TEST(ToneMap, PaperMapIsThePapersLevels) {
  const ToneMap m = builtinToneMap("paper", 0.8, 0.45, 0.35, 1.2, 1.2);
  EXPECT_EQ(familiesAt(m, 0.81), 0);   // highlight
  EXPECT_EQ(familiesAt(m, 0.8), 1);    // midtone: theta2 <= d <= theta1
  EXPECT_EQ(familiesAt(m, 0.46), 1);
  EXPECT_EQ(familiesAt(m, 0.44), 2);   // shadow: + cross
  EXPECT_NEAR(targetTone(m, 0.6), 0.35 / 1.2, 1e-12);  // one family at the pen over its spacing
  EXPECT_NEAR(familyCoverage(m, 0.2, 2), 0.35 / 1.2, 1e-12);
  EXPECT_NEAR(familyCoverage(m, 0.2, 1), 0.35 / 1.2, 1e-12);
  EXPECT_EQ(targetTone(m, 0.7), targetTone(m, 0.5));  // steps
  const ToneMap triple = builtinToneMap("triple", 0.8, 0.45, 0.35, 1.2, 1.2);
  EXPECT_EQ(familiesAt(triple, 0.4), 3);
  EXPECT_GT(targetTone(triple, 0.7), targetTone(triple, 0.75));  // smooth
}

// --theta1 1 (the paper's Figure 3) leaves no highlight: every point facing the eye is hatched.
TEST(ToneMap, ThetaOneOfOneHatchesEveryPoint) {
  for (const char* name : {"paper", "smooth", "triple"}) {
    SCOPED_TRACE(name);
    const ToneMap m = builtinToneMap(name, 1.0, 0.45, 0.35, 1.2, 1.2);
    EXPECT_EQ(familiesAt(m, 1.0), 1);
    EXPECT_GT(targetTone(m, 1.0), 0.0);
    EXPECT_EQ(familiesAt(m, 0.2), builtinToneMap(name, 0.9, 0.45, 0.35, 1.2, 1.2).levels.back().families);
  }
  EXPECT_EQ(familiesAt(builtinToneMap("paper", 1.0, 0.999, 0.35, 1.2, 1.2), 0.99), 2);  // Figure 3b: all cross
  EXPECT_THROW(builtinToneMap("paper", 0.4, 0.45, 0.35, 1.2, 1.2), Error);  // theta1 below theta2
}

TEST(ToneMap, TomlErrorsNameTheFileAndLine) {
  const std::string good =
      "name = \"two\"\nblend = \"steps\"\n[[level]]\ncosine = 1.0\ntone = 0.0\nfamilies = 0\n"
      "[[level]]\ncosine = 0.5\ntone = 0.3\nfamilies = 1\n";
  const ToneMap m = parseToneMap(good, "two.toml");
  EXPECT_EQ(m.levels.size(), 2u);
  EXPECT_EQ(m.blend, ToneBlend::Steps);
  struct Bad {
    std::string text, cause;
  };
  for (const Bad& b : {Bad{good + "colour = 3\n", "unknown key 'colour'"},
                       Bad{"[[level]]\ncosine = 0.9\ntone = 0.0\nfamilies = 0\n", "cosine 1"},
                       Bad{good + "[[level]]\ncosine = 0.2\ntone = 0.1\nfamilies = 2\n", "tones must not fall"},
                       Bad{good + "[[level]]\ncosine = 0.2\ntone = 0.5\nfamilies = 4\n", "families must be"},
                       Bad{"blend = \"soft\"\n", "blend"}, Bad{"name = \n", ""}, Bad{"name = \"x\"\n", "[[level]]"}}) {
    try {
      parseToneMap(b.text, "bad.toml");
      ADD_FAILURE() << "accepted: " << b.text;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Input) << b.text;
      EXPECT_EQ(e.file(), "bad.toml");
      EXPECT_NE(e.cause().find(b.cause), std::string::npos) << e.cause();
    }
  }
  EXPECT_THROW(builtinToneMap("sepia", 0.9, 0.45, 0.35, 1.2, 1.2), Error);
}

// Gaussian blur of a cols x rows image (separable, clamped at the borders).
std::vector<double> blur(const std::vector<double>& img, int cols, int rows, double sigma) {
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> w(2 * r + 1);
  for (int k = -r; k <= r; ++k) w[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<double> tmp(img.size()), out(img.size());
  auto pass = [&](const std::vector<double>& in, std::vector<double>& o, bool horizontal) {
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x) {
        double s = 0.0, ws = 0.0;
        for (int k = -r; k <= r; ++k) {
          const int xx = horizontal ? x + k : x, yy = horizontal ? y : y + k;
          if (xx < 0 || yy < 0 || xx >= cols || yy >= rows) continue;
          s += w[k + r] * in[static_cast<size_t>(yy) * cols + xx];
          ws += w[k + r];
        }
        o[static_cast<size_t>(y) * cols + x] = s / ws;
      }
  };
  pass(img, tmp, true);
  pass(tmp, out, false);
  return out;
}

// A map that asks one tone of one family everywhere.
ToneMap uniformMap(double tone) {
  ToneMap m;
  m.name = "uniform";
  m.blend = ToneBlend::Steps;
  m.darkest = tone;
  m.levels = {{"all", 1.0, tone, 1}};
  return m;
}

// The paper style at a uniform tone on a page-filling sphere with 100,000 particles (a
// few particles per mm^2, as on a model that fills a fifth of the page), where the surface
// faces the eye (Lambert darkness < 0.2, little foreshortening): the ink's mean is the
// map's tone, and blurred 1 mm (the referee's tone scale) it is even, because the
// particles that draw are spread by the stratified choice. Measured relative deviations
// at tones 0.1, 0.15, 0.2: 0.36, 0.25, 0.21 (independent random choices: 0.55, 0.39, 0.28).
TEST(ToneMap, PaperLevelInkIsTheToneAndEven) {
  const test::Scene scene = test::makeScene(test::icosphere(5), CameraParams{}, 100000);
  const ToneImage lambert = computeLambertTone(scene.soup, scene.camera, *scene.depth, Vec3::Zero());
  for (const auto& [tone, most] : {std::pair{0.1, 0.45}, {0.15, 0.32}, {0.2, 0.25}}) {
    IllustrationParams p = test::defaultParams(StrokeStyle::Paper);
    p.toneMap = uniformMap(tone);
    const Illustration ill = test::illustrateScene(scene, p);
    const test::InkImage ink = test::inkImage(ill, scene.camera, 1.0);
    const std::vector<double> local = blur(ink.ink, ink.cols, ink.rows, 1.0 * kUnitsPerMm);
    double sum = 0.0, sumLocal = 0.0, sumLocal2 = 0.0;
    long n = 0;
    for (int y = 0; y < ink.rows; ++y)
      for (int x = 0; x < ink.cols; ++x) {
        const double d = lambert.atDrawing(x + 0.5, y + 0.5);
        if (d < 0.0 || d > 0.2) continue;
        const size_t i = static_cast<size_t>(y) * ink.cols + x;
        sum += ink.ink[i];
        sumLocal += local[i];
        sumLocal2 += local[i] * local[i];
        ++n;
      }
    ASSERT_GT(n, 20000);
    const double mean = sum / n, localMean = sumLocal / n;
    const double deviation = std::sqrt(std::max(0.0, sumLocal2 / n - localMean * localMean)) / localMean;
    std::printf("[ paper level ] tone %.2f ink %.3f, 1 mm blur relative deviation %.3f\n", tone, mean, deviation);
    EXPECT_NEAR(mean, tone, 0.15 * tone) << tone;
    EXPECT_LT(deviation, most) << tone;
  }
}

// The ink seen from afar (blurred 2 mm, as ../shared/referee's match) against the
// drawing's own target tone, inside the silhouette shrunk by the blur: the map's tone
// is what the strokes give, for every map and both styles, and the ink rises with
// the target. (The paper style's darkest tone is bounded by its particles: at most
// kMaxGrowth segments' ink per particle; 25,000 on this page-filling sphere reach it.)
// A stepped map's borders are blurred 2 mm: it is allowed a little more.
TEST(ToneMap, InkMatchesTheTargetTone) {
  const test::Scene scene = test::makeScene(test::icosphere(5), CameraParams{}, 25000);
  for (const char* map : {"smooth", "triple", "paper"})
    for (StrokeStyle style : {StrokeStyle::Lines, StrokeStyle::Paper}) {
      IllustrationParams p = test::defaultParams(style);
      p.toneMap = builtinToneMap(map, p.theta1, p.theta2, p.penWidth, p.spacing, p.crossSpacing);
      p.targetToneCols = 400;  // 0.5 px per drawing unit
      const Illustration ill = test::illustrateScene(scene, p);
      ASSERT_EQ(ill.target.cols, 400);
      const test::InkImage ink = test::inkImage(ill, scene.camera, 0.5);
      ASSERT_EQ(ink.cols, ill.target.cols);
      ASSERT_EQ(ink.rows, ill.target.rows);
      const double sigma = 2.0 * kUnitsPerMm * 0.5;  // 2 mm in pixels
      const std::vector<double> far = blur(ink.ink, ink.cols, ink.rows, sigma);
      double diff = 0.0, binInk[4] = {0, 0, 0, 0};
      long n = 0, binCount[4] = {0, 0, 0, 0};
      const int margin = static_cast<int>(std::ceil(2.0 * sigma));
      for (int y = 0; y < ink.rows; ++y)
        for (int x = 0; x < ink.cols; ++x) {
          bool inside = true;  // every pixel within the margin sees the surface
          for (int dy = -margin; dy <= margin && inside; dy += margin)
            for (int dx = -margin; dx <= margin && inside; dx += margin)
              inside = scene.depth->triangleAt((x + dx + 0.5) / 0.5, (y + dy + 0.5) / 0.5) >= 0;
          if (!inside) continue;
          const size_t i = static_cast<size_t>(y) * ink.cols + x;
          diff += std::abs(far[i] - ill.target.tone[i]);
          ++n;
          const int bin = std::min(3, static_cast<int>(ill.target.tone[i] / 0.2));
          binInk[bin] += far[i];
          ++binCount[bin];
        }
      ASSERT_GT(n, 10000);
      const double match = diff / n;
      std::printf("[ tone map ] %-6s %-5s match %.3f ink by target 0/0.2/0.4/0.6: %.3f %.3f %.3f %.3f\n", map,
                  style == StrokeStyle::Lines ? "lines" : "paper", match, binInk[0] / std::max(1L, binCount[0]),
                  binInk[1] / std::max(1L, binCount[1]), binInk[2] / std::max(1L, binCount[2]),
                  binInk[3] / std::max(1L, binCount[3]));
      EXPECT_LT(match, p.toneMap->blend == ToneBlend::Steps ? 0.07 : 0.06) << map;
      double last = -1.0;
      for (int b = 0; b < 4; ++b) {
        if (binCount[b] < 200) continue;
        EXPECT_GT(binInk[b] / binCount[b], last) << map << " bin " << b;
        last = binInk[b] / binCount[b];
      }
    }
}

}  // namespace
}  // namespace hatch
