// ibrrt — the occupancy grid: validation, the bit store and the corridor scan. See
// occupancy_grid.hpp for the cell semantics, the bound and the rounding choices.
#include "ibrrt/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "ibrrt/detail/collision.hpp"

namespace ibrrt::inline IBRRT_ABI {

namespace {

constexpr Scalar kEps = std::numeric_limits<Scalar>::epsilon();
// tau = kTauUlps eps M: the conservative growth of the exact test; delta = kDeltaUlps eps M: the
// enumeration's slack (see the header).
constexpr Scalar kTauUlps = 16;
constexpr Scalar kDeltaUlps = 64;

template <int Dim>
bool all_finite(const Vec<Dim>& v) {
  for (int i = 0; i < Dim; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

template <int Dim>
struct OccupancyGrid<Dim>::Query {
  Vec<Dim> a;             // the lexicographically smaller end
  Vec<Dim> b;             // the other end
  Robot<Dim> robot;       // as given
  Vec<Dim> half_tau;      // the robot's half extents (box, point) grown by tau
  Scalar radius_tau = 0;  // the sphere's radius grown by tau
  double ad[Dim];         // a in double
  double dd[Dim];         // b - a in double
  double w[Dim];          // the corridor's half widths: reach + delta
};

template <int Dim>
Status OccupancyGrid<Dim>::init(const Vec<Dim>& origin, Scalar cell_size,
                                const std::int32_t (&dims)[Dim], void* storage,
                                std::size_t storage_bytes) {
  const std::size_t need = bytes_required(dims);
  if (need == 0) return Status::invalid_argument;
  if (!all_finite<Dim>(origin) || !std::isfinite(cell_size) || !(cell_size > Scalar(0))) {
    return Status::invalid_argument;
  }
  Scalar extent = 0;  // the largest coordinate magnitude of the grid box
  for (int i = 0; i < Dim; ++i) {
    const Scalar far = origin[i] + static_cast<Scalar>(dims[i]) * cell_size;
    if (!std::isfinite(far)) return Status::invalid_argument;
    extent = std::max({extent, std::fabs(origin[i]), std::fabs(far)});
  }
  // Every cell's box keeps a positive size after rounding its two faces.
  if (!(cell_size >= Scalar(4) * kEps * extent)) return Status::invalid_argument;
  if (storage == nullptr || storage_bytes < need) return Status::storage_too_small;
  if (reinterpret_cast<std::uintptr_t>(storage) % kStorageAlignment != 0) {
    return Status::storage_misaligned;
  }
  std::memset(storage, 0, need);
  origin_ = origin;
  cell_size_ = cell_size;
  cells_ = 1;
  for (int i = 0; i < Dim; ++i) {
    dims_[i] = dims[i];
    cells_ *= static_cast<std::uint64_t>(dims[i]);
  }
  words_ = static_cast<std::uint64_t*>(storage);
  occupied_ = 0;
  bytes_ = need;
  return Status::ok;
}

template <int Dim>
bool OccupancyGrid<Dim>::index_of(const std::int32_t (&cell)[Dim], std::uint64_t& index) const {
  if (words_ == nullptr) return false;
  std::uint64_t k = 0;
  for (int i = Dim - 1; i >= 0; --i) {
    if (cell[i] < 0 || cell[i] >= dims_[i]) return false;
    k = k * static_cast<std::uint64_t>(dims_[i]) + static_cast<std::uint64_t>(cell[i]);
  }
  index = k;
  return true;
}

template <int Dim>
Status OccupancyGrid<Dim>::set(const std::int32_t (&cell)[Dim], bool blocked) {
  if (words_ == nullptr) return Status::not_initialized;
  std::uint64_t k = 0;
  if (!index_of(cell, k)) return Status::invalid_argument;
  std::uint64_t& word = words_[k / 64];
  const std::uint64_t bit = std::uint64_t{1} << (k % 64);
  const bool was = (word & bit) != 0;
  if (blocked && !was) {
    word |= bit;
    ++occupied_;
  } else if (!blocked && was) {
    word &= ~bit;
    --occupied_;
  }
  return Status::ok;
}

template <int Dim>
bool OccupancyGrid<Dim>::occupied(const std::int32_t (&cell)[Dim]) const {
  std::uint64_t k = 0;
  if (!index_of(cell, k)) return false;
  return (words_[k / 64] >> (k % 64) & 1U) != 0;
}

template <int Dim>
void OccupancyGrid<Dim>::clear_all() {
  if (words_ == nullptr) return;
  std::memset(words_, 0, bytes_);
  occupied_ = 0;
}

template <int Dim>
bool OccupancyGrid<Dim>::cell_of(const Vec<Dim>& p, std::int32_t (&cell)[Dim]) const {
  if (words_ == nullptr || !all_finite<Dim>(p)) return false;
  std::int32_t c[Dim];
  for (int i = 0; i < Dim; ++i) {
    const Scalar far = origin_[i] + static_cast<Scalar>(dims_[i]) * cell_size_;
    if (!(p[i] >= origin_[i] && p[i] <= far)) return false;
    const double f = std::floor((static_cast<double>(p[i]) - static_cast<double>(origin_[i])) /
                                static_cast<double>(cell_size_));
    c[i] = static_cast<std::int32_t>(std::clamp(f, 0.0, static_cast<double>(dims_[i] - 1)));
  }
  for (int i = 0; i < Dim; ++i) cell[i] = c[i];
  return true;
}

template <int Dim>
Aabb<Dim> OccupancyGrid<Dim>::cell_box(const std::int32_t (&cell)[Dim]) const {
  Aabb<Dim> box;
  for (int i = 0; i < Dim; ++i) {
    box.lo[i] = origin_[i] + static_cast<Scalar>(cell[i]) * cell_size_;
    box.hi[i] = origin_[i] + static_cast<Scalar>(cell[i] + 1) * cell_size_;
  }
  return box;
}

template <int Dim>
bool OccupancyGrid<Dim>::reach_of(const Robot<Dim>& robot, Vec<Dim>& reach) const {
  switch (robot.kind) {
    case RobotKind::point:
      reach = Vec<Dim>::Zero();
      return true;
    case RobotKind::sphere:
      if (!std::isfinite(robot.radius) || !(robot.radius >= Scalar(0))) return false;
      reach = Vec<Dim>::Constant(robot.radius);
      return true;
    case RobotKind::box:
      for (int i = 0; i < Dim; ++i) {
        if (!std::isfinite(robot.half_extents[i]) || !(robot.half_extents[i] >= Scalar(0))) {
          return false;
        }
      }
      reach = robot.half_extents;
      return true;
  }
  return false;
}

// M of the header: the largest coordinate magnitude the exact test computes with.
template <int Dim>
Scalar OccupancyGrid<Dim>::magnitude(const Vec<Dim>& a, const Vec<Dim>& b,
                                     const Vec<Dim>& reach) const {
  Scalar m = 0;
  for (int i = 0; i < Dim; ++i) {
    const Scalar far = origin_[i] + static_cast<Scalar>(dims_[i]) * cell_size_;
    m = std::max({m, std::fabs(a[i]), std::fabs(b[i]), std::fabs(origin_[i]), std::fabs(far)});
  }
  return m + reach.maxCoeff() + cell_size_;
}

template <int Dim>
bool OccupancyGrid<Dim>::state_free(const Vec<Dim>& x, const Robot<Dim>& robot,
                                    GridStats* stats) const {
  return sweep_free(x, x, robot, stats);
}

template <int Dim>
bool OccupancyGrid<Dim>::motion_free(const Vec<Dim>& a, const Vec<Dim>& b, const Robot<Dim>& robot,
                                     GridStats* stats) const {
  // From the lexicographically smaller end, as World::motion_free: one answer both ways.
  return detail::lexicographically_less<Dim>(b, a) ? sweep_free(b, a, robot, stats)
                                                   : sweep_free(a, b, robot, stats);
}

template <int Dim>
std::uint64_t OccupancyGrid<Dim>::max_cells_visited(const Vec<Dim>& a, const Vec<Dim>& b,
                                                    const Robot<Dim>& robot) const {
  Vec<Dim> reach;
  if (words_ == nullptr || !all_finite<Dim>(a) || !all_finite<Dim>(b) || !reach_of(robot, reach)) {
    return 0;
  }
  const double delta = static_cast<double>(kDeltaUlps * kEps * magnitude(a, b, reach));
  const double s = static_cast<double>(cell_size_);
  double width[Dim];  // 2 W_i
  for (int i = 0; i < Dim; ++i) width[i] = 2.0 * (static_cast<double>(reach[i]) + s + 2.0 * delta);
  double volume = 1;
  for (int i = 0; i < Dim; ++i) volume *= width[i];
  for (int i = 0; i < Dim; ++i) {
    double face = std::fabs(static_cast<double>(b[i]) - static_cast<double>(a[i]));
    for (int j = 0; j < Dim; ++j) {
      if (j != i) face *= width[j];
    }
    volume += face;
  }
  double n = volume;
  for (int i = 0; i < Dim; ++i) n /= s;
  n *= 1.0 + 1e-9;  // above the double rounding of the lines above
  if (!(n < static_cast<double>(cells_))) return cells_;
  return static_cast<std::uint64_t>(std::floor(n));
}

template <int Dim>
std::uint64_t OccupancyGrid<Dim>::max_cells_visited(Scalar length, Scalar cell_size, Scalar reach,
                                                    Scalar magnitude) {
  const Scalar args[] = {length, cell_size, reach, magnitude};
  for (const Scalar x : args) {
    if (!std::isfinite(x) || !(x >= Scalar(0))) return 0;
  }
  if (!(cell_size > Scalar(0))) return 0;
  const double s = static_cast<double>(cell_size);
  const double delta = static_cast<double>(kDeltaUlps * kEps) * static_cast<double>(magnitude);
  const double width = 2.0 * (static_cast<double>(reach) + s + 2.0 * delta);  // 2 W
  double face = std::sqrt(static_cast<double>(Dim)) * static_cast<double>(length);
  double volume = 1;
  for (int i = 0; i + 1 < Dim; ++i) {
    volume *= width;
    face *= width;
  }
  volume = volume * width + face;
  double n = volume;
  for (int i = 0; i < Dim; ++i) n /= s;
  n *= 1.0 + 1e-9;  // above the double rounding of the lines above
  if (!(n < 1.8e19)) return std::numeric_limits<std::uint64_t>::max();
  return static_cast<std::uint64_t>(std::floor(n));
}

template <int Dim>
bool OccupancyGrid<Dim>::cell_hit(const Query& q, const std::int32_t (&cell)[Dim]) const {
  // World's predicates (robot_hits_analytic: the cell's box grown by the half extents, or
  // rounded by the radius) for the robot grown by tau. Both are monotone in the growth (the slab
  // bounds and the compared squared distance only move outwards, and float rounding keeps their
  // order), so this test hits wherever World's exact one does: one call decides both.
  const Aabb<Dim> box = cell_box(cell);
  if (q.robot.kind == RobotKind::sphere) {
    return detail::segment_hits_rounded_box<Dim>(q.a, q.b, box.lo, box.hi, q.radius_tau);
  }
  return detail::segment_hits_box<Dim>(q.a, q.b, box.lo - q.half_tau, box.hi + q.half_tau);
}

// Visits the cells along `axis` whose slab grown by w[axis] meets the segment's piece t in
// [t0, t1], from a towards b; below the last axis, each column's own t range recurses. false at
// the first blocked cell hit.
template <int Dim>
bool OccupancyGrid<Dim>::scan(const Query& q, int axis, double t0, double t1,
                              std::int32_t (&cell)[Dim], std::uint64_t& visited,
                              std::uint64_t& tested) const {
  const double a = q.ad[axis];
  const double d = q.dd[axis];
  const double w = q.w[axis];
  const double o = static_cast<double>(origin_[axis]);
  const double s = static_cast<double>(cell_size_);
  const double p0 = a + t0 * d;
  const double p1 = a + t1 * d;
  const double lo = std::min(p0, p1) - w;
  const double hi = std::max(p0, p1) + w;
  // Closed cell i meets [lo, hi] iff o + (i + 1) s >= lo and o + i s <= hi.
  const double last = static_cast<double>(dims_[axis] - 1);
  const double first_f = std::clamp(std::ceil((lo - o) / s) - 1.0, -1.0, last + 1.0);
  const double last_f = std::clamp(std::floor((hi - o) / s), -1.0, last + 1.0);
  const auto i_lo = static_cast<std::int32_t>(std::max(first_f, 0.0));
  const auto i_hi = static_cast<std::int32_t>(std::min(last_f, last));
  if (i_lo > i_hi) return true;
  const bool down = d < 0;
  const std::int32_t count = i_hi - i_lo + 1;
  for (std::int32_t k = 0; k < count; ++k) {
    const std::int32_t i = down ? i_hi - k : i_lo + k;
    cell[axis] = i;
    if (axis == Dim - 1) {
      ++visited;
      if (occupied(cell)) {
        ++tested;
        if (cell_hit(q, cell)) return false;
      }
      continue;
    }
    double u0 = t0;
    double u1 = t1;
    if (d != 0) {
      const double c_lo = o + static_cast<double>(i) * s - w;
      const double c_hi = o + static_cast<double>(i + 1) * s + w;
      double ta = (c_lo - a) / d;
      double tb = (c_hi - a) / d;
      if (ta > tb) std::swap(ta, tb);
      u0 = std::max(u0, ta);
      u1 = std::min(u1, tb);
      if (u0 > u1) continue;
    }
    if (!scan(q, axis + 1, u0, u1, cell, visited, tested)) return false;
  }
  return true;
}

template <int Dim>
bool OccupancyGrid<Dim>::sweep_free(const Vec<Dim>& a, const Vec<Dim>& b, const Robot<Dim>& robot,
                                    GridStats* stats) const {
  if (stats != nullptr) ++stats->queries;
  Vec<Dim> reach;
  if (words_ == nullptr || !all_finite<Dim>(a) || !all_finite<Dim>(b) || !reach_of(robot, reach)) {
    return false;
  }
  const Scalar m = magnitude(a, b, reach);
  const Scalar tau = kTauUlps * kEps * m;
  const double delta = static_cast<double>(kDeltaUlps * kEps * m);
  Query q;
  q.a = a;
  q.b = b;
  q.robot = robot;
  q.half_tau = detail::robot_half_extents(robot) + Vec<Dim>::Constant(tau);
  q.radius_tau = (robot.kind == RobotKind::sphere ? robot.radius : Scalar(0)) + tau;
  for (int i = 0; i < Dim; ++i) {
    q.ad[i] = static_cast<double>(a[i]);
    q.dd[i] = static_cast<double>(b[i]) - static_cast<double>(a[i]);  // exact
    q.w[i] = static_cast<double>(reach[i]) + delta;
  }
  std::int32_t cell[Dim] = {};
  std::uint64_t visited = 0;
  std::uint64_t tested = 0;
  const bool free = occupied_ == 0 || scan(q, 0, 0.0, 1.0, cell, visited, tested);
  if (stats != nullptr) {
    stats->cells_visited += visited;
    stats->cells_tested += tested;
    stats->max_visited = std::max(stats->max_visited, visited);
    stats->max_bound = std::max(stats->max_bound, max_cells_visited(a, b, robot));
  }
  return free;
}

template class OccupancyGrid<2>;
template class OccupancyGrid<3>;

}  // namespace ibrrt::inline IBRRT_ABI
