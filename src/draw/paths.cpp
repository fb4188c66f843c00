// Plotter path optimisation: merge, drop, order (greedy nearest endpoint, 2-opt, Or-opt).
// Stroke i owns endpoint ids 2i (its first point) and 2i+1 (its last point).
#include "hatch/draw/paths.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hatch/core/error.h"
#include "point_index.h"

namespace hatch {

namespace {

using detail::PointIndex;

std::vector<Vec2> endpointsOf(const std::vector<Stroke>& strokes) {
  std::vector<Vec2> ends;
  ends.reserve(2 * strokes.size());
  for (const Stroke& s : strokes) {
    ends.push_back(s.points.front());
    ends.push_back(s.points.back());
  }
  return ends;
}

// One piece of a chain: stroke index and whether it is walked backwards.
struct Piece {
  int stroke;
  bool reversed;
};

// Follows the chain from endpoint `from` (an endpoint id whose stroke is already
// taken), taking the nearest live endpoint within tolerance each time.
void followChain(PointIndex& index, const std::vector<Stroke>& strokes, int from, double tol2, bool forward,
                 std::vector<Piece>& pieces) {
  pieces.clear();
  Vec2 at = index.point(from);
  for (;;) {
    const int hit = index.nearest(at, tol2);
    if (hit < 0) break;
    const int t = hit / 2;
    const bool hitEnd = (hit % 2) == 1;
    index.remove(2 * t);
    index.remove(2 * t + 1);
    // Forward: we enter t at the hit endpoint. Backward: we leave t at the hit endpoint.
    const bool reversed = forward ? hitEnd : !hitEnd;
    pieces.push_back({t, reversed});
    const Stroke& s = strokes[static_cast<size_t>(t)];
    at = hitEnd ? s.points.front() : s.points.back();
  }
}

Stroke joinPieces(std::vector<Stroke>& strokes, const std::vector<Piece>& chain, double layerWidth) {
  if (chain.size() == 1) return std::move(strokes[static_cast<size_t>(chain[0].stroke)]);  // never reversed
  bool anyWidths = false;
  for (const Piece& p : chain) anyWidths = anyWidths || !strokes[static_cast<size_t>(p.stroke)].widths.empty();
  // (a widths vector of the wrong size counts as absent)
  Stroke out;
  for (const Piece& p : chain) {
    const Stroke& s = strokes[static_cast<size_t>(p.stroke)];
    const size_t n = s.points.size();
    for (size_t k = 0; k < n; ++k) {
      const size_t i = p.reversed ? n - 1 - k : k;
      // A joint point shared exactly by both pieces is stored once
      if (k == 0 && !out.points.empty() && out.points.back() == s.points[i]) continue;
      out.points.push_back(s.points[i]);
      if (anyWidths) out.widths.push_back(s.widths.size() == n ? s.widths[i] : layerWidth);
    }
  }
  if (out.points.size() == 1) out.points.push_back(out.points.front());  // all-coincident chain
  if (anyWidths && out.widths.size() < out.points.size()) out.widths.push_back(out.widths.back());
  return out;
}

// Endpoints of the input strokes in one kd-tree, shared by merging and ordering
// (chain ends are input endpoints, so the tree is built once). Input stroke i owns
// ids 2i (first point) and 2i+1 (last point); `ofStroke[k]` are the ids of the
// current stroke k's first and last points.
struct Endpoints {
  PointIndex index;
  std::vector<std::array<int, 2>> ofStroke;
  explicit Endpoints(const std::vector<Stroke>& strokes) : index(endpointsOf(strokes)) {
    for (size_t i = 0; i < strokes.size(); ++i)
      ofStroke.push_back({static_cast<int>(2 * i), static_cast<int>(2 * i + 1)});
  }
};

// A chain whose own two ends meet within tol (and that is not a mere dot) is a
// loop: it is closed exactly, so it may later start at any of its vertices.
void closeIfLoop(Stroke& s, double tol) {
  if (s.points.size() < 3) return;
  const double gap = (s.points.front() - s.points.back()).norm();
  if (gap == 0 || gap > tol || polylineLength(s.points) <= 4 * tol) return;
  s.points.push_back(s.points.front());
  if (!s.widths.empty()) s.widths.push_back(s.widths.front());
}

bool isClosed(const Stroke& s) { return s.points.size() >= 4 && s.points.front() == s.points.back(); }

// partner[e]: another stroke's endpoint lies within tol of endpoint e. Queried in
// tree order (cache-friendly); strokes without partners skip the merge queries,
// which would otherwise run in input (random) order.
std::vector<char> partnerFlags(const PointIndex& index, double tol2) {
  std::vector<char> partner(index.size(), 0);
  for (const int e : index.treeOrder()) {
    int near[3];
    const int found = index.kNearest(index.point(e), 3, near, tol2);
    for (int i = 0; i < found; ++i) partner[static_cast<size_t>(e)] |= (near[i] / 2 != e / 2) ? 1 : 0;
  }
  return partner;
}

// Step 1: chains of strokes whose endpoints meet within `tol` become one stroke.
// Chains are grown in input order (the first untaken stroke seeds the next chain).
// Consumes ep.index; sets ep.ofStroke for the merged strokes.
std::vector<Stroke> mergeStrokes(std::vector<Stroke> strokes, Endpoints& ep, double tol, double layerWidth) {
  if (tol < 0) return strokes;
  PointIndex& index = ep.index;
  const double tol2 = tol * tol;
  const std::vector<char> partner = partnerFlags(index, tol2);
  std::vector<Stroke> merged;
  std::vector<Piece> after, before, chain;  // reused: no allocation per stroke
  ep.ofStroke.clear();
  for (size_t s = 0; s < strokes.size(); ++s) {
    if (!index.isLive(static_cast<int>(2 * s))) continue;
    index.remove(static_cast<int>(2 * s));
    index.remove(static_cast<int>(2 * s + 1));
    after.clear();
    before.clear();
    if (partner[2 * s + 1]) followChain(index, strokes, static_cast<int>(2 * s + 1), tol2, true, after);
    if (partner[2 * s]) followChain(index, strokes, static_cast<int>(2 * s), tol2, false, before);
    chain.assign(before.rbegin(), before.rend());
    chain.push_back({static_cast<int>(s), false});
    chain.insert(chain.end(), after.begin(), after.end());
    const Piece& first = chain.front();
    const Piece& last = chain.back();
    ep.ofStroke.push_back({2 * first.stroke + (first.reversed ? 1 : 0), 2 * last.stroke + (last.reversed ? 0 : 1)});
    merged.push_back(joinPieces(strokes, chain, layerWidth));
    closeIfLoop(merged.back(), tol);
  }
  return merged;
}

// The current tour: strokes in order, each possibly reversed.
struct Tour {
  std::vector<Vec2> ends;   // endpoint positions, fixed (id 2i: first point of stroke i)
  std::vector<int> stroke;  // position -> stroke
  std::vector<char> rev;    // position -> reversed?
  std::vector<int> pos;     // stroke -> position

  int startId(int i) const { return 2 * stroke[static_cast<size_t>(i)] + (rev[static_cast<size_t>(i)] ? 1 : 0); }
  int endId(int i) const { return 2 * stroke[static_cast<size_t>(i)] + (rev[static_cast<size_t>(i)] ? 0 : 1); }
  const Vec2& start(int i) const { return ends[static_cast<size_t>(startId(i))]; }
  const Vec2& end(int i) const { return ends[static_cast<size_t>(endId(i))]; }
  int size() const { return static_cast<int>(stroke.size()); }

  // Reverses positions i..j (order and direction of each stroke).
  void reverseSpan(int i, int j) {
    std::reverse(stroke.begin() + i, stroke.begin() + j + 1);
    std::reverse(rev.begin() + i, rev.begin() + j + 1);
    for (int k = i; k <= j; ++k) {
      rev[static_cast<size_t>(k)] = !rev[static_cast<size_t>(k)];
      pos[static_cast<size_t>(stroke[static_cast<size_t>(k)])] = k;
    }
  }
};

// Candidate lists for 2-opt: the k nearest live endpoints of every endpoint (flat,
// k per tour endpoint, -1 padded) and of the origin, in tour endpoint ids.
// Queried in tree order for locality.
struct Candidates {
  int k = 0;
  std::vector<int> ofEndpoint;
  std::vector<int> ofOrigin;
  const int* of(int endpoint) const { return ofEndpoint.data() + static_cast<size_t>(endpoint) * k; }
};

Candidates nearestEndpoints(const PointIndex& index, const std::vector<int>& toTour, int k) {
  Candidates c;
  c.k = k;
  c.ofEndpoint.assign(static_cast<size_t>(index.liveCount()) * static_cast<size_t>(k), -1);
  const auto translate = [&](int* ids, int count) {
    for (int i = 0; i < count; ++i) ids[i] = toTour[static_cast<size_t>(ids[i])];
  };
  for (const int e : index.treeOrder()) {
    const int t = toTour[static_cast<size_t>(e)];
    if (t < 0) continue;
    int* out = c.ofEndpoint.data() + static_cast<size_t>(t) * k;
    translate(out, index.kNearest(index.point(e), k, out));
  }
  c.ofOrigin.assign(static_cast<size_t>(k), -1);
  translate(c.ofOrigin.data(), index.kNearest(Vec2::Zero(), k, c.ofOrigin.data()));
  return c;
}

// Step 3a: greedy nearest endpoint from the origin (consumes the index).
Tour greedyTour(const std::vector<Stroke>& strokes, Endpoints& ep, const std::vector<int>& toTour) {
  Tour tour;
  tour.ends = endpointsOf(strokes);
  const size_t n = strokes.size();
  tour.stroke.reserve(n);
  tour.rev.reserve(n);
  tour.pos.assign(n, -1);
  Vec2 at = Vec2::Zero();
  while (ep.index.liveCount() > 0) {
    const int hit = toTour[static_cast<size_t>(ep.index.nearest(at))];
    const int t = hit / 2;
    const bool reversed = (hit % 2) == 1;
    ep.index.remove(ep.ofStroke[static_cast<size_t>(t)][0]);
    ep.index.remove(ep.ofStroke[static_cast<size_t>(t)][1]);
    tour.pos[static_cast<size_t>(t)] = static_cast<int>(tour.stroke.size());
    tour.stroke.push_back(t);
    tour.rev.push_back(reversed ? 1 : 0);
    at = tour.ends[static_cast<size_t>(reversed ? 2 * t : 2 * t + 1)];
  }
  return tour;
}

// Travel saved by reversing positions i..j: the jumps into i and out of j are
// replaced by jumps into j's end and out of i's start. The tour is open at its
// end: after the last stroke there is no jump.
double reversalGain(const Tour& tour, int i, int j) {
  const Vec2 before = i > 0 ? tour.end(i - 1) : Vec2::Zero();
  double gain = (before - tour.start(i)).norm() - (before - tour.end(j)).norm();
  if (j + 1 < tour.size()) {
    const Vec2& after = tour.start(j + 1);
    gain += (tour.end(j) - after).norm() - (tour.start(i) - after).norm();
  }
  return gain;
}

// Step 3b: 2-opt passes over candidate lists. A reversal (i, j) is tried when
// end(j) is near the point before i, or start(i) is near the point after j.
// Reversals are capped in length so a pass stays near O(n k).
bool improvePass(Tour& tour, const Candidates& cand) {
  constexpr int kMaxSpan = 5000;
  constexpr double kMinGain = 1e-9;
  const int n = tour.size();
  bool improved = false;
  for (int i = 0; i < n; ++i) {  // end(j) near the point before i
    const int* near = i > 0 ? cand.of(tour.endId(i - 1)) : cand.ofOrigin.data();
    for (int c = 0; c < cand.k && near[c] >= 0; ++c) {
      const int j = tour.pos[static_cast<size_t>(near[c] / 2)];
      if (j < i || j - i > kMaxSpan || tour.endId(j) != near[c]) continue;
      if (reversalGain(tour, i, j) > kMinGain) {
        tour.reverseSpan(i, j);
        improved = true;
        break;
      }
    }
  }
  for (int j = 0; j + 1 < n; ++j) {  // start(i) near the point after j
    const int* near = cand.of(tour.startId(j + 1));
    for (int c = 0; c < cand.k && near[c] >= 0; ++c) {
      const int i = tour.pos[static_cast<size_t>(near[c] / 2)];
      if (i > j || j - i > kMaxSpan || tour.startId(i) != near[c]) continue;
      if (reversalGain(tour, i, j) > kMinGain) {
        tour.reverseSpan(i, j);
        improved = true;
        break;
      }
    }
  }
  return improved;
}

// Or-opt: moves the run of positions i..j (1-3 strokes) to before position q,
// reversed or not. Positions between shift by the run's length; O(|q - i|).
void moveRun(Tour& tour, int i, int j, int q, bool reversed) {
  const auto begin = [&](auto& v) { return v.begin(); };
  int lo, hi;
  if (q < i) {  // [q, i) shifts right
    std::rotate(begin(tour.stroke) + q, begin(tour.stroke) + i, begin(tour.stroke) + j + 1);
    std::rotate(begin(tour.rev) + q, begin(tour.rev) + i, begin(tour.rev) + j + 1);
    lo = q;
    hi = q + (j - i);
  } else {  // (j, q) shifts left
    std::rotate(begin(tour.stroke) + i, begin(tour.stroke) + j + 1, begin(tour.stroke) + q);
    std::rotate(begin(tour.rev) + i, begin(tour.rev) + j + 1, begin(tour.rev) + q);
    lo = q - 1 - (j - i);
    hi = q - 1;
  }
  if (reversed) tour.reverseSpan(lo, hi);
  for (int k = std::min(lo, i); k <= std::max(hi, j); ++k)
    tour.pos[static_cast<size_t>(tour.stroke[static_cast<size_t>(k)])] = k;
}

// Travel added by putting the run i..j (reversed or not) between q-1 and q.
double insertionCost(const Tour& tour, int i, int j, int q, bool reversed) {
  const Vec2 before = q > 0 ? tour.end(q - 1) : Vec2::Zero();
  const Vec2& first = reversed ? tour.end(j) : tour.start(i);
  const Vec2& last = reversed ? tour.start(i) : tour.end(j);
  double cost = (before - first).norm();
  if (q < tour.size()) cost += (last - tour.start(q)).norm() - (before - tour.start(q)).norm();
  return cost;
}

// Travel saved by taking the run i..j out.
double removalGain(const Tour& tour, int i, int j) {
  const Vec2 before = i > 0 ? tour.end(i - 1) : Vec2::Zero();
  double gain = (before - tour.start(i)).norm();
  if (j + 1 < tour.size()) gain += (tour.end(j) - tour.start(j + 1)).norm() - (before - tour.start(j + 1)).norm();
  return gain;
}

// One Or-opt pass: each run of 1-3 strokes may move next to a stroke whose endpoint
// is among the candidates of the run's ends.
bool orOptPass(Tour& tour, const Candidates& cand) {
  constexpr int kMaxShift = 5000;
  constexpr double kMinGain = 1e-9;
  const int n = tour.size();
  bool improved = false;
  for (int i = 0; i < n; ++i) {
    for (int len = 1; len <= 3 && i + len <= n; ++len) {
      const int j = i + len - 1;
      const double gain = removalGain(tour, i, j);
      int bestQ = -1;
      bool bestRev = false;
      double bestDelta = kMinGain;
      for (const int from : {tour.startId(i), tour.endId(j)}) {
        const int* near = cand.of(from);
        for (int c = 0; c < cand.k && near[c] >= 0; ++c) {
          const int m = tour.pos[static_cast<size_t>(near[c] / 2)];
          if (m >= i && m <= j) continue;
          // Next to m: after it if near[c] is its end, before it if its start
          const int q = tour.endId(m) == near[c] ? m + 1 : m;
          if (q >= i && q <= j + 1) continue;
          if (std::abs(q - i) > kMaxShift) continue;
          // The run's end touching m decides the direction
          const bool rev = (from == tour.startId(i)) == (q == m);
          const double delta = gain - insertionCost(tour, i, j, q, rev);
          if (delta > bestDelta) {
            bestDelta = delta;
            bestQ = q;
            bestRev = rev;
          }
        }
      }
      if (bestQ >= 0) {
        moveRun(tour, i, j, bestQ, bestRev);
        improved = true;
        break;
      }
    }
  }
  return improved;
}

void improve(Tour& tour, const Candidates& cand, int passes) {
  for (int pass = 0; pass < passes; ++pass) {
    const bool twoOpt = improvePass(tour, cand);
    const bool orOpt = orOptPass(tour, cand);
    if (!twoOpt && !orOpt) break;
  }
}

// The strokes in their given order and direction.
Tour identityTour(const std::vector<Vec2>& ends) {
  Tour tour;
  tour.ends = ends;
  const int n = static_cast<int>(ends.size() / 2);
  for (int i = 0; i < n; ++i) {
    tour.stroke.push_back(i);
    tour.rev.push_back(0);
    tour.pos.push_back(i);
  }
  return tour;
}

double tourTravel(const Tour& tour) {
  double travel = 0;
  Vec2 at = Vec2::Zero();
  for (int i = 0; i < tour.size(); ++i) {
    travel += (tour.start(i) - at).norm();
    at = tour.end(i);
  }
  return travel;
}

// Step 3: greedy order, then up to `passes` 2-opt passes; the given order (also
// improved) is kept when it travels less, so ordering never makes the merged
// strokes' travel worse. The live endpoints of
// ep.index become exactly those of `strokes` (ep.ofStroke); the index is consumed.
Tour orderStrokes(const std::vector<Stroke>& strokes, Endpoints& ep, int passes) {
  constexpr int kNeighbours = 6;
  std::vector<char> live(ep.index.size(), 0);
  std::vector<int> toTour(ep.index.size(), -1);
  for (size_t k = 0; k < strokes.size(); ++k)
    for (int end = 0; end < 2; ++end) {
      live[static_cast<size_t>(ep.ofStroke[k][static_cast<size_t>(end)])] = 1;
      toTour[static_cast<size_t>(ep.ofStroke[k][static_cast<size_t>(end)])] = static_cast<int>(2 * k) + end;
    }
  ep.index.setLive(live);
  Candidates cand;
  if (passes > 0) cand = nearestEndpoints(ep.index, toTour, kNeighbours);
  Tour tour = greedyTour(strokes, ep, toTour);
  improve(tour, cand, passes);
  // Greedy can lose to a good given order: then improve the given order instead
  Tour given = identityTour(tour.ends);
  if (tourTravel(given) < tourTravel(tour)) {
    improve(given, cand, passes);
    if (tourTravel(given) < tourTravel(tour)) return given;
  }
  return tour;
}

std::vector<Stroke> applyTour(std::vector<Stroke>& strokes, const Tour& tour) {
  std::vector<Stroke> out;
  out.reserve(strokes.size());
  for (int i = 0; i < tour.size(); ++i) {
    Stroke s = std::move(strokes[static_cast<size_t>(tour.stroke[static_cast<size_t>(i)])]);
    if (tour.rev[static_cast<size_t>(i)]) {
      std::reverse(s.points.begin(), s.points.end());
      std::reverse(s.widths.begin(), s.widths.end());
    }
    out.push_back(std::move(s));
  }
  return out;
}

// Step 3c: a closed stroke may start at any of its vertices; start it where the
// jump in plus the jump out to the next stroke is shortest. Each change lowers the
// total travel, so a pass never makes the order worse. Returns whether any changed.
bool rotateLoops(std::vector<Stroke>& strokes) {
  bool changed = false;
  Vec2 at = Vec2::Zero();
  for (size_t k = 0; k < strokes.size(); ++k) {
    Stroke& s = strokes[k];
    if (isClosed(s)) {
      const Vec2* next = k + 1 < strokes.size() ? &strokes[k + 1].points.front() : nullptr;
      const auto cost = [&](const Vec2& p) { return (p - at).norm() + (next ? (p - *next).norm() : 0.0); };
      size_t best = 0;
      double bestCost = cost(s.points[0]);
      for (size_t r = 1; r + 1 < s.points.size(); ++r) {
        const double c = cost(s.points[r]);
        if (c < bestCost - 1e-12) {
          bestCost = c;
          best = r;
        }
      }
      if (best > 0) {
        changed = true;
        s.points.pop_back();
        std::rotate(s.points.begin(), s.points.begin() + static_cast<std::ptrdiff_t>(best), s.points.end());
        s.points.push_back(s.points.front());
        if (s.widths.size() == s.points.size()) {
          s.widths.pop_back();
          std::rotate(s.widths.begin(), s.widths.begin() + static_cast<std::ptrdiff_t>(best), s.widths.end());
          s.widths.push_back(s.widths.front());
        }
      }
    }
    at = s.points.back();
  }
  return changed;
}

}  // namespace

PathStats measurePaths(const Layer& layer) {
  PathStats stats;
  Vec2 at = Vec2::Zero();
  for (const Stroke& s : layer.strokes) {
    if (s.points.empty()) continue;
    ++stats.strokes;
    stats.ink += polylineLength(s.points);
    stats.travel += (s.points.front() - at).norm();
    at = s.points.back();
  }
  return stats;
}

void optimizePaths(Layer& layer, const PathParams& params) {
  // Strokes without a segment carry no ink
  for (const Stroke& s : layer.strokes)
    for (const Vec2& p : s.points)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw Error(Error::Kind::Runtime, "", "layer '" + layerLabel(layer) + "' has a non-finite stroke point");
  std::vector<Stroke> strokes;
  strokes.reserve(layer.strokes.size());
  for (Stroke& s : layer.strokes)
    if (s.points.size() >= 2) strokes.push_back(std::move(s));
  layer.strokes.clear();
  if (strokes.empty()) return;

  Endpoints ep(strokes);
  strokes = mergeStrokes(std::move(strokes), ep, params.mergeTolerance, layer.width);
  // Step 2: drop short strokes (their endpoint ids go with them)
  size_t kept = 0;
  for (size_t k = 0; k < strokes.size(); ++k) {
    if (polylineLength(strokes[k].points) < params.minLength) continue;
    if (kept != k) {  // (a self-move would empty the vectors)
      strokes[kept] = std::move(strokes[k]);
      ep.ofStroke[kept] = ep.ofStroke[k];
    }
    ++kept;
  }
  strokes.resize(kept);
  ep.ofStroke.resize(kept);
  if (!params.order || strokes.empty()) {
    layer.strokes = std::move(strokes);
    return;
  }
  const Tour tour = orderStrokes(strokes, ep, params.improvePasses);
  layer.strokes = applyTour(strokes, tour);
  // (a loop's start moves the jump into the loop before it: repeat until settled)
  for (int pass = 0; pass < 8 && rotateLoops(layer.strokes); ++pass) {
  }
}

}  // namespace hatch
