// The SVG reader of `hatch compare`: pugixml for the XML, a walk of the element tree
// composing transforms, shapes to polylines in page millimetres.

#include "hatch/compare/plot_svg.h"

#include <pugixml.hpp>

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "hatch/core/error.h"
#include "svg_geometry.h"

namespace hatch {
namespace {

using detail::Affine;
using detail::Polylines;

constexpr double kStepMm = 0.2;      // curves are flattened into pieces of about this length
constexpr int kMaxUseDepth = 8;      // <use> inside <use>: deeper chains (or cycles) are not followed
constexpr double kMmPerPx = 25.4 / 96;
constexpr int kMaxDepth = 512;       // nested groups: deeper files are refused (the walk recurses)

[[noreturn]] void fail(const std::string& name, const std::string& why, std::int64_t offset = -1) {
  throw Error(Error::Kind::Input, name, why, 0, offset);
}

// The attribute whose name, after any namespace prefix, is `local` ("label" matches inkscape:label).
pugi::xml_attribute localAttribute(const pugi::xml_node& n, const char* local) {
  for (pugi::xml_attribute a : n.attributes()) {
    const char* name = a.name();
    const char* colon = std::strrchr(name, ':');
    if (std::strcmp(colon ? colon + 1 : name, local) == 0) return a;
  }
  return {};
}

std::string_view localName(const pugi::xml_node& n) {
  std::string_view name = n.name();
  const size_t colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

// A length in user units (px): a number with an optional absolute unit; nullopt for
// a missing value or a percentage.
std::optional<double> userLength(const char* text) {
  std::string_view s(text);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (s.empty() || s.back() == '%') return std::nullopt;
  struct Unit { const char* name; double px; };
  static const Unit units[] = {{"mm", 96 / 25.4}, {"cm", 960 / 25.4}, {"in", 96}, {"pt", 96.0 / 72},
                               {"pc", 16}, {"px", 1}};
  double scale = 1;
  for (const Unit& u : units) {
    if (s.size() > 2 && s.substr(s.size() - 2) == u.name) {
      scale = u.px;
      s.remove_suffix(2);
      break;
    }
  }
  const std::vector<double> v = detail::parseNumberList(s);
  if (v.size() != 1) throw std::invalid_argument(std::string("malformed length '") + text + "'");
  return v[0] * scale;
}

double lengthAttr(const pugi::xml_node& n, const char* name) {
  return userLength(n.attribute(name).value()).value_or(0.0);
}

bool hidden(const pugi::xml_node& n) {
  if (std::strcmp(n.attribute("display").value(), "none") == 0) return true;
  std::string style = n.attribute("style").value();
  style.erase(std::remove_if(style.begin(), style.end(), [](unsigned char c) { return std::isspace(c); }), style.end());
  return style.find("display:none") != std::string::npos;
}

bool isLayer(const pugi::xml_node& n) {
  return localName(n) == "g" && std::strcmp(localAttribute(n, "groupmode").value(), "layer") == 0;
}

// The element after `n` in document order (depth first), without recursion.
pugi::xml_node nextInDocument(pugi::xml_node n) {
  if (n.first_child()) return n.first_child();
  while (n && !n.next_sibling()) n = n.parent();
  return n ? n.next_sibling() : pugi::xml_node();
}

class Reader {
 public:
  Reader(const pugi::xml_document& doc, std::string name) : doc_(doc), name_(std::move(name)) {}

  PlotDrawing read(const pugi::xml_node& root) {
    const Affine page = pageTransform(root);
    walk(root, page, nullptr, 0);
    if (!(drawing_.width > 0 && drawing_.height > 0)) {  // no size given: the extent from the origin
      for (const PlotLayer& l : drawing_.layers)
        for (const auto& s : l.strokes)
          for (const Vec2& p : s) drawing_.width = std::max(drawing_.width, p.x()), drawing_.height = std::max(drawing_.height, p.y());
    }
    return std::move(drawing_);
  }

 private:
  // viewBox -> page mm, with preserveAspectRatio "none" or centred meet (the default).
  Affine pageTransform(const pugi::xml_node& root) {
    const std::optional<double> w = userLength(root.attribute("width").value());
    const std::optional<double> h = userLength(root.attribute("height").value());
    const std::vector<double> vb = detail::parseNumberList(root.attribute("viewBox").value());
    if (!vb.empty() && vb.size() != 4) throw std::invalid_argument("viewBox needs 4 numbers");
    const bool hasBox = vb.size() == 4 && vb[2] > 0 && vb[3] > 0;
    drawing_.width = (w ? *w : hasBox ? vb[2] : 0) * kMmPerPx;
    drawing_.height = (h ? *h : hasBox ? vb[3] : 0) * kMmPerPx;
    if (!hasBox) return Affine{kMmPerPx, 0, 0, kMmPerPx, 0, 0};
    double sx = drawing_.width / vb[2], sy = drawing_.height / vb[3];
    if (!w && !h) sx = sy = kMmPerPx;
    else if (!w) sx = sy;
    else if (!h) sy = sx;
    if (std::string_view(root.attribute("preserveAspectRatio").value()).find("none") == std::string_view::npos) {
      const double s = std::min(sx, sy);
      const double ex = 0.5 * (drawing_.width - s * vb[2]), ey = 0.5 * (drawing_.height - s * vb[3]);
      return Affine{s, 0, 0, s, ex - s * vb[0], ey - s * vb[1]};
    }
    return Affine{sx, 0, 0, sy, -sx * vb[0], -sy * vb[1]};
  }

  PlotLayer& layerNamed(const std::string& name) {
    for (PlotLayer& l : drawing_.layers)
      if (l.name == name) return l;
    drawing_.layers.push_back({name, {}});
    return drawing_.layers.back();
  }

  static std::string layerLabel(const pugi::xml_node& n) {
    const char* label = localAttribute(n, "label").value();
    return *label ? label : n.attribute("id").value();
  }

  void walk(const pugi::xml_node& n, const Affine& parent, PlotLayer* layer, int useDepth) {
    if (++depth_ > kMaxDepth) fail(name_, "elements nested deeper than " + std::to_string(kMaxDepth));
    for (pugi::xml_node child : n.children()) {
      if (child.type() != pugi::node_element || hidden(child)) continue;
      if (useDepth > 0) countPlacement();
      const std::string_view tag = localName(child);
      if (tag == "defs" || tag == "symbol" || tag == "clipPath" || tag == "mask" || tag == "marker" ||
          tag == "pattern" || tag == "metadata" || tag == "title" || tag == "desc" || tag == "style" || tag == "text")
        continue;
      const Affine m = parent * detail::parseTransform(child.attribute("transform").value());
      PlotLayer* target = layer;
      if (!target && isLayer(child)) target = &layerNamed(layerLabel(child));
      if (tag == "g" || tag == "svg" || tag == "a" || tag == "switch") walk(child, m, target, useDepth);
      else if (tag == "use") use(child, m, target, useDepth);
      else emit(target, shape(child, tag, m));
    }
    --depth_;
  }

  void use(const pugi::xml_node& n, const Affine& m, PlotLayer* layer, int useDepth) {
    const char* href = localAttribute(n, "href").value();
    if (*href != '#' || useDepth >= kMaxUseDepth) return;
    if (ids_.empty())
      for (pugi::xml_node x = doc_.first_child(); x; x = nextInDocument(x))
        if (x.attribute("id")) ids_.emplace(x.attribute("id").value(), x);
    const auto found = ids_.find(href + 1);
    if (found == ids_.end() || found->second == n) return;
    const pugi::xml_node ref = found->second;
    countPlacement();
    const Affine at = m * Affine{1, 0, 0, 1, lengthAttr(n, "x"), lengthAttr(n, "y")};
    const Affine placed = at * detail::parseTransform(ref.attribute("transform").value());
    const std::string_view tag = localName(ref);
    if (tag == "g" || tag == "symbol" || tag == "svg") walk(ref, placed, layer, useDepth + 1);
    else if (tag == "use") use(ref, placed, layer, useDepth + 1);
    else emit(layer, shape(ref, tag, placed));
  }

  void countPlacement() {
    if (++placements_ > kMaxUsePlacements)
      fail(name_, "<use> references expand to more than " + std::to_string(kMaxUsePlacements) +
                      " elements (nested <use> multiply them)");
  }

  Polylines shape(const pugi::xml_node& n, std::string_view tag, const Affine& m) {
    Polylines out;
    if (tag == "path") detail::parsePathData(n.attribute("d").value(), m, kStepMm, out);
    else if (tag == "polyline" || tag == "polygon") {
      const std::vector<double> v = detail::parseNumberList(n.attribute("points").value());
      std::vector<Vec2> pts;
      for (size_t i = 0; i + 1 < v.size(); i += 2) pts.push_back(m(Vec2(v[i], v[i + 1])));
      if (tag == "polygon" && pts.size() > 1) pts.push_back(pts.front());
      if (!pts.empty()) out.push_back(std::move(pts));
    } else if (tag == "line") {
      out.push_back({m(Vec2(lengthAttr(n, "x1"), lengthAttr(n, "y1"))), m(Vec2(lengthAttr(n, "x2"), lengthAttr(n, "y2")))});
    } else if (tag == "rect") {
      const double x = lengthAttr(n, "x"), y = lengthAttr(n, "y"), w = lengthAttr(n, "width"), h = lengthAttr(n, "height");
      if (w > 0 && h > 0) out.push_back({m(Vec2(x, y)), m(Vec2(x + w, y)), m(Vec2(x + w, y + h)), m(Vec2(x, y + h)), m(Vec2(x, y))});
    } else if (tag == "circle" || tag == "ellipse") {
      const double rx = lengthAttr(n, tag == "circle" ? "r" : "rx"), ry = lengthAttr(n, tag == "circle" ? "r" : "ry");
      auto pts = detail::ellipsePoints(Vec2(lengthAttr(n, "cx"), lengthAttr(n, "cy")), rx, ry, m, kStepMm);
      if (!pts.empty()) out.push_back(std::move(pts));
    }
    return out;
  }

  void emit(PlotLayer* layer, Polylines lines) {
    if (lines.empty()) return;
    PlotLayer& l = layer ? *layer : layerNamed("");
    for (auto& s : lines) {
      for (const Vec2& p : s)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) fail(name_, "a coordinate is not finite after the transforms");
      points_ += s.size();
      if (points_ > kMaxPlotPoints) fail(name_, "more than " + std::to_string(kMaxPlotPoints) + " points");
      l.strokes.push_back(std::move(s));
    }
  }

  const pugi::xml_document& doc_;
  std::string name_;
  PlotDrawing drawing_;
  size_t points_ = 0;
  size_t placements_ = 0;  // elements placed through <use> so far (kMaxUsePlacements)
  int depth_ = 0;
  std::unordered_map<std::string, pugi::xml_node> ids_;  // built at the first <use>
};

}  // namespace

PlotDrawing parsePlotSvg(std::string_view text, const std::string& name) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!parsed) fail(name, std::string("not well-formed XML (") + parsed.description() + ")", parsed.offset);
  const pugi::xml_node root = doc.document_element();
  if (localName(root) != "svg") fail(name, "not an SVG file (the root element is <" + std::string(root.name()) + ">)");
  try {
    return Reader(doc, name).read(root);
  } catch (const std::invalid_argument& e) {
    fail(name, e.what());
  }
}

PlotDrawing readPlotSvg(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "file not found");
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not an SVG file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot be read (") + std::strerror(errno) + ")");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  if (bytes.empty()) fail(path, "empty file");
  return parsePlotSvg(bytes, path);
}

double inkLength(const PlotLayer& layer) {
  double ink = 0;
  for (const auto& s : layer.strokes)
    for (size_t i = 1; i < s.size(); ++i) ink += (s[i] - s[i - 1]).norm();
  return ink;
}

}  // namespace hatch
