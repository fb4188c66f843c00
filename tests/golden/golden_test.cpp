// Reference drawings: every case of cases.txt re-rendered and compared with its
// tests/golden/NAME.svg by `hatch compare` (default tolerance). On a failure the test
// writes both drawings as PNG and the difference image into the build folder and
// prints their paths. scripts/update-golden.sh regenerates the references.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_run.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  std::string name, model, options;
};

std::vector<GoldenCase> readCases() {
  std::ifstream in(std::string(HATCH_GOLDEN_DIR) + "/cases.txt");
  std::vector<GoldenCase> cases;
  std::string common;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    GoldenCase c;
    words >> c.name;
    if (c.name == "common") {
      std::getline(words, common);
      continue;
    }
    words >> c.model;
    std::getline(words, c.options);
    c.options += common;
    cases.push_back(c);
  }
  return cases;
}

std::string outDir() {
  fs::create_directories(HATCH_GOLDEN_OUT);
  return HATCH_GOLDEN_OUT;
}

// Renders `c` (with `extra` options) to the build folder; returns the SVG's path.
std::string render(const GoldenCase& c, const std::string& extra = "", const std::string& suffix = "") {
  const std::string svg = outDir() + "/" + c.name + suffix + ".svg";
  const auto r = test::hatch(std::string(HATCH_DATA_DIR) + "/" + c.model + " -o " + svg + c.options + extra, outDir());
  EXPECT_EQ(r.code, 0) << r.err;
  return svg;
}

// ctest lists a case by its name, not its bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesItsReference) {
  const GoldenCase& c = GetParam();
  const std::string reference = std::string(HATCH_GOLDEN_DIR) + "/" + c.name + ".svg";
  ASSERT_TRUE(fs::exists(reference)) << reference << " is missing: run scripts/update-golden.sh";
  const std::string svg = render(c);
  const std::string diff = outDir() + "/" + c.name + "-diff.png";
  const auto r = test::hatch("compare " + reference + " " + svg + " --diff-png " + diff, outDir());
  if (r.code != 0) {
    const std::string png = outDir() + "/" + c.name;
    std::system(("rsvg-convert -b white " + reference + " -o " + png + "-reference.png").c_str());
    std::system(("rsvg-convert -b white " + svg + " -o " + png + "-new.png").c_str());
    ADD_FAILURE() << c.name << " differs from its reference (" << c.model << c.options << "):\n" << r.out << r.err
                  << "reference: " << png << "-reference.png\nnew:       " << png << "-new.png\ndifference: " << diff
                  << " (red: only in the reference, blue: only in the new drawing)\n"
                  << "If the drawing changed on purpose, look at them, then run scripts/update-golden.sh.";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, testing::ValuesIn(readCases()),
                         [](const testing::TestParamInfo<GoldenCase>& info) {
                           std::string n = info.param.name;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// The tolerance is tight enough to see a real change of the drawing: the first case
// with its line spacing changed from the default 1.2 mm to 1.3 mm fails.
TEST(GoldenTolerance, AChangedSpacingFails) {
  const GoldenCase c = readCases().front();
  const std::string svg = render(c, " --spacing 1.3", "-spacing");
  const auto r = test::hatch("compare " + std::string(HATCH_GOLDEN_DIR) + "/" + c.name + ".svg " + svg, outDir());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  const size_t hatchLine = r.out.find("layer \"2 hatch\"");
  ASSERT_NE(hatchLine, std::string::npos) << r.out;
  EXPECT_NE(r.out.substr(hatchLine, r.out.find('\n', hatchLine) - hatchLine).find("BEYOND"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hatch
