// --shadows through the real binary, on the sphere over a plane lit from above
// (mesh_suite.h, sphereOverPlane: its shadow is the disc x^2 + y^2 < 1 of z = 0).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>

#include "cli_run.h"
#include "mesh_suite.h"
#include "png_pixels.h"
#include "svg_layers.h"

namespace hatch::test {
namespace {

namespace fs = std::filesystem;

const char* kScene = " --up z --view 0,55 --light 0,0,-1 --particles 4000 --steps 5";

// --camera-out's matrices: model point -> drawing (pixel) coordinates, and the eye.
struct CameraFile {
  std::array<double, 16> view{}, projection{};
  double width = 0, height = 0;

  explicit CameraFile(const std::string& json) {
    auto numbers = [&](const std::string& key, std::array<double, 16>& m) {
      const size_t open = json.find('[', json.find("\"" + key + "\""));
      std::stringstream in(json.substr(open + 1, json.find(']', open) - open - 1));
      std::string item;
      for (double& v : m) {
        std::getline(in, item, ',');
        v = std::stod(item);
      }
    };
    numbers("view", view);
    numbers("projection", projection);
    width = std::stod(json.substr(json.find(':', json.find("\"width\"")) + 1));
    height = std::stod(json.substr(json.find(':', json.find("\"height\"")) + 1));
  }
  std::array<double, 2> toDrawing(double x, double y, double z) const {
    const double p[4] = {x, y, z, 1.0};
    double eye[4] = {0, 0, 0, 0}, clip[4] = {0, 0, 0, 0};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) eye[r] += view[4 * r + c] * p[c];
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) clip[r] += projection[4 * r + c] * eye[c];
    return {(clip[0] / clip[3] + 1.0) * 0.5 * width, (1.0 - clip[1] / clip[3]) * 0.5 * height};
  }
  // The eye in model coordinates: -R^T t of the rigid view matrix.
  std::array<double, 3> eye() const {
    std::array<double, 3> e{};
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) e[c] -= view[4 * r + c] * view[4 * r + 3];
    return e;
  }
};

// Whether the plane point (x, y, 0) is seen clear of the sphere (centre (0, 0, 1.6),
// radius 1): the segment toward the eye passes farther than `clearance` from the centre.
bool clearOfTheSphere(const CameraFile& cam, double x, double y, double clearance) {
  const auto e = cam.eye();
  const double d[3] = {e[0] - x, e[1] - y, e[2]}, c[3] = {-x, -y, 1.6};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double t = std::clamp((c[0] * d[0] + c[1] * d[1] + c[2] * d[2]) / dd, 0.0, 1.0);
  const double q[3] = {t * d[0] - c[0], t * d[1] - c[1], t * d[2] - c[2]};
  return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] > clearance * clearance;
}

// Mean darkness (0 white, 1 black) of a PNG at the plane points clear of the sphere
// whose distance from the z axis lies in [r0, r1), on a 0.04 grid; and their count.
std::pair<double, int> darknessOnThePlane(const std::string& png, const CameraFile& cam, double r0, double r1) {
  const auto pixels = readPng(png);
  double sum = 0.0;
  int count = 0;
  for (double x = -2.9; x <= 2.9; x += 0.04)
    for (double y = -2.9; y <= 2.9; y += 0.04) {
      const double r = std::hypot(x, y);
      if (r < r0 || r >= r1 || !clearOfTheSphere(cam, x, y, 1.25)) continue;
      const auto p = cam.toDrawing(x, y, 0.0);
      const int i = static_cast<int>(p[0]), j = static_cast<int>(p[1]);
      if (j < 0 || i < 0 || j >= static_cast<int>(pixels.size()) || i >= static_cast<int>(pixels[j].size())) continue;
      const Rgb& px = pixels[j][i];
      sum += 1.0 - (px.r + px.g + px.b) / (3.0 * 255.0);
      ++count;
    }
  return {count > 0 ? sum / count : 0.0, count};
}

TEST(Shadows, TheSphereShadowsThePlaneThroughTheBinary) {
  const std::string dir = tempDir("shadows");
  writeText(dir + "/scene.obj", objText(sphereOverPlane()));
  const std::string model = dir + "/scene.obj";
  for (const std::string& flag : {std::string(" --shadows"), std::string("")}) {
    const std::string tag = flag.empty() ? "plain" : "shadows";
    CliRun svg = hatch(model + " -o " + dir + "/" + tag + ".svg --tone-out " + dir + "/" + tag + "-tone.png" +
                           " --camera-out " + dir + "/cam.json" + kScene + flag,
                       dir);
    ASSERT_EQ(svg.code, 0) << svg.err;
    CliRun png = hatch(model + " -o " + dir + "/" + tag + ".png --layers hatch,cross,silhouette" + kScene + flag, dir);
    ASSERT_EQ(png.code, 0) << png.err;
  }
  const CameraFile cam(slurp(dir + "/cam.json"));
  // The drawing: cross-hatched under the sphere with --shadows, white without.
  const auto disc = darknessOnThePlane(dir + "/shadows.png", cam, 0.0, 0.8);
  const auto lit = darknessOnThePlane(dir + "/shadows.png", cam, 1.3, 2.8);
  const auto plain = darknessOnThePlane(dir + "/plain.png", cam, 0.0, 0.8);
  ASSERT_GT(disc.second, 50);
  ASSERT_GT(lit.second, 1000);
  EXPECT_GT(disc.first, 0.3);
  EXPECT_GT(disc.first, 10.0 * lit.first + 0.1);
  EXPECT_LT(plain.first, 0.05);
  // The target tone holds the shadow: dark in the disc, white on the lit plane.
  EXPECT_GT(darknessOnThePlane(dir + "/shadows-tone.png", cam, 0.0, 0.8).first, 0.6);
  EXPECT_LT(darknessOnThePlane(dir + "/shadows-tone.png", cam, 1.3, 2.8).first, 0.01);
  EXPECT_LT(darknessOnThePlane(dir + "/plain-tone.png", cam, 0.0, 0.8).first, 0.01);
  // No outline is drawn along the shadow: the outline layer is the same without it.
  const auto a = svgLayers(slurp(dir + "/shadows.svg")), b = svgLayers(slurp(dir + "/plain.svg"));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a[0].label, "1 outline");
  ASSERT_EQ(a[0].strokes.size(), b[0].strokes.size());
  for (size_t i = 0; i < a[0].strokes.size(); ++i) EXPECT_EQ(a[0].strokes[i].points, b[0].strokes[i].points);
  // The provenance records the option.
  EXPECT_NE(slurp(dir + "/shadows.svg").find(" shadows=true"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/plain.svg").find("shadows="), std::string::npos);
}

// Without --light the light is along the view and reaches everything the eye sees:
// --shadows could change nothing, so it is refused (exit 2, one line, no file).
TEST(Shadows, WithoutALightIsAUsageError) {
  const std::string dir = tempDir("shadows");
  CliRun r = hatch(dataPath("spot.obj") + " -o " + dir + "/s.svg --shadows", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--light"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/s.svg"));
}

// --print-config carries the flag, and a config file sets it.
TEST(Shadows, ConfigFilesCarryTheFlag) {
  const std::string dir = tempDir("shadows");
  CliRun printed = hatch("--print-config --light 0,-1,0 --shadows", dir);
  ASSERT_EQ(printed.code, 0) << printed.err;
  EXPECT_NE(printed.out.find("\nshadows = true\n"), std::string::npos) << printed.out;
  writeText(dir + "/look.toml", printed.out);
  const std::string fast = " --particles 1500 --steps 5";
  ASSERT_EQ(hatch(dataPath("spot.obj") + " -o " + dir + "/c.svg --config " + dir + "/look.toml" + fast, dir).code, 0);
  ASSERT_EQ(hatch(dataPath("spot.obj") + " -o " + dir + "/d.svg --light 0,-1,0 --shadows" + fast, dir).code, 0);
  EXPECT_EQ(svgBody(slurp(dir + "/c.svg")), svgBody(slurp(dir + "/d.svg")));
  EXPECT_NE(slurp(dir + "/c.svg").find(" shadows=true"), std::string::npos);
}

}  // namespace
}  // namespace hatch::test
