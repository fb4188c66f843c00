// Plotter profiles (the shipped TOML files and malformed ones) and paper sizes.

#include <gtest/gtest.h>

#include "hatch/core/error.h"
#include "hatch/plot/plotter.h"

namespace hatch {
namespace {

const std::vector<std::string> kDirs = {"/nonexistent-hatch-dir", std::string(HATCH_DATA_DIR) + "/plotters"};

TEST(Plotter, ShippedProfilesLoadWithTheDocumentedEnvelopes) {
  const PlotterProfile v3 = loadPlotterProfile("axidraw-v3", kDirs);
  EXPECT_EQ(v3.name, "axidraw-v3");
  EXPECT_DOUBLE_EQ(v3.envelopeWidth, 300);
  EXPECT_DOUBLE_EQ(v3.envelopeHeight, 218);
  EXPECT_NEAR(v3.drawSpeed, 25 * 8.6979 / 110 * 25.4, 0.01);
  EXPECT_NEAR(v3.travelSpeed, 75 * 8.6979 / 110 * 25.4, 0.1);
  const PlotterProfile a3 = loadPlotterProfile("axidraw-a3", kDirs);
  EXPECT_DOUBLE_EQ(a3.envelopeWidth, 430);
  EXPECT_DOUBLE_EQ(a3.envelopeHeight, 297);
  const PlotterProfile grbl = loadPlotterProfile(std::string(HATCH_DATA_DIR) + "/plotters/grbl.toml", {});
  EXPECT_EQ(grbl.name, "grbl");
  EXPECT_NEAR(grbl.drawSpeed, 500.0 / 60, 0.001);
  for (const PlotterProfile& p : {v3, a3, grbl}) {
    EXPECT_GT(p.travelSpeed, 0);
    EXPECT_GE(p.travelSpeed, p.drawSpeed);
    EXPECT_GT(p.resolution, 0);
    EXPECT_GT(p.penLift, 0);
  }
}

Error::Kind kindOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no error";
  return Error::Kind::Runtime;
}

TEST(Plotter, MalformedProfilesNameTheProblem) {
  const std::string good =
      "draw_speed_mm_s = 50\ntravel_speed_mm_s = 150\ndraw_acceleration_mm_s2 = 700\n"
      "travel_acceleration_mm_s2 = 1000\njunction_deviation_mm = 0.05\npen_lift_s = 0\npen_lower_s = 0.1\n"
      "envelope_width_mm = 300\nenvelope_height_mm = 200\nresolution_mm = 0.01\n";
  EXPECT_EQ(parsePlotterProfile(good, "x/mine.toml").name, "mine");
  EXPECT_DOUBLE_EQ(parsePlotterProfile(good, "mine.toml").penLift, 0);
  for (const std::string& bad : {good + "draw_sped_mm_s = 3\n", good.substr(good.find('\n') + 1),
                                 good + "= broken", "draw_speed_mm_s = \"fast\"\n" + good.substr(good.find('\n') + 1),
                                 "draw_speed_mm_s = -5\n" + good.substr(good.find('\n') + 1)}) {
    try {
      parsePlotterProfile(bad, "mine.toml");
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Input);
      EXPECT_EQ(e.file(), "mine.toml");
      EXPECT_FALSE(e.cause().empty());
    }
  }
  EXPECT_EQ(kindOf([] { loadPlotterProfile("no-such-plotter", kDirs); }), Error::Kind::Usage);
  EXPECT_EQ(kindOf([] { loadPlotterProfile("/nonexistent/x.toml", kDirs); }), Error::Kind::Input);
}

TEST(Plotter, PaperSizesAndTheEnvelope) {
  const PlotterProfile v3 = loadPlotterProfile("axidraw-v3", kDirs);
  const PaperSize a4 = parsePaper("a4");
  EXPECT_DOUBLE_EQ(a4.width, 210);
  EXPECT_DOUBLE_EQ(a4.height, 297);
  EXPECT_FALSE(paperFits(a4, v3));  // 297 mm down the 218 mm axis
  const PaperSize a4l = parsePaper("a4,landscape");
  EXPECT_DOUBLE_EQ(a4l.width, 297);
  EXPECT_DOUBLE_EQ(a4l.height, 210);
  EXPECT_TRUE(paperFits(a4l, v3));
  EXPECT_TRUE(paperFits(parsePaper("a3,landscape"), loadPlotterProfile("axidraw-a3", kDirs)));  // exactly
  EXPECT_FALSE(paperFits(parsePaper("a3,landscape"), v3));
  const PaperSize letter = parsePaper("letter,landscape");
  EXPECT_NEAR(letter.width, 279.4, 1e-9);
  EXPECT_TRUE(paperFits(letter, v3));
  const PaperSize custom = parsePaper("250x120mm");
  EXPECT_DOUBLE_EQ(custom.width, 250);
  EXPECT_DOUBLE_EQ(custom.height, 120);
  EXPECT_DOUBLE_EQ(parsePaper("250x120mm,portrait").width, 120);
  for (const char* bad : {"a5", "a4,sideways", "250x120", "250x120in", "0x100mm", "-5x100mm", "x100mm", ""})
    EXPECT_EQ(kindOf([&] { parsePaper(bad); }), Error::Kind::Usage) << bad;
}

}  // namespace
}  // namespace hatch
