// The shell recipes of scripts/batch-example.sh run for real (GNU parallel locally
// and through --sshlogin ":" (this machine), find | xargs -P): every model of the
// tree is rendered exactly once over the shards, subfolders mirrored. The Slurm
// script is only checked for syntax (bash -n): no scheduler here.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;
using test::slurp;

const std::string kScripts = fs::path(HATCH_DATA_DIR).parent_path().string() + "/scripts/";

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// in/a.obj, in/b.off (a torus and spot), in/sub/c.obj, in/sub/deeper/d.obj
std::string tree(const std::string& dir) {
  fs::create_directories(dir + "/in/sub/deeper");
  fs::copy_file(test::dataPath("torus.obj"), dir + "/in/a.obj");
  fs::copy_file(test::dataPath("bitorus.off"), dir + "/in/b.off");
  fs::copy_file(test::dataPath("spot.obj"), dir + "/in/sub/c.obj");
  fs::copy_file(test::dataPath("torus.obj"), dir + "/in/sub/deeper/d.obj");
  return dir + "/in";
}

// Runs `recipe` with 3 shards; expects each model drawn once, and each shard's report.
void expectEveryModelOnce(const std::string& recipe, const std::string& env) {
  const std::string dir = test::tempDir("scripts");
  const std::string in = tree(dir), out = dir + "/out";
  const std::string cmd = env + " HATCH=" + HATCH_BINARY + " bash " + kScripts + "batch-example.sh " + recipe + " " +
                          in + " " + out + " 3 --particles 300 --steps 1 >" + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir + "/log.txt");
  for (const char* f : {"a.svg", "b.svg", "sub/c.svg", "sub/deeper/d.svg"})
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << recipe << ": " << f;
  std::string reports;
  for (int k = 1; k <= 3; ++k) reports += slurp(out + "/report-" + std::to_string(k) + ".json");
  for (const char* f : {"/a.obj\"", "/b.off\"", "/sub/c.obj\"", "/sub/deeper/d.obj\""})
    EXPECT_EQ(count(reports, f), 1) << recipe << ": " << f << "\n" << reports;  // one shard drew it
  EXPECT_EQ(count(reports, "\"status\": \"ok\""), 4) << reports;
}

TEST(Scripts, GnuParallelRecipeRendersEveryModelOnce) {
  ASSERT_EQ(std::system("command -v parallel >/dev/null"), 0) << "GNU parallel missing: scripts/install-deps.sh";
  expectEveryModelOnce("parallel", "");
}

TEST(Scripts, GnuParallelHostsRecipeRunsOverSshloginLocalhost) {
  ASSERT_EQ(std::system("command -v parallel >/dev/null"), 0) << "GNU parallel missing: scripts/install-deps.sh";
  expectEveryModelOnce("hosts", "HOSTS=:");  // ":" is GNU parallel's name for this machine, no ssh
}

TEST(Scripts, XargsRecipeRendersEveryModelOnce) { expectEveryModelOnce("xargs", ""); }

TEST(Scripts, ParallelJobLogRecordsEveryShard) {
  const std::string dir = test::tempDir("scripts");
  const std::string in = tree(dir), out = dir + "/out";
  const std::string cmd = std::string("HATCH=") + HATCH_BINARY + " bash " + kScripts + "batch-example.sh parallel " +
                          in + " " + out + " 2 --particles 300 --steps 1 >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string log = slurp(out + "/parallel.log");
  EXPECT_EQ(test::lines(log), 3) << log;  // the header and one line per shard
  EXPECT_NE(log.find("--shard 1/2"), std::string::npos) << log;
  EXPECT_NE(log.find("--shard 2/2"), std::string::npos) << log;
}

TEST(Scripts, SlurmScriptAndRecipesParse) {
  for (const char* script : {"slurm-batch.sbatch", "batch-example.sh", "bench_batch.sh"})
    EXPECT_EQ(std::system(("bash -n " + kScripts + script).c_str()), 0) << script;
  // The slurm recipe prints the job-array script
  const std::string dir = test::tempDir("scripts");
  ASSERT_EQ(std::system(("bash " + kScripts + "batch-example.sh slurm " + dir + " " + dir + "/o >" + dir +
                         "/sbatch.txt").c_str()),
            0);
  EXPECT_NE(slurp(dir + "/sbatch.txt").find("--shard \"$k/$n\""), std::string::npos);
}

}  // namespace
}  // namespace hatch
