// PDF/PNG writers and the rasteriser: sizes, ink where expected, reproducibility.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <limits>

#include "hatch/core/error.h"
#include "hatch/output/write.h"
#include "support/mesh_suite.h"
#include "sample_drawing.h"

namespace hatch {
namespace {

using test::inkOf;
using test::readFile;
using test::readPngGray;
using test::sampleDrawing;

Drawing singleStroke(Stroke s, double penWidth) {
  Drawing d;
  d.width = 100;
  d.height = 20;
  d.unit = "mm";
  Layer l = makeLayer(LayerRole::Hatch, penWidth);
  l.strokes.push_back(std::move(s));
  d.layers = {l};
  return d;
}

TEST(Rasterize, InkedAreaOfALineIsExact) {
  // A 50 x 2 line with round caps covers 50 * 2 + pi * 1^2 square units
  const double ppu = 10;
  const GrayImage img = rasterize(singleStroke(Stroke{{{20, 10}, {70, 10}}, {}}, 2.0), ppu);
  ASSERT_EQ(img.cols, 1000);
  ASSERT_EQ(img.rows, 200);
  const double area = inkOf(img) / (ppu * ppu), expected = 100 + std::numbers::pi;
  std::printf("[ raster ] line area %.4f, expected %.4f\n", area, expected);
  EXPECT_NEAR(area, expected, 0.002 * expected);
  // Paper stays white away from the stroke, the centre is solid ink
  EXPECT_EQ(img.at(5, 5), 255);
  EXPECT_EQ(img.at(450, 100), 0);
  EXPECT_EQ(img.at(450, 100 - 15), 255);  // 1.5 units above the centre line: outside
}

TEST(Rasterize, PerPointWidthsTaper) {
  // Widths 1 -> 3 linearly over 50 units: trapezoid 100 + caps pi/8 * (1 + 9)
  const double ppu = 10;
  Stroke s;
  for (int i = 0; i <= 50; ++i) {
    s.points.emplace_back(20 + i, 10);
    s.widths.push_back(1 + 2.0 * i / 50);
  }
  const GrayImage img = rasterize(singleStroke(s, 0.5), ppu);
  const double area = inkOf(img) / (ppu * ppu), expected = 100 + std::numbers::pi / 8 * 10;
  std::printf("[ raster ] taper area %.4f, expected %.4f\n", area, expected);
  EXPECT_NEAR(area, expected, 0.01 * expected);
  // Thin end thinner than thick end: ink column heights near each end
  auto column = [&](int x) {
    double ink = 0;
    for (int y = 0; y < img.rows; ++y) ink += (255.0 - img.at(x, y)) / 255.0;
    return ink / ppu;
  };
  EXPECT_NEAR(column(205), 1.02, 0.05);
  EXPECT_NEAR(column(695), 2.98, 0.05);
}

TEST(Rasterize, EmptyDrawingIsBlankAndSizeFollowsDensity) {
  Drawing d;
  d.width = 33.3;
  d.height = 10;
  d.unit = "mm";
  d.layers = {makeLayer(LayerRole::Outline, 0.3)};
  const GrayImage img = rasterize(d, 3.0);
  EXPECT_EQ(img.cols, 100);
  EXPECT_EQ(img.rows, 30);
  EXPECT_EQ(inkOf(img), 0.0);
  EXPECT_THROW(rasterize(d, 0.0), Error);
}

TEST(Rasterize, FastEnoughForQualityLoops) {
  // 20k hatch strokes on A4 at 4 px/mm
  Drawing d = sampleDrawing();
  for (int i = 0; i < 20000; ++i) {
    const double x = 10 + (i % 190), y = 10 + 0.0138 * i;
    d.layers[1].strokes.push_back(Stroke{{{x, y}, {x + 5, y + 1}}, {}});
  }
  const std::clock_t c0 = std::clock();
  const GrayImage img = rasterize(d, 4.0);
  const double seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("[ raster ] 20k strokes at 840x1188 px: %.3f s CPU\n", seconds);
  EXPECT_GT(inkOf(img), 1000.0);
  // Speed is printed, never asserted (shared, noisy machine): scripts/bench.sh measures it.
}

TEST(Png, SizeFollowsDpiAndInkMatchesRasterize) {
  const Drawing d = sampleDrawing();
  const std::string dir = test::tempDir("png");
  for (const double dpi : {72.0, 150.0}) {
    OutputParams o;
    o.dpi = dpi;
    const std::string file = dir + "/d" + std::to_string(int(dpi)) + ".png";
    writeDrawing(d, file, o);
    const GrayImage png = readPngGray(file);
    ASSERT_EQ(png.cols, std::lround(210 / 25.4 * dpi));
    ASSERT_EQ(png.rows, std::lround(297 / 25.4 * dpi));
    EXPECT_EQ(png.at(2, 2), 255) << "white paper";
    const GrayImage ref = rasterize(d, dpi / 25.4);
    int inkPixels = 0;
    for (const unsigned char p : png.pixels) inkPixels += p < 128;
    std::printf("[ png ] %g dpi: %dx%d, %d ink pixels, ink %.1f vs rasterize %.1f\n", dpi, png.cols, png.rows,
                inkPixels, inkOf(png), inkOf(ref));
    EXPECT_GT(inkPixels, 500);
    EXPECT_NEAR(inkOf(png), inkOf(ref), 0.002 * inkOf(ref));
  }
  // Identical bytes run to run
  writeDrawing(d, dir + "/again.png", OutputParams{});
  writeDrawing(d, dir + "/again2.png", OutputParams{});
  EXPECT_EQ(readFile(dir + "/again.png"), readFile(dir + "/again2.png"));
}

TEST(Png, BlankDrawingHasNoInkAndHugeSizesAreRefused) {
  Drawing d = sampleDrawing();
  for (Layer& l : d.layers) l.strokes.clear();
  const std::string dir = test::tempDir("png-blank");
  writeDrawing(d, dir + "/blank.png", OutputParams{});
  const GrayImage png = readPngGray(dir + "/blank.png");
  ASSERT_GT(png.cols, 0);
  EXPECT_EQ(inkOf(png), 0.0);
  OutputParams huge;
  huge.dpi = 20000;  // A4 at 20000 dpi: 165354 px wide
  try {
    writeDrawing(d, dir + "/huge.png", huge);
    FAIL() << "accepted a 165k-pixel PNG";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
    EXPECT_EQ(e.file(), dir + "/huge.png");
  }
  EXPECT_FALSE(test::fileExists(dir + "/huge.png"));
}

TEST(Pdf, PageInPointsReproducibleAndInked) {
  const Drawing d = sampleDrawing();
  const std::string dir = test::tempDir("pdf");
  writeDrawing(d, dir + "/a.pdf", OutputParams{});
  writeDrawing(d, dir + "/b.pdf", OutputParams{});
  const std::string a = readFile(dir + "/a.pdf"), b = readFile(dir + "/b.pdf");
  ASSERT_GT(a.size(), 500u);
  EXPECT_EQ(a.rfind("%PDF-", 0), 0u);
  EXPECT_EQ(a, b) << "two runs must give identical bytes";
  EXPECT_EQ(a.find("CreationDate"), std::string::npos);
  EXPECT_NE(a.find("/Title"), std::string::npos);
  // A4 = 595.28 x 841.89 pt
  EXPECT_NE(a.find("/MediaBox [ 0 0 595.275591 841.889764 ]"), std::string::npos);
  // Rendered by poppler at 30 dpi, the PDF carries the same ink as our raster
  ASSERT_EQ(std::system(("pdftoppm -png -r 30 -singlefile '" + dir + "/a.pdf' '" + dir + "/page'").c_str()), 0);
  const GrayImage page = readPngGray(dir + "/page.png");
  EXPECT_NEAR(page.cols, 210 / 25.4 * 30, 1.0);  // poppler rounds the page size up
  EXPECT_NEAR(page.rows, 297 / 25.4 * 30, 1.0);
  const GrayImage ref = rasterize(d, 30 / 25.4);
  std::printf("[ pdf ] poppler 30 dpi ink %.1f, rasterize %.1f\n", inkOf(page), inkOf(ref));
  EXPECT_GT(inkOf(page), 200.0);
  EXPECT_NEAR(inkOf(page), inkOf(ref), 0.15 * inkOf(ref));
}

TEST(Output, EveryFormatIsByteIdenticalAcrossProcesses) {
  // A fresh process (fork) writes the same drawing: nothing depends on process
  // state (object counters, dates, addresses).
  const Drawing d = sampleDrawing();
  const std::string dir = test::tempDir("repro-process");
  for (const char* ext : {".svg", ".pdf", ".png"}) {
    const std::string mine = dir + "/parent" + ext, theirs = dir + "/child" + ext;
    writeDrawing(d, mine, OutputParams{});
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        writeDrawing(d, theirs, OutputParams{});
      } catch (...) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << ext;
    const std::string a = readFile(mine), b = readFile(theirs);
    EXPECT_GT(a.size(), 500u) << ext;
    EXPECT_EQ(a, b) << ext << " differs between processes";
  }
}

TEST(Pdf, MetadataSurvivesInvalidUtf8AndSpecialCharacters) {
  Drawing d = sampleDrawing();
  d.title = std::string("bad\xff\xfe title \x01 (paren) \\ ok\xc3\xa9");
  const std::string dir = test::tempDir("pdf-meta");
  writeDrawing(d, dir + "/m.pdf", OutputParams{});
  ASSERT_EQ(
      std::system(
          ("printf '\\n' > '" + dir + "/info.txt' && pdfinfo '" + dir + "/m.pdf' >> '" + dir + "/info.txt'").c_str()),
      0);
  const std::string info = readFile(dir + "/info.txt");
  // pdfinfo prints "Key:   value" lines
  const auto field = [&](const std::string& key) {
    const size_t at = info.find("\n" + key + ":");
    if (at == std::string::npos) return std::string("<missing>");
    const size_t from = info.find_first_not_of(' ', at + key.size() + 2);
    return info.substr(from, info.find('\n', from) - from);
  };
  EXPECT_EQ(field("Title"), "bad\xEF\xBF\xBD\xEF\xBF\xBD title  (paren) \\ ok\xc3\xa9");
  EXPECT_EQ(field("Subject"), d.description);
  EXPECT_EQ(field("Pages"), "1");
  EXPECT_EQ(field("CreationDate"), "<missing>");
}

TEST(Pdf, BlankPageIsStillAValidPdf) {
  Drawing d;
  d.width = 8.5;
  d.height = 11;
  d.unit = "in";
  const std::string dir = test::tempDir("pdf-blank");
  writeDrawing(d, dir + "/blank.pdf", OutputParams{});
  EXPECT_NE(readFile(dir + "/blank.pdf").find("/MediaBox [ 0 0 612 792 ]"), std::string::npos);
  ASSERT_EQ(std::system(("pdftoppm -png -r 20 -singlefile '" + dir + "/blank.pdf' '" + dir + "/p'").c_str()), 0);
  EXPECT_EQ(inkOf(readPngGray(dir + "/p.png")), 0.0);
}

TEST(Output, NonFinitePointsAreRefusedInEveryFormat) {
  Drawing d = sampleDrawing();
  d.layers[1].strokes[3].points[1].x() = std::nan("");
  const std::string dir = test::tempDir("nonfinite");
  Drawing badWidth = sampleDrawing();
  badWidth.layers[2].strokes[0].widths[4] = std::numeric_limits<double>::infinity();
  for (const char* ext : {".pdf", ".png"}) {
    try {
      writeDrawing(badWidth, dir + "/w" + ext, OutputParams{});
      FAIL() << ext << " drew an infinite width";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Runtime) << ext;
    }
  }
  for (const char* ext : {".svg", ".pdf", ".png"}) {
    try {
      writeDrawing(d, dir + "/x" + ext, OutputParams{});
      FAIL() << ext << " wrote a NaN";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Runtime) << ext;
    }
    EXPECT_FALSE(test::fileExists(dir + "/x" + ext));
  }
}

}  // namespace
}  // namespace hatch
