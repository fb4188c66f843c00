// --config FILE|PRESET and --print-config through the real binary: the printed
// options read back give the same bytes, the command line overrides the file, bad
// keys are usage errors naming the key and the file, presets are found by name,
// and --skip-existing notices a changed config.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::hatch;
using test::slurp;

const char* kFast = " --particles 1500 --steps 5";

// Renders `args` to DIR/NAME and returns the file's bytes ("" on failure).
std::string render(const std::string& dir, const std::string& name, const std::string& args) {
  CliRun r = hatch(test::dataPath("spot.obj") + " -o " + dir + "/" + name + " " + args, dir);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
  return r.code == 0 ? slurp(dir + "/" + name) : "";
}

TEST(Config, PrintedOptionsReadBackGiveTheSameDrawing) {
  std::string dir = test::tempDir("config");
  CliRun printed = hatch("--print-config --style paper", dir);  // hatch --print-config --style paper > look.toml
  ASSERT_EQ(printed.code, 0) << printed.err;
  std::string look = printed.out;
  test::writeText(dir + "/look.toml", look);
  EXPECT_NE(look.find("\nstyle = \"paper\"\n"), std::string::npos) << look;
  EXPECT_NE(look.find("\npen-width = 0.35\n"), std::string::npos) << look;  // defaults are printed too
  for (const char* perRun : {"output =", "models =", "jobs =", "threads =", "report =", "shard ="})
    EXPECT_EQ(look.find(perRun), std::string::npos) << perRun;  // nothing of one run
  std::string viaConfig = render(dir, "a.svg", "--config " + dir + "/look.toml");
  std::string direct = render(dir, "b.svg", "--style paper");
  ASSERT_FALSE(direct.empty());
  EXPECT_TRUE(viaConfig == direct);
  EXPECT_FALSE(direct == render(dir, "c.svg", ""));  // the look is not the default one
  // The command line overrides the file
  EXPECT_TRUE(render(dir, "d.svg", "--config " + dir + "/look.toml --style lines") == render(dir, "e.svg", ""));
  // Printing again with the file gives the file
  CliRun again = hatch("--print-config --config " + dir + "/look.toml", dir);
  EXPECT_EQ(again.out, look);
}

TEST(Config, ExcludedDefaultsAreNotPrinted) {
  std::string dir = test::tempDir("config");
  std::string opts = " --paper a4,landscape --ortho --light 1,2,3 --layers hatch,outline --creases 45";
  CliRun printed = hatch("--print-config" + std::string(kFast) + opts, dir);
  ASSERT_EQ(printed.code, 0) << printed.err;
  std::string text = printed.out;
  test::writeText(dir + "/p.toml", text);
  EXPECT_EQ(text.find("\nsize ="), std::string::npos) << text;  // --paper excludes --size
  EXPECT_NE(text.find("\northo = true\n"), std::string::npos) << text;
  EXPECT_TRUE(render(dir, "a.svg", "--config " + dir + "/p.toml") == render(dir, "b.svg", kFast + opts));
}

TEST(Config, BadKeysAndValuesAreUsageErrorsNamingTheFile) {
  std::string dir = test::tempDir("config");
  struct Case {
    std::string text, expected;
  } cases[] = {
      {"pen-width = 0.5\nbogus-key = 3\n", "bad.toml: unknown option 'bogus-key'"},
      {"[camera]\nfov = 20\n", "bad.toml: unknown section [camera]"},
      {"jobs = 2\n", "bad.toml: jobs is not allowed in a config file"},
      {"output = \"x.svg\"\n", "bad.toml: output is not allowed in a config file"},
      {"style = \"fancy\"\n", "bad.toml: --style: fancy not in {lines,paper}"},
  };
  for (const Case& c : cases) {
    test::writeText(dir + "/bad.toml", c.text);
    CliRun r = hatch(test::dataPath("spot.obj") + " -o " + dir + "/out.svg --config " + dir + "/bad.toml", dir);
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_EQ(test::lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out.svg"));
  }
  // A bad value given on the command line is not blamed on the file
  test::writeText(dir + "/ok.toml", "pen-width = 0.5\n");
  CliRun cli =
      hatch(test::dataPath("spot.obj") + " -o " + dir + "/out.svg --config " + dir + "/ok.toml --style x", dir);
  EXPECT_EQ(cli.code, 2);
  EXPECT_EQ(cli.err.find("ok.toml"), std::string::npos) << cli.err;
  CliRun missing = hatch(test::dataPath("spot.obj") + " -o " + dir + "/out.svg --config no-such-look", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("'no-such-look' is neither a file nor a preset (searched "), std::string::npos)
      << missing.err;
  CliRun invalid = hatch("--print-config --theta1 0.1 --theta2 0.5", dir);
  EXPECT_EQ(invalid.code, 2) << invalid.out;
  EXPECT_EQ(invalid.out, "");
}

TEST(Config, PresetsAreFoundByName) {
  std::string dir = test::tempDir("config");
  std::string presets = std::string(HATCH_DATA_DIR) + "/presets/";
  for (const char* name : {"figure8", "plotter-a4", "poster"}) {
    std::string byName = render(dir, std::string(name) + ".svg", std::string("--config ") + name + kFast);
    std::string byFile = render(dir, "file.svg", "--config " + presets + name + ".toml" + kFast);
    ASSERT_FALSE(byName.empty()) << name;
    EXPECT_TRUE(byName == byFile) << name;
  }
  EXPECT_NE(slurp(dir + "/plotter-a4.svg").find("width=\"297mm\" height=\"210mm\""), std::string::npos);
  EXPECT_NE(slurp(dir + "/poster.svg").find("width=\"420mm\" height=\"594mm\""), std::string::npos);
  EXPECT_TRUE(slurp(dir + "/figure8.svg") == render(dir, "paper.svg", std::string("--style paper") + kFast));
  // A file of that name is read before the preset
  test::writeText(dir + "/poster", "size = \"100,100mm\"\n");
  std::string cwdFirst = "cd " + dir + " && " + HATCH_BINARY + " " + test::dataPath("spot.obj") + " -o " + dir +
                         "/local.svg --config poster" + kFast;
  ASSERT_EQ(std::system(cwdFirst.c_str()), 0);
  EXPECT_NE(slurp(dir + "/local.svg").find("width=\"100mm\" height=\"100mm\""), std::string::npos);
}

TEST(Config, SkipExistingRendersAgainWhenTheConfigChanges) {
  std::string dir = test::tempDir("config");
  fs::create_directories(dir + "/in");
  fs::copy_file(test::dataPath("torus.obj"), dir + "/in/torus.obj");
  test::writeText(dir + "/look.toml", "pen-width = 0.4\n");
  std::string run = dir + "/in -o " + dir + "/out/ --skip-existing --particles 300 --steps 1 --config " + dir +
                    "/look.toml";
  EXPECT_NE(hatch(run, dir).err.find("1 rendered, 0 failed, 0 skipped"), std::string::npos);
  EXPECT_NE(hatch(run, dir).err.find("0 rendered, 0 failed, 1 skipped"), std::string::npos);
  test::writeText(dir + "/look.toml", "pen-width = 0.5\n");
  EXPECT_NE(hatch(run, dir).err.find("1 rendered, 0 failed, 0 skipped"), std::string::npos);
  // The same options given another way are the same stamp
  std::string same = dir + "/in -o " + dir + "/out/ --skip-existing --particles=300 --steps 1 --pen-width 0.50";
  EXPECT_NE(hatch(same, dir).err.find("0 rendered, 0 failed, 1 skipped"), std::string::npos);
}

}  // namespace
}  // namespace hatch
