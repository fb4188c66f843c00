// Jobs that cannot fit are refused before the memory is taken, with a message that
// says why: a header claiming more elements than the file holds, --particles beyond
// this machine's memory, a page whose depth buffer would not fit. Each test runs in
// its own process (gtest_discover_tests), so RUSAGE_CHILDREN's peak is hatch's own.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "cli_run.h"
#include "mesh_suite.h"

namespace hatch {
namespace {

using test::hatch;
using test::writeText;

// Peak resident memory of the children run so far, in MB.
double childPeakMb() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss / 1024.0;
}

void expectRefused(const std::string& args, int code, const std::string& cause, const std::string& dir) {
  const auto r = hatch(args, dir);
  EXPECT_EQ(r.code, code) << args << "\n" << r.err;
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(cause), std::string::npos) << r.err;
  EXPECT_LT(childPeakMb(), 200) << "refused only after taking memory";
}

TEST(Limits, AHeaderClaimingMoreElementsThanTheFileHoldsIsRefused) {
  const std::string dir = test::tempDir("limits");
  const std::string tail = " -o " + dir + "/out.svg";
  writeText(dir + "/vertices.ply", "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                                   "property float z\nend_header\n0 0 0\n");
  writeText(dir + "/both.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 2000000000\n"
                               "property list uchar int vertex_indices\nend_header\n" + std::string(12, '\0'));
  writeText(dir + "/counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n3 0 0 0\n");
  for (const char* file : {"/vertices.ply", "/both.ply", "/counts.off"})
    expectRefused(dir + file + tail, 1, "more elements than the file holds", dir);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.svg"));
}

TEST(Limits, ParticlesBeyondMemoryAreAUsageError) {
  const std::string dir = test::tempDir("limits");
  expectRefused(test::dataPath("spot.obj") + " -o " + dir + "/out.svg --particles 2000000000", 2,
                "--particles 2000000000 needs about 2048.0 GB of memory, more than this machine's", dir);
  expectRefused(test::dataPath("spot.obj") + " -o " + dir + "/out.svg --particles 2000000000 --seeding loop", 2,
                "of memory", dir);
}

TEST(Limits, ATurntableOfMoreViewsThanNamesIsAUsageError) {
  const std::string dir = test::tempDir("limits");
  expectRefused(test::dataPath("spot.obj") + " -o " + dir + "/turn/ --turntable 2000000000", 2,
                "--turntable must be in 1..36000, got 2000000000", dir);
  EXPECT_FALSE(std::filesystem::exists(dir + "/turn"));
}

TEST(Limits, APageTooLargeForTheDepthBufferIsRefusedBeforeLoading) {
  const std::string dir = test::tempDir("limits");
  // The model does not exist: the page is refused before anything is read.
  expectRefused(dir + "/none.obj -o " + dir + "/out.svg --size 100000,100000mm", 2,
                "--size: the page needs a 377953 x 377953 pixel depth buffer", dir);
  const auto ok = hatch(test::dataPath("spot.obj") + " -o " + dir + "/a4.svg --size 210,297mm --particles 300 --steps 1", dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
}

}  // namespace
}  // namespace hatch
