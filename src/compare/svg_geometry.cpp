// SVG geometry for the reader: numbers, transforms, path data (SVG 1.1, 7.6 and 8.3),
// curves and elliptical arcs (implementation notes F.6.5) flattened to polylines.

#include "svg_geometry.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hatch::detail {
namespace {

constexpr int kMaxPieces = 1024;  // per curve or ellipse: bounds the work a hostile file can ask for

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}
  void skipSeparators() {
    skipSpace();
    if (i_ < s_.size() && s_[i_] == ',') ++i_;
    skipSpace();
  }
  void skipSpace() {
    while (i_ < s_.size() && isSpace(s_[i_])) ++i_;
  }
  bool done() const { return i_ >= s_.size(); }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  char next() { return s_[i_++]; }
  size_t offset() const { return i_; }
  bool atNumber() const {
    const char c = peek();
    return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
  }
  double number() {
    size_t start = i_;
    if (peek() == '+') ++start;
    if (!atNumber()) fail("expected a number");
    double v = 0;
    auto [end, ec] = std::from_chars(s_.data() + start, s_.data() + s_.size(), v);
    if (ec != std::errc() || end == s_.data() + start || !std::isfinite(v)) fail("malformed number");
    i_ = static_cast<size_t>(end - s_.data());
    skipSeparators();
    return v;
  }
  // An arc flag: a single 0 or 1, which may be followed directly by the next number.
  bool flag() {
    const char c = peek();
    if (c != '0' && c != '1') fail("expected an arc flag 0 or 1");
    ++i_;
    skipSeparators();
    return c == '1';
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument(why + " at offset " + std::to_string(i_));
  }

 private:
  std::string_view s_;
  size_t i_ = 0;
};

int piecesFor(double length, double stepMm) {
  if (!(length > 0)) return 1;
  return static_cast<int>(std::clamp(std::ceil(length / stepMm), 1.0, double(kMaxPieces)));
}

// Builds the polylines of one path: the current point in user units, the map to the page.
class PathBuilder {
 public:
  PathBuilder(const Affine& m, double stepMm, Polylines& out) : m_(m), step_(stepMm), out_(out) {}
  void moveTo(const Vec2& p) {
    out_.push_back({m_(p)});
    cur_ = start_ = p;
    open_ = true;
  }
  void lineTo(const Vec2& p) {
    ensureOpen();
    out_.back().push_back(m_(p));
    cur_ = p;
  }
  void close() {
    if (open_) lineTo(start_);
    open_ = false;
  }
  // Cubic Bézier from the current point: control points mapped first (an affine map of
  // a Bézier is the Bézier of the mapped points), then sampled evenly in t.
  void cubicTo(const Vec2& c1, const Vec2& c2, const Vec2& p) {
    ensureOpen();
    const Vec2 q0 = m_(cur_), q1 = m_(c1), q2 = m_(c2), q3 = m_(p);
    const int n = piecesFor((q1 - q0).norm() + (q2 - q1).norm() + (q3 - q2).norm(), step_);
    for (int k = 1; k <= n; ++k) {
      const double t = double(k) / n, s = 1 - t;
      out_.back().push_back(s * s * s * q0 + 3 * s * s * t * q1 + 3 * s * t * t * q2 + t * t * t * q3);
    }
    cur_ = p;
  }
  void quadTo(const Vec2& c, const Vec2& p) { cubicTo(cur_ + 2.0 / 3.0 * (c - cur_), p + 2.0 / 3.0 * (c - p), p); }
  void arcTo(double rx, double ry, double phiDeg, bool large, bool sweep, const Vec2& p);
  const Vec2& current() const { return cur_; }

 private:
  void ensureOpen() {
    if (!open_) moveTo(cur_);
  }
  Affine m_;
  double step_;
  Polylines& out_;
  Vec2 cur_ = Vec2::Zero(), start_ = Vec2::Zero();
  bool open_ = false;
};

// Endpoint to centre parameterization (F.6.5), radii scaled up when too small (F.6.6).
void PathBuilder::arcTo(double rx, double ry, double phiDeg, bool large, bool sweep, const Vec2& p) {
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0 || ry == 0 || p == cur_) return lineTo(p);
  const double phi = phiDeg * std::numbers::pi / 180, cp = std::cos(phi), sp = std::sin(phi);
  const Vec2 h = 0.5 * (cur_ - p);
  const Vec2 x1(cp * h.x() + sp * h.y(), -sp * h.x() + cp * h.y());
  const double lambda = x1.x() * x1.x() / (rx * rx) + x1.y() * x1.y() / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * x1.y() * x1.y() - ry * ry * x1.x() * x1.x();
  const double den = rx * rx * x1.y() * x1.y() + ry * ry * x1.x() * x1.x();
  double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (large == sweep) k = -k;
  const Vec2 c1(k * rx * x1.y() / ry, -k * ry * x1.x() / rx);
  const Vec2 mid = 0.5 * (cur_ + p);
  const Vec2 centre(cp * c1.x() - sp * c1.y() + mid.x(), sp * c1.x() + cp * c1.y() + mid.y());
  auto angle = [](const Vec2& u) { return std::atan2(u.y(), u.x()); };
  const double t0 = angle(Vec2((x1.x() - c1.x()) / rx, (x1.y() - c1.y()) / ry));
  double dt = angle(Vec2((-x1.x() - c1.x()) / rx, (-x1.y() - c1.y()) / ry)) - t0;
  if (sweep && dt < 0) dt += 2 * std::numbers::pi;
  if (!sweep && dt > 0) dt -= 2 * std::numbers::pi;
  const int n = piecesFor(std::abs(dt) * std::max(rx, ry) * m_.scale(), step_);
  ensureOpen();
  for (int i = 1; i < n; ++i) {
    const double t = t0 + dt * i / n;
    const Vec2 e(rx * std::cos(t), ry * std::sin(t));
    out_.back().push_back(m_(Vec2(cp * e.x() - sp * e.y() + centre.x(), sp * e.x() + cp * e.y() + centre.y())));
  }
  out_.back().push_back(m_(p));
  cur_ = p;
}

// One command letter's argument groups (the letter repeats implicitly while numbers follow).
void pathCommand(char cmd, Scanner& in, PathBuilder& b, Vec2& lastControl, char& last) {
  const bool rel = std::islower(static_cast<unsigned char>(cmd));
  const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
  auto point = [&] {
    const double x = in.number(), y = in.number();
    return rel ? b.current() + Vec2(x, y) : Vec2(x, y);
  };
  bool first = true;
  do {
    const Vec2 cur = b.current();
    const bool smoothC = last == 'C' || last == 'S', smoothQ = last == 'Q' || last == 'T';
    if (up == 'M') {
      const Vec2 p = point();
      if (first) b.moveTo(p);
      else b.lineTo(p);  // extra pairs after M are line-tos
    } else if (up == 'L') b.lineTo(point());
    else if (up == 'H') b.lineTo(Vec2(in.number() + (rel ? cur.x() : 0), cur.y()));
    else if (up == 'V') b.lineTo(Vec2(cur.x(), in.number() + (rel ? cur.y() : 0)));
    else if (up == 'C' || up == 'S') {
      const Vec2 c1 = up == 'C' ? point() : (smoothC ? 2 * cur - lastControl : cur);
      const Vec2 c2 = point(), p = point();
      b.cubicTo(c1, c2, p);
      lastControl = c2;
    } else if (up == 'Q' || up == 'T') {
      const Vec2 c = up == 'Q' ? point() : (smoothQ ? 2 * cur - lastControl : cur);
      const Vec2 p = point();
      b.quadTo(c, p);
      lastControl = c;
    } else if (up == 'A') {
      const double rx = in.number(), ry = in.number(), phi = in.number();
      const bool large = in.flag(), sweep = in.flag();
      b.arcTo(rx, ry, phi, large, sweep, point());
    } else in.fail(std::string("unknown path command '") + cmd + "'");
    last = up;
    first = false;
  } while (in.atNumber());
}

}  // namespace

double Affine::scale() const { return std::sqrt(std::abs(a * d - b * c)); }

std::vector<double> parseNumberList(std::string_view text) {
  Scanner in(text);
  in.skipSpace();
  std::vector<double> v;
  while (!in.done()) v.push_back(in.number());
  return v;
}

Affine parseTransform(std::string_view text) {
  Affine m;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (isSpace(text[i]) || text[i] == ',')) ++i;
    if (i >= text.size()) break;
    const size_t open = text.find('(', i), close = text.find(')', i);
    if (open == std::string_view::npos || close == std::string_view::npos || close < open)
      throw std::invalid_argument("malformed transform at offset " + std::to_string(i));
    std::string_view name = text.substr(i, open - i);
    while (!name.empty() && isSpace(name.back())) name.remove_suffix(1);
    const std::vector<double> a = parseNumberList(text.substr(open + 1, close - open - 1));
    auto need = [&](size_t lo, size_t hi) {
      if (a.size() < lo || a.size() > hi) throw std::invalid_argument("transform " + std::string(name) + ": wrong argument count");
    };
    const double rad = std::numbers::pi / 180;
    Affine t;
    if (name == "matrix") need(6, 6), t = {a[0], a[1], a[2], a[3], a[4], a[5]};
    else if (name == "translate") need(1, 2), t.e = a[0], t.f = a.size() > 1 ? a[1] : 0;
    else if (name == "scale") need(1, 2), t.a = a[0], t.d = a.size() > 1 ? a[1] : a[0];
    else if (name == "rotate") {
      need(1, 3);
      if (a.size() == 2) throw std::invalid_argument("transform rotate: wrong argument count");
      const double c = std::cos(a[0] * rad), s = std::sin(a[0] * rad);
      const Affine r{c, s, -s, c, 0, 0};
      t = a.size() == 3 ? Affine{1, 0, 0, 1, a[1], a[2]} * r * Affine{1, 0, 0, 1, -a[1], -a[2]} : r;
    } else if (name == "skewX") need(1, 1), t.c = std::tan(a[0] * rad);
    else if (name == "skewY") need(1, 1), t.b = std::tan(a[0] * rad);
    else throw std::invalid_argument("unknown transform '" + std::string(name) + "'");
    m = m * t;
    i = close + 1;
  }
  return m;
}

void parsePathData(std::string_view d, const Affine& m, double stepMm, Polylines& out) {
  Scanner in(d);
  PathBuilder b(m, stepMm, out);
  Vec2 lastControl = Vec2::Zero();
  char last = 0;
  in.skipSpace();
  if (!in.done() && std::toupper(static_cast<unsigned char>(in.peek())) != 'M') in.fail("path data must start with M");
  while (!in.done()) {
    const char cmd = in.next();
    in.skipSpace();
    if (cmd == 'Z' || cmd == 'z') {
      b.close();
      last = 'Z';
      in.skipSpace();
      continue;
    }
    if (!std::isalpha(static_cast<unsigned char>(cmd))) in.fail(std::string("unexpected '") + cmd + "'");
    pathCommand(cmd, in, b, lastControl, last);
  }
}

std::vector<Vec2> ellipsePoints(const Vec2& centre, double rx, double ry, const Affine& m, double stepMm) {
  std::vector<Vec2> pts;
  if (!(rx > 0 && ry > 0)) return pts;
  const int n = std::max(16, piecesFor(2 * std::numbers::pi * std::max(rx, ry) * m.scale(), stepMm));
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * std::numbers::pi * (i % n) / n;
    pts.push_back(m(centre + Vec2(rx * std::cos(t), ry * std::sin(t))));
  }
  return pts;
}

}  // namespace hatch::detail
