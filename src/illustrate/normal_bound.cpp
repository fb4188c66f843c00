// Tone bounds from the cap of the particle normals a point's normal is averaged from
// (normal_bound.h).
#include "normal_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hatch::detail {
namespace {

constexpr double kMargin = 1e-9;
constexpr std::int64_t kBias = 1 << 20;  // cell coordinates -2^20 .. 2^20 - 1 fit 21 bits each

// The smallest w . u over the unit u within the cap: cos(angle(w, axis) + half-angle).
double capMin(const Vec3& w, const Vec3& axis, double cosine, double sine) {
  const double cw = std::clamp(w.dot(axis), -1.0, 1.0);
  const double sw = std::sqrt(std::max(0.0, 1.0 - cw * cw));
  return cw * cosine - sw * sine - kMargin;
}

}  // namespace

NormalBound::NormalBound(const CrossField& field, double cell) : field_(field) {
  const size_t n = field.size();
  if (n == 0 || !(cell > 0.0) || !std::isfinite(cell)) return;
  origin_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < n; ++i) origin_ = origin_.cwiseMin(field.particlePosition(i));
  cell_ = cell;
  usable_ = origin_.allFinite();
}

const NormalBound::Cap* NormalBound::cellOf(const Vec3& p) {
  if (!usable_) return nullptr;
  std::uint64_t key = 0;
  Vec3 centre;
  for (int a = 0; a < 3; ++a) {
    const double c = std::floor((p[a] - origin_[a]) / cell_);
    if (!(c >= -kBias && c < kBias)) return nullptr;  // also NaN
    key = (key << 21) | static_cast<std::uint64_t>(static_cast<std::int64_t>(c) + kBias);
    centre[a] = origin_[a] + (c + 0.5) * cell_;
  }
  auto it = cells_.find(key);
  if (it == cells_.end()) it = cells_.emplace(key, build(centre)).first;
  return &it->second;
}

// The particles within R_k(centre) + 2r; the axis: their sign-aligned mean normal.
NormalBound::Cap NormalBound::build(const Vec3& centre) {
  Cap cap;
  const FieldNeighbours near = field_.neighbours(centre);
  if (near.count == 0) return cap;
  const double reach = std::sqrt(near.d2[near.count - 1]) + std::sqrt(3.0) * cell_;
  field_.particlesWithin(centre, reach * (1.0 + kMargin) + kMargin * cell_, scratch_);
  if (scratch_.empty()) return cap;
  const Vec3 first = field_.particleNormal(scratch_[0].first);
  Vec3 sum = Vec3::Zero();
  for (const auto& [i, d2] : scratch_) {
    const Vec3 n = field_.particleNormal(i);
    sum += n.dot(first) < 0.0 ? Vec3(-n) : n;
  }
  if (!(sum.squaredNorm() > 0.0)) return cap;
  cap.axis = sum.normalized();
  double c = 1.0;
  for (const auto& [i, d2] : scratch_) c = std::min(c, std::abs(field_.particleNormal(i).dot(cap.axis)));
  cap.cosine = c - kMargin;
  cap.sine = std::sqrt(std::max(0.0, 1.0 - cap.cosine * cap.cosine)) + kMargin;
  return cap;
}

bool NormalBound::toneBound(const Vec3& p, const Vec3& nt, const Vec3& view, const Vec3* light, ToneBound& out) {
  if (!(nt.squaredNorm() > 0.0)) return false;  // normalAt's reference is then a particle's normal
  double facing = -view.dot(nt);
  double lit = light ? -light->dot(nt) : 0.0;
  if (field_.smoothsNormals()) {  // else normalAt is n_T itself
    const Cap* cap = cellOf(p);
    if (!cap || !(cap->cosine > 0.0)) return false;
    // Cap and n_T within 90 degrees: cos(angle(n_T, axis) + half-angle) > 0.
    const double ca = nt.dot(cap->axis), sa = std::sqrt(std::max(0.0, 1.0 - ca * ca)) + kMargin;
    if (!(ca > 0.0 && ca * cap->cosine - sa * cap->sine > kMargin)) return false;
    facing = std::min(facing, capMin(-view, cap->axis, cap->cosine, cap->sine));
    if (light) lit = std::min(lit, capMin(-*light, cap->axis, cap->cosine, cap->sine));
  }
  if (!(facing > kMargin)) return false;
  out.view = facing - kMargin;
  out.light = light ? (lit > kMargin ? lit - kMargin : -1.0) : out.view;
  return true;
}

}  // namespace hatch::detail
