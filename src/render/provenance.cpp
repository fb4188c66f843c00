// Canonical provenance: the parameters that decide the drawing, printed so that
// the text depends on their values only (not on how options were typed).

#include "hatch/render/provenance.h"

#include <charconv>

#include "hatch/core/hash.h"

namespace hatch {
namespace {

// "name=value" tokens separated by single spaces.
class Tokens {
 public:
  void add(const char* name, const std::string& value) {
    if (!text_.empty()) text_ += ' ';
    text_ += name;
    text_ += '=';
    text_ += value;
  }
  void add(const char* name, double v) { add(name, number(v)); }
  void add(const char* name, int v) { add(name, std::to_string(v)); }
  void add(const char* name, unsigned v) { add(name, std::to_string(v)); }
  void add(const char* name, bool v) { add(name, std::string(v ? "true" : "false")); }
  void add(const char* name, const Vec3& v) { add(name, number(v.x()) + "," + number(v.y()) + "," + number(v.z())); }
  void add(const char* name, const std::optional<Vec3>& v) {
    if (v) add(name, *v);
    else add(name, std::string("none"));
  }
  const std::string& text() const { return text_; }

  // Shortest text that reads back as the same double; -0 is written as 0.
  static std::string number(double v) {
    if (v == 0) v = 0;
    char buf[32];
    auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
    return std::string(buf, end);
  }

 private:
  std::string text_;
};

const char* layerName(LayerRole r) {
  switch (r) {
    case LayerRole::Outline: return "outline";
    case LayerRole::Hatch: return "hatch";
    case LayerRole::Cross: return "cross";
    case LayerRole::Silhouette: return "silhouette";
  }
  return "?";
}

void addCameraAndSeed(Tokens& t, const RenderParams& p) {
  const CameraParams& c = p.camera;
  t.add("page", Tokens::number(p.page.width) + "," + Tokens::number(p.page.height) + p.page.unit);
  t.add("camera.azimuth", c.azimuthDeg);
  t.add("camera.elevation", c.elevationDeg);
  t.add("camera.up", std::string(1, c.up));
  t.add("camera.eye", c.eye);
  t.add("camera.target", c.target);
  t.add("camera.fov", c.fovDeg);
  t.add("camera.orthographic", c.orthographic);
  t.add("camera.margin", c.margin);
  const SeedParams& s = p.seed;
  t.add("seed.mode", std::string(s.mode == SeedingMode::Loop ? "loop" : "uniform"));
  t.add("seed.particles", s.particles);
  t.add("seed.levels", s.levels);
  t.add("seed.seed", s.seed);
}

void addSph(Tokens& t, const RenderParams& p) {
  const SphParams& s = p.sph;
  t.add("field", std::string(p.field == FieldSource::Sph ? "sph" : p.field == FieldSource::Projected ? "projected" : "curvature"));
  t.add("sph.steps", s.steps);
  t.add("sph.dt", s.dt);
  t.add("sph.soundSpeed", s.soundSpeed);
  t.add("sph.rho0", s.rho0);
  t.add("sph.smoothing", s.smoothing);
  t.add("sph.xsph", s.xsph);
  t.add("sph.gravity", s.gravity);
  t.add("sph.gravityDirection", s.gravityDirection);
  t.add("sph.kernel", std::string(s.kernel == KernelType::Liu ? "liu" : "m5"));
  t.add("sph.sphNormals", s.sphNormals);
  t.add("sph.neighbourSkin", s.neighbourSkin);
}

void addIllustration(Tokens& t, const IllustrationParams& i) {
  t.add("theta1", i.theta1);
  t.add("theta2", i.theta2);
  t.add("silhouetteBand", i.silhouetteBand);
  t.add("light", i.light);
  if (i.shadows) t.add("shadows", i.shadows);
  t.add("normals", std::string(i.normals == NormalSource::Sph ? "sph" : "triangle"));
  t.add("style", std::string(i.style == StrokeStyle::Paper ? "paper" : "lines"));
  t.add("unitsPerMm", i.unitsPerMm);
  t.add("penWidth", i.penWidth);
  t.add("silhouetteWidth", i.silhouetteWidth);
  t.add("silhouettePasses", i.silhouettePasses);
  t.add("segmentLength", i.segmentLength);
  t.add("spacing", i.spacing);
  t.add("toneMap", describeToneMap(toneMapFor(i)));
  t.add("minLength", i.minLength);
  t.add("crossSpacing", i.crossSpacing);
}

void addOutlineAndLayers(Tokens& t, const RenderParams& p) {
  const OutlineParams& o = p.outline;
  t.add("outline.width", o.width);
  t.add("outline.sampleStep", o.sampleStep);
  t.add("outline.depthTolerance", o.depthTolerance ? Tokens::number(*o.depthTolerance) : std::string("none"));
  t.add("outline.smoothContours", o.smoothContours);
  t.add("outline.creaseAngle", o.creaseAngleDeg);
  t.add("minStroke", p.minStroke);
  t.add("splitInkMm", p.splitInkMm);
  static const char* const kPartsBy[] = {"none", "material", "group", "color"};
  t.add("pensBy", std::string(kPartsBy[static_cast<int>(p.partsBy)]));
  std::string layers;
  for (LayerRole r : p.layers) layers += (layers.empty() ? "" : ",") + std::string(layerName(r));
  t.add("layers", layers);
}

}  // namespace

std::string canonicalParams(const RenderParams& p) {
  Tokens t;
  addCameraAndSeed(t, p);
  addSph(t, p);
  addIllustration(t, p.illustration);
  addOutlineAndLayers(t, p);
  return t.text();
}

std::string provenance(const std::string& modelFileName, std::uint64_t modelHash, const RenderParams& params) {
  return std::string("hatch ") + hatchVersion() + "; model " + modelFileName + " fnv1a64 " + hex64(modelHash) + "; " +
         canonicalParams(params);
}

const char* hatchVersion() { return HATCH_VERSION; }

}  // namespace hatch
