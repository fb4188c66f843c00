// Ink budgets: a layer cut into consecutive parts of at most a given ink length.
#include "hatch/plot/split_ink.h"

#include <cmath>
#include <sstream>

#include "hatch/core/error.h"

namespace hatch {
namespace {

double strokeLength(const Stroke& s) {
  double length = 0;
  for (size_t i = 1; i < s.points.size(); ++i) length += (s.points[i] - s.points[i - 1]).norm();
  return length;
}

// Cuts `s` after `length` units of ink: returns the head, leaves the tail in `s`
// (the cut point is in both). Per-point widths are interpolated the same way.
Stroke cutHead(Stroke& s, double length) {
  Stroke head;
  const bool widths = s.widths.size() == s.points.size();
  double done = 0;
  for (size_t i = 1; i < s.points.size(); ++i) {
    const double seg = (s.points[i] - s.points[i - 1]).norm();
    head.points.push_back(s.points[i - 1]);
    if (widths) head.widths.push_back(s.widths[i - 1]);
    if (done + seg >= length) {
      const double f = seg > 0 ? (length - done) / seg : 0.0;
      const Vec2 cut = s.points[i - 1] + f * (s.points[i] - s.points[i - 1]);
      head.points.push_back(cut);
      s.points.erase(s.points.begin(), s.points.begin() + static_cast<long>(i));
      s.points.insert(s.points.begin(), cut);
      if (widths) {
        const double w = s.widths[i - 1] + f * (s.widths[i] - s.widths[i - 1]);
        head.widths.push_back(w);
        s.widths.erase(s.widths.begin(), s.widths.begin() + static_cast<long>(i));
        s.widths.insert(s.widths.begin(), w);
      }
      return head;
    }
    done += seg;
  }
  head = s;  // shorter than `length`: the whole stroke
  s.points.clear();
  s.widths.clear();
  return head;
}

// The strokes of `layer` in order, as parts of at most `maxInk` each.
std::vector<std::vector<Stroke>> partition(std::vector<Stroke> strokes, double maxInk) {
  std::vector<std::vector<Stroke>> parts(1);
  double used = 0;
  for (Stroke& s : strokes) {
    double length = strokeLength(s);
    if (used > 0 && used + length > maxInk) {  // starts a new part rather than being cut
      parts.emplace_back();
      used = 0;
    }
    while (length > maxInk) {  // alone longer than the budget: cut inside
      parts.back().push_back(cutHead(s, maxInk - used));
      parts.emplace_back();
      used = 0;
      length = strokeLength(s);
    }
    used += length;
    parts.back().push_back(std::move(s));
  }
  if (parts.back().empty()) parts.pop_back();
  return parts;
}

}  // namespace

std::string partLetters(size_t index) {
  std::string letters;
  for (size_t n = index + 1; n > 0; n = (n - 1) / 26) letters.insert(letters.begin(), static_cast<char>('A' + (n - 1) % 26));
  return letters;
}

void splitInk(Drawing& drawing, double maxInk) {
  if (!(std::isfinite(maxInk) && maxInk > 0)) throw Error(Error::Kind::Usage, "", "--split-ink must be positive");
  std::vector<Layer> out;
  for (Layer& layer : drawing.layers) {
    std::vector<std::vector<Stroke>> parts = partition(std::move(layer.strokes), maxInk);
    if (parts.size() <= 1) {
      layer.strokes = parts.empty() ? std::vector<Stroke>{} : std::move(parts.front());
      out.push_back(std::move(layer));
      continue;
    }
    for (size_t i = 0; i < parts.size(); ++i) {
      Layer part = layer;
      part.name += " (" + partLetters(i) + " of " + partLetters(parts.size() - 1) + ")";
      part.strokes = std::move(parts[i]);
      out.push_back(std::move(part));
    }
  }
  drawing.layers = std::move(out);
}

double parseInkLength(const std::string& text) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value = 0;
  std::string unit;
  in >> value >> unit;
  const double scale = unit == "m" ? 1000.0 : unit == "mm" ? 1.0 : unit == "cm" ? 10.0 : 0.0;
  if (!in.eof() || scale == 0 || !std::isfinite(value) || value <= 0)
    throw Error(Error::Kind::Usage, "", "--split-ink: expected a positive length with a unit (50m, 500mm), got '" +
                                            text + "'");
  return value * scale;
}

}  // namespace hatch
