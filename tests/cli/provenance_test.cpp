// The drawing's recorded provenance is a function of the model's bytes and the
// drawing's options only: the same model and look give byte-identical SVG and PDF
// files in any folder, at any thread count, however the options were typed.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::hatch;
using test::slurp;

const char* kFast = " --particles 400 --steps 2";

std::string descOf(const std::string& svg) {
  std::smatch m;
  return std::regex_search(svg, m, std::regex("<desc>([^<]*)</desc>")) ? m[1].str() : std::string();
}

// Renders `model` with `options` to `out` (created with its folder); returns the file's bytes.
std::string render(const std::string& model, const std::string& options, const fs::path& out) {
  fs::create_directories(out.parent_path());
  auto r = hatch(model + " -o " + out.string() + " " + options + kFast, out.parent_path().string());
  EXPECT_EQ(r.code, 0) << options << "\n" << r.err;
  return slurp(out);
}

TEST(Provenance, SameBytesInAnyFolderAtAnyThreadCount) {
  const fs::path dir = test::tempDir("provenance");
  const std::string model = test::dataPath("spot.obj");
  for (const char* ext : {"svg", "pdf"}) {
    const std::string t = std::string("t.") + ext;
    const std::string a = render(model, "--threads 1", dir / "d1" / t);
    const std::string b = render(model, "--threads 2", dir / "d2" / "deeper" / t);
    const std::string c = render(model, "--threads 2", dir / "d1" / t);  // a repeated run, over the first file
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << ext << ": d1 and d2/deeper, 1 and 2 threads";
    EXPECT_TRUE(a == c) << ext << ": a repeated run";
  }
}

TEST(Provenance, TheModelsFolderIsNotRecorded) {
  const fs::path dir = test::tempDir("provenance");
  fs::create_directories(dir / "elsewhere");
  fs::copy_file(test::dataPath("spot.obj"), dir / "elsewhere" / "spot.obj");
  const std::string a = render(test::dataPath("spot.obj"), "", dir / "a" / "t.svg");
  const std::string b = render((dir / "elsewhere" / "spot.obj").string(), "", dir / "b" / "t.svg");
  EXPECT_TRUE(a == b);
  const std::string desc = descOf(a);
  EXPECT_NE(desc.find("model spot.obj fnv1a64 "), std::string::npos) << desc;
  EXPECT_EQ(desc.find(dir.string()), std::string::npos) << desc;
  EXPECT_EQ(desc.find(HATCH_DATA_DIR), std::string::npos) << desc;
}

TEST(Provenance, HowOptionsAreTypedDoesNotMatter) {
  const fs::path dir = test::tempDir("provenance");
  const std::string model = test::dataPath("spot.obj");
  const std::string plain = render(model, "--view 30,20", dir / "a" / "t.svg");
  EXPECT_TRUE(plain == render(model, "--view=30.0,20", dir / "b" / "t.svg"));
  EXPECT_TRUE(plain == render(model, "", dir / "c" / "t.svg")) << "the default written out or left out";
  EXPECT_TRUE(plain == render(model, "--size=800.0,800px --spacing=1.20", dir / "d" / "t.svg"));
  EXPECT_TRUE(plain == render(model, "--camera-out " + (dir / "cam.json").string(), dir / "e" / "t.svg"));
}

TEST(Provenance, ADifferentOptionOrModelGivesADifferentProvenance) {
  const fs::path dir = test::tempDir("provenance");
  const std::string model = test::dataPath("spot.obj");
  const std::string base = descOf(render(model, "", dir / "base" / "t.svg"));
  ASSERT_FALSE(base.empty());
  int i = 0;
  for (const char* option : {"--view 31,20", "--spacing 1.3", "--ortho", "--size 800,800mm", "--light 1,0,0",
                             "--layers hatch", "--style paper", "--seed 2", "--kernel liu", "--up z"}) {
    const std::string desc = descOf(render(model, option, dir / std::to_string(i++) / "t.svg"));
    EXPECT_NE(desc, base) << option;
  }
  // The same file name with other bytes: another hash.
  fs::create_directories(dir / "other");
  fs::copy_file(test::dataPath("spot.obj"), dir / "other" / "spot.obj");
  std::ofstream(dir / "other" / "spot.obj", std::ios::app) << "# one more comment line\n";
  const std::string other = descOf(render((dir / "other" / "spot.obj").string(), "", dir / "o" / "t.svg"));
  EXPECT_NE(other, base);
  EXPECT_EQ(other.substr(other.find(';', other.find("fnv1a64"))), base.substr(base.find(';', base.find("fnv1a64"))));
}

}  // namespace
}  // namespace hatch
