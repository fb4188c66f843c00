// cmake --install into a temporary prefix, then the installed binary: it finds the
// presets (--config NAME) and plotter profiles (--plotter NAME) under
// PREFIX/share/hatch, before the source tree's copies.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::slurp;

int run(const std::string& cmd) { return std::system(cmd.c_str()); }

TEST(Install, InstalledBinaryFindsItsPresetsAndPlotters) {
  const std::string dir = test::tempDir("install"), prefix = dir + "/prefix";
  ASSERT_EQ(run(std::string(HATCH_CMAKE) + " --install " + HATCH_BUILD_DIR + " --prefix " + prefix + " >" + dir +
                "/install.log 2>&1"),
            0)
      << slurp(dir + "/install.log");
  const std::string bin = prefix + "/bin/hatch", share = prefix + "/share/hatch";
  ASSERT_TRUE(fs::is_regular_file(bin));
  for (const char* f : {"presets/figure8.toml", "presets/plotter-a4.toml", "presets/poster.toml",
                        "plotters/axidraw-v3.toml", "plotters/axidraw-a3.toml", "plotters/grbl.toml"})
    EXPECT_TRUE(slurp(share + "/" + f) == slurp(std::string(HATCH_DATA_DIR) + "/" + f)) << f;
  const std::string render = bin + " " + test::dataPath("spot.obj") + " --particles 1500 --steps 5 -o " + dir;
  // The shipped presets and profiles work from the install
  ASSERT_EQ(run(render + "/a4.svg --config plotter-a4 --stats >" + dir + "/stats.json"), 0);
  EXPECT_NE(slurp(dir + "/a4.svg").find("width=\"297mm\" height=\"210mm\""), std::string::npos);
  EXPECT_NE(slurp(dir + "/stats.json").find("axidraw-v3"), std::string::npos);
  // What is only in PREFIX/share/hatch is found, and it comes before the source tree
  test::writeText(share + "/presets/only-installed.toml", "size = \"123,45mm\"\n");
  test::writeText(share + "/presets/poster.toml", "size = \"99,99mm\"\n");
  fs::copy_file(share + "/plotters/axidraw-v3.toml", share + "/plotters/mine.toml");
  ASSERT_EQ(run(render + "/only.svg --config only-installed"), 0);
  EXPECT_NE(slurp(dir + "/only.svg").find("width=\"123mm\" height=\"45mm\""), std::string::npos);
  ASSERT_EQ(run(render + "/poster.svg --config poster"), 0);
  EXPECT_NE(slurp(dir + "/poster.svg").find("width=\"99mm\" height=\"99mm\""), std::string::npos);
  EXPECT_EQ(run(render + "/mine.svg --plotter mine --paper a4,landscape --stats >/dev/null"), 0);
  EXPECT_TRUE(fs::exists(dir + "/mine.svg"));
}

}  // namespace
}  // namespace hatch
