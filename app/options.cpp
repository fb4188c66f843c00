#include "options.h"

#include <CLI/CLI.hpp>

#include <sstream>

#include "hatch/core/error.h"
#include "hatch/plot/split_ink.h"

namespace {

// "a,b,c" -> n finite numbers, or a usage error naming the option.
std::vector<double> parseNumbers(const std::string& text, size_t n, const char* option, const char* form) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::istringstream num(item);
    num.imbue(std::locale::classic());
    double x;
    char rest;
    if (!(num >> x) || (num >> rest) || !std::isfinite(x))
      hatch::usageError(std::string(option) + ": expected " + form + ", got '" + text + "'");
    v.push_back(x);
  }
  if (v.size() != n) hatch::usageError(std::string(option) + ": expected " + form + ", got '" + text + "'");
  return v;
}

hatch::Vec3 parseVec3(const std::string& text, const char* option) {
  auto v = parseNumbers(text, 3, option, "X,Y,Z");
  return {v[0], v[1], v[2]};
}

// "W,H" with a unit suffix: mm, in or px (default px).
hatch::PageParams parseSize(const std::string& text) {
  hatch::PageParams page;
  std::string body = text;
  for (const char* unit : {"mm", "in", "px"}) {
    if (body.size() > 2 && body.compare(body.size() - 2, 2, unit) == 0) {
      page.unit = unit;
      body.resize(body.size() - 2);
      break;
    }
  }
  auto v = parseNumbers(body, 2, "--size", "W,H with a unit (mm, in, px)");
  if (!(v[0] > 0 && v[1] > 0)) hatch::usageError("--size: width and height must be positive, got '" + text + "'");
  page.width = v[0];
  page.height = v[1];
  return page;
}

std::vector<hatch::LayerRole> parseLayers(const std::string& text) {
  std::vector<hatch::LayerRole> roles;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    if (name == "outline") roles.push_back(hatch::LayerRole::Outline);
    else if (name == "hatch") roles.push_back(hatch::LayerRole::Hatch);
    else if (name == "cross") roles.push_back(hatch::LayerRole::Cross);
    else if (name == "silhouette") roles.push_back(hatch::LayerRole::Silhouette);
    else hatch::usageError("--layers: unknown layer '" + name + "' (use outline, hatch, cross, silhouette)");
  }
  if (roles.empty()) hatch::usageError("--layers: name at least one layer");
  return roles;
}

void defineCameraOptions(CLI::App& app, CliOptions& o) {
  auto& c = o.params.camera;
  app.add_option(
         "--view", o.view,
         "Camera direction AZ,EL in degrees: azimuth about the up axis from +Z toward +X, elevation above the horizon")
      ->capture_default_str();
  app.add_option("--up", o.up, "Model up axis")->check(CLI::IsMember({"y", "z"}))->capture_default_str();
  app.add_option("--eye", o.eye, "Eye position X,Y,Z in model coordinates (overrides --view; default: none)");
  app.add_option("--target", o.target, "Look-at point X,Y,Z in model coordinates (default: bounding-box centre)");
  app.add_option("--fov", c.fovDeg, "Vertical field of view, degrees (perspective)")->capture_default_str();
  app.add_flag("--ortho", c.orthographic, "Orthographic projection instead of perspective");
  app.add_option("--margin", c.margin, "Free border around the model, page units (negative: 5% of the shorter side)")
      ->capture_default_str();
  app.add_option("--size", o.size, "Page size W,H with unit mm, in or px")->capture_default_str();
  app.add_option("--dpi", o.dpi, "PNG resolution, dots per inch")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--camera-out", o.cameraOut,
                 "Write the exact camera (view and projection matrices) as JSON to this file (default: none)");
}

void defineSolverOptions(CLI::App& app, CliOptions& o) {
  auto& s = o.params.seed;
  auto& p = o.params.sph;
  app.add_option("--particles", s.particles, "Target particle count (particles)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--levels", s.levels, "--seeding loop: force this many Loop subdivision levels (negative: from --particles)")
      ->capture_default_str();
  app.add_option("--seeding", o.seeding,
                 "Particle seeding: uniform (drawn by area on the input's triangles, Poisson-disk thinning) or loop "
                 "(the paper: every vertex of the Loop-refined mesh)")
      ->check(CLI::IsMember({"uniform", "loop"}))
      ->capture_default_str();
  app.add_option("--seed", s.seed, "Random seed for the seeding (an integer)")->capture_default_str();
  app.add_option("--field", o.field,
                 "Direction field: sph (the fluid), projected (gravity projected on the surface), curvature (principal "
                 "directions)")
      ->check(CLI::IsMember({"sph", "projected", "curvature"}))
      ->capture_default_str();
  app.add_option("--steps", p.steps, "SPH solver steps (count)")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--dt", p.dt, "Time step, seconds (negative: CFL limit 0.25 h / c)")->capture_default_str();
  app.add_option("--sound-speed", p.soundSpeed,
                 "Speed of sound c, model units per second (negative: 10 x the expected speed)")
      ->capture_default_str();
  app.add_option("--rho0", p.rho0, "Reference density rho0, mass per unit surface area (masses are rho0 x area)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--smoothing", p.smoothing, "Smoothing length h as a multiple of the particle spacing")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--xsph", p.xsph, "XSPH epsilon, dimensionless in [0, 1] (0: no velocity smoothing)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--gravity", p.gravity,
                 "Gravity magnitude, bounding-box diagonals per second squared (direction: the view)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--kernel", o.kernel, "SPH kernel: m5 (Morris quartic spline) or liu (Liu's quartic)")
      ->check(CLI::IsMember({"m5", "liu"}))
      ->capture_default_str();
  app.add_option("--frames", o.params.frames,
                 "Also write the drawing after every K solver steps (OUT-0010.svg, ...; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--threads", o.params.threads,
                 "Threads for every parallel stage (0: all cores); the output does not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

void defineIllustrationOptions(CLI::App& app, CliOptions& o) {
  auto& i = o.params.illustration;
  app.add_option("--style", o.style,
                 "Strokes: lines (continuous evenly spaced hatching) or paper (short segments at particles)")
      ->check(CLI::IsMember({"lines", "paper"}))
      ->capture_default_str();
  app.add_option("--normals", o.normals, "Normal for the cross field: triangle (n_T) or sph (eq. 7)")
      ->check(CLI::IsMember({"triangle", "sph"}))
      ->capture_default_str();
  app.add_option("--light", o.light,
                 "Light direction X,Y,Z toward the scene, model coordinates (default: along the view)");
  app.add_flag("--shadows", i.shadows,
               "Cast shadows from --light: what the light does not reach is cross-hatched at the darkest tone");
  app.add_option("--theta1", i.theta1,
                 "Tone threshold on the cosine d = -<view, n> in [-1, 1]: above it a highlight (no ink)")
      ->capture_default_str();
  app.add_option("--theta2", i.theta2, "Tone threshold on the cosine d: below it a shadow (cross-hatching)")
      ->capture_default_str();
  app.add_option("--silhouette-band", i.silhouetteBand,
                 "Cosine d below which the surface is a silhouette (thick strokes)")
      ->capture_default_str();
  app.add_option("--silhouette-width", i.silhouetteWidth, "Thick stroke width, mm (PDF/PNG)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--silhouette-passes", i.silhouettePasses,
                 "Parallel offset passes of a thick stroke (SVG, plotter; count)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--pen-width", i.penWidth, "Pen width, mm")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--spacing", i.spacing, "Line spacing in midtones, mm (lines style; shadows are denser)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--segment-length", i.segmentLength, "Segment length, mm (paper style)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--tone-map", o.toneMap,
                 "Tonal value map: paper (the paper's steps), smooth, triple, or a TOML file "
                 "(default: smooth)");
  app.add_option("--tone-out", o.toneOut,
                 "Write the target tone (black = full ink) as a grey PNG with the drawing's camera, --dpi");
  app.add_option("--min-line", i.minLength, "Shortest hatching line, mm (lines style)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--min-stroke", o.params.minStroke, "Fragments shorter than this are dropped, mm")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--creases", o.params.outline.creaseAngleDeg,
                 "Draw edges whose faces meet at more than DEG degrees (outline layer; 180: none)")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  app.add_option("--layers", o.layers, "Layers to write, comma-separated: outline, hatch, cross, silhouette")
      ->capture_default_str();
}

void definePlotterOptions(CLI::App& app, CliOptions& o) {
  app.add_option("--plotter", o.plotter, "Plotter profile: a name (axidraw-v3, axidraw-a3, grbl) or a TOML file; "
                 "--stats then estimates the plot time (default axidraw-v3)");
  app.add_option("--paper", o.paper, "Page in mm: a4, a3, letter or WxHmm, optionally ,landscape; must fit the "
                 "plotter's envelope (default: none, --size)")->excludes(app.get_option("--size"));
  app.add_option("--split-ink", o.splitInk, "Cut each pen's layer into consecutive parts drawing at most this much "
                 "ink, m or mm (50m, 10m, 500mm; default: no cut)");
  app.add_option("--pens-by", o.pensBy, "Hatch, cross and silhouette pens per OBJ material (usemtl), OBJ group "
                 "(g/o) or face colour (PLY red/green/blue, OBJ material Kd) (default: one set of pens)")
      ->check(CLI::IsMember({"material", "group", "color"}));
  app.add_flag("--preview-travel", o.previewTravel, "PDF/PNG: draw the pen-up moves, thin and pink, over the strokes");
}

// The plotter profile: the one named, or axidraw-v3 when --stats or --paper needs one.
std::optional<hatch::PlotterProfile> plotterFor(const CliOptions& o) {
  if (o.plotter.empty() && !o.stats && o.paper.empty()) return std::nullopt;
  return hatch::loadPlotterProfile(o.plotter.empty() ? "axidraw-v3" : o.plotter, o.plotterDirs);
}

hatch::PageParams pageFor(const CliOptions& o, const std::optional<hatch::PlotterProfile>& plotter) {
  if (o.paper.empty()) return parseSize(o.size);
  const hatch::PaperSize paper = hatch::parsePaper(o.paper);
  if (!hatch::paperFits(paper, *plotter)) {
    std::ostringstream why;
    why << "--paper " << o.paper << " (" << paper.width << " x " << paper.height << " mm) does not fit the "
        << plotter->name << " envelope (" << plotter->envelopeWidth << " x " << plotter->envelopeHeight << " mm)";
    if (hatch::paperFits({paper.height, paper.width, ""}, *plotter))
      why << ": use --paper " << o.paper.substr(0, o.paper.find(','))
          << (paper.width < paper.height ? ",landscape" : ",portrait");
    hatch::usageError(why.str());
  }
  hatch::PageParams page;
  page.width = paper.width;
  page.height = paper.height;
  page.unit = "mm";
  return page;
}

}  // namespace

void defineOptions(CLI::App& app, CliOptions& o) {
  app.add_option("models", o.inputs, "Input models (OBJ, PLY, STL, OFF), or folders searched for them (required)");
  app.add_option("-o,--output", o.output,
                 "Output drawing: .svg, .hpgl (or .plt), .pdf or .png; or a folder (ending in /) for a batch "
                 "(required)");
  app.add_flag("--stats", o.stats, "Print one JSON object of statistics on stdout after the run");
  app.add_flag("-v,--verbose", o.verbose, "Progress on stderr");
  app.set_version_flag("--version", std::string("hatch ") + HATCH_VERSION);
  defineCameraOptions(app, o);
  defineSolverOptions(app, o);
  defineIllustrationOptions(app, o);
  defineBatchOptions(app, o.batch);
  definePlotterOptions(app, o);
}

hatch::RenderParams toRenderParams(const CliOptions& o) {
  hatch::RenderParams p = o.params;
  auto angles = parseNumbers(o.view, 2, "--view", "AZ,EL in degrees");
  p.camera.azimuthDeg = angles[0];
  p.camera.elevationDeg = angles[1];
  p.camera.up = o.up[0];
  if (!o.eye.empty()) p.camera.eye = parseVec3(o.eye, "--eye");
  if (!o.target.empty()) p.camera.target = parseVec3(o.target, "--target");
  if (p.camera.target && !p.camera.eye) hatch::usageError("--target needs --eye");
  p.plotter = plotterFor(o);
  p.page = pageFor(o, p.plotter);
  if (!o.toneOut.empty()) {  // the target tone at the PNG's resolution (--dpi)
    const double px = p.page.unit == "px" ? 1.0 : p.page.unit == "mm" ? o.dpi / 25.4 : o.dpi;
    p.illustration.targetToneCols = std::clamp(static_cast<int>(std::lround(p.page.width * px)), 1, 8192);
  }
  if (!o.splitInk.empty()) p.splitInkMm = hatch::parseInkLength(o.splitInk);
  p.partsBy = o.pensBy == "material" ? hatch::PartsBy::Material
              : o.pensBy == "group"  ? hatch::PartsBy::Group
              : o.pensBy == "color"  ? hatch::PartsBy::Color : hatch::PartsBy::None;
  if (!o.light.empty()) {
    p.illustration.light = parseVec3(o.light, "--light");
    if (p.illustration.light->norm() == 0) hatch::usageError("--light: the direction must not be zero");
  }
  p.seed.mode = o.seeding == "loop" ? hatch::SeedingMode::Loop : hatch::SeedingMode::Uniform;
  p.sph.kernel = o.kernel == "liu" ? hatch::KernelType::Liu : hatch::KernelType::M5;
  p.field = o.field == "projected" ? hatch::FieldSource::Projected
            : o.field == "curvature" ? hatch::FieldSource::Curvature : hatch::FieldSource::Sph;
  p.illustration.style = o.style == "paper" ? hatch::StrokeStyle::Paper : hatch::StrokeStyle::Lines;
  if (!o.toneMap.empty()) {
    const auto& i = p.illustration;
    p.illustration.toneMap = hatch::loadToneMap(o.toneMap, i.theta1, i.theta2, i.penWidth, i.spacing, i.crossSpacing);
  }
  p.illustration.normals = o.normals == "sph" ? hatch::NormalSource::Sph : hatch::NormalSource::Triangle;
  p.layers = parseLayers(o.layers);
  return p;
}
