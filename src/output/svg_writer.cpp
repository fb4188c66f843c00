// Plotter-ready SVG, written by hand (cairo's SVG surface is in pt, cannot name
// layers and numbers its ids per process: ../shared/DEPENDENCIES.md, cairo).
// Layout follows ../shared/STYLE.md "Plotter-ready output": root-level Inkscape
// layers with a leading pen number, mm (or in/px) page size with a matching viewBox.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "hatch/core/error.h"
#include "hatch/output/write.h"
#include "output_common.h"

namespace hatch {

std::string formatNumber(double value, int precision) {
  if (!std::isfinite(value)) throw Error(Error::Kind::Runtime, "", "cannot write a non-finite number");
  precision = std::clamp(precision, 0, 12);
  char buf[64];
  // std::to_chars never consults the locale; fixed notation rounds correctly
  auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, precision);
  if (res.ec != std::errc()) {  // |value| too large for the buffer: fall back to general form
    res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
    return std::string(buf, res.ptr);
  }
  std::string s(buf, res.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

// Length of the valid UTF-8 sequence starting at s[i] (0 if invalid), and its code point.
size_t utf8Sequence(const std::string& s, size_t i, char32_t& cp) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (len == 0 || i + len > s.size()) return 0;
  cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
  for (size_t k = 1; k < len; ++k) {
    if ((b(i + k) >> 6) != 0x2) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  static constexpr char32_t kMinOf[5] = {0, 0, 0x80, 0x800, 0x10000};  // reject overlong forms
  if (cp < kMinOf[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return len;
}

}  // namespace

namespace detail {

std::string toValidText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    char32_t cp = 0;
    const size_t len = utf8Sequence(text, i, cp);
    if (len == 0) {  // invalid byte
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    // Dropped: code points an XML 1.0 document may not contain
    if (!(cp == 0xFFFE || cp == 0xFFFF || (cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r')))
      out.append(text, i, len);
    i += len;
  }
  return out;
}

}  // namespace detail

std::string xmlEscape(const std::string& text) {
  const std::string valid = detail::toValidText(text);
  std::string out;
  out.reserve(valid.size() + 16);
  for (const char c : valid) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// One stroke as `<path d="M x y L x y x y ..." fill="none"/>`; consecutive points
// that print identically are written once (a dot keeps two points).
void appendStroke(std::string& out, const Stroke& stroke, int precision, std::string& scratch) {
  std::string prev;
  scratch.clear();
  int written = 0;
  for (const Vec2& p : stroke.points) {
    std::string xy = formatNumber(p.x(), precision);
    xy += ' ';
    xy += formatNumber(p.y(), precision);
    if (written > 0 && xy == prev) continue;
    scratch += written == 0 ? "M" : written == 1 ? " L" : " ";
    scratch += xy;
    prev = std::move(xy);
    ++written;
  }
  if (written == 1) scratch += " L" + prev;  // zero-length stroke: a pen dot
  out += "<path d=\"";
  out += scratch;
  out += "\" fill=\"none\"/>\n";
}

// Unique group ids: "layer<pen>", with "-<n>" appended when a pen repeats.
std::vector<std::string> layerIds(const Drawing& drawing) {
  std::vector<std::string> ids;
  std::set<std::string> seen;
  for (size_t i = 0; i < drawing.layers.size(); ++i) {
    std::string id = "layer" + std::to_string(drawing.layers[i].pen);
    if (seen.count(id)) id += "-" + std::to_string(i + 1);
    seen.insert(id);
    ids.push_back(id);
  }
  return ids;
}

}  // namespace

std::string svgString(const Drawing& drawing, const OutputParams& options) {
  detail::checkPage(drawing);
  const int precision = std::clamp(options.precision, 0, 12);
  const int sizePrecision = std::max(precision, 4);  // page and pen sizes never round away
  const std::string w = formatNumber(drawing.width, sizePrecision);
  const std::string h = formatNumber(drawing.height, sizePrecision);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" ";
  out += "width=\"" + w + drawing.unit + "\" height=\"" + h + drawing.unit + "\" viewBox=\"0 0 " + w + " " + h +
         "\">\n";
  out += "<title>" + xmlEscape(drawing.title) + "</title>\n";
  out += "<desc>" + xmlEscape(drawing.description) + "</desc>\n";
  const std::vector<std::string> ids = layerIds(drawing);
  std::string scratch;
  for (size_t i = 0; i < drawing.layers.size(); ++i) {
    const Layer& layer = drawing.layers[i];
    out += "<g id=\"" + ids[i] + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + xmlEscape(layerLabel(layer)) +
           "\" fill=\"none\" stroke=\"black\" stroke-width=\"" + formatNumber(layer.width, sizePrecision) +
           "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    for (const Stroke& s : layer.strokes) {
      if (s.points.size() < 2) continue;
      detail::checkStroke(s, layer);
      appendStroke(out, s, precision, scratch);
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace hatch
