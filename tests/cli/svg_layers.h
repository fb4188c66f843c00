#pragma once
// Reading back the layers of one of hatch's SVGs in a test: labels and polylines.

#include <array>
#include <cmath>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace hatch::test {

struct Polyline {
  std::vector<std::array<double, 2>> points;
  double length() const {
    double l = 0;
    for (size_t i = 1; i < points.size(); ++i)
      l += std::hypot(points[i][0] - points[i - 1][0], points[i][1] - points[i - 1][1]);
    return l;
  }
};

struct SvgLayer {
  std::string label;
  std::vector<Polyline> strokes;
  double ink() const {
    double l = 0;
    for (const Polyline& s : strokes) l += s.length();
    return l;
  }
};

// The layers of one of our SVGs: label and the points of each <path d="M x y L x y ...">
// (read with find, not std::regex, whose matching recurses per character of a long path).
inline std::vector<SvgLayer> svgLayers(const std::string& svg) {
  std::vector<SvgLayer> layers;
  const std::string label = "inkscape:label=\"", path = " d=\"";
  for (size_t at = 0;;) {
    const size_t l = svg.find(label, at), d = svg.find(path, at);
    if (l == std::string::npos && d == std::string::npos) break;
    if (l < d) {
      const size_t start = l + label.size(), end = svg.find('"', start);
      layers.push_back({svg.substr(start, end - start), {}});
      at = end;
      continue;
    }
    const size_t start = d + path.size(), end = svg.find('"', start);
    std::string body = svg.substr(start, end - start);
    for (char& c : body)
      if (c == 'M' || c == 'L') c = ' ';
    std::stringstream in(body);
    in.imbue(std::locale::classic());
    Polyline p;
    for (double x, y; in >> x >> y;) p.points.push_back({x, y});
    layers.back().strokes.push_back(p);
    at = end;
  }
  return layers;
}

}  // namespace hatch::test
