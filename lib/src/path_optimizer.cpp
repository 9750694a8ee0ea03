// The best path's optimiser (detail/path_optimizer.hpp; docs/design.md, "Path optimisation").
//
// A cursor sweeps the interior vertices. At vertex i, with anchor a = i - 1:
//   1. shortcut: if the segment p_a -> p_{a + span} is free, the vertices between go (span
//      doubles, and the same anchor is tried again); if not, span halves, down to 2 (dropping
//      p_i alone). A raw tree path of hundreds of vertices collapses in a few sweeps this way.
//   2. move: p_i is needed (p_{i-1} cannot see p_{i+1}). It is moved a fraction 2^-L of the
//      way towards p_{i-1}, p_{i+1} or the midpoint of their chord (by turns), when its two
//      segments stay free and the length falls (the sum of two distances is convex in p_i and
//      least on the chord, so every such step shortens). Sliding along its own segments is what
//      pulls a vertex onto the obstacle corner it wraps; the level L is remembered per vertex.
//   3. cut: no move was possible, so p_i sits where both neighbours' segments graze obstacles (an
//      obstacle corner, or two). It is replaced by q1, q2, 1/2, 1/4, ... of the way towards
//      p_{i-1} and p_{i+1}, when q1 -> q2 is free (and the two shortened segments, which lie on
//      the old ones only up to rounding, are checked as well): a path that wraps two corners with
//      one vertex gets the second vertex it needs, and a vertex off a corner is pulled onto it.
// All tests are World::motion_clear with a rounding guard as the margin (path_rounding_guard):
// the planners' own exact edge test for the robot grown by it, so the taut path rests that far
// off the corners it wraps. Nothing is accepted that does not shorten the path (drops: that does
// not lengthen it).
#include "ibrrt/detail/path_optimizer.hpp"

#include <algorithm>
#include <cmath>

namespace ibrrt::inline IBRRT_ABI::detail {

namespace {

template <int Dim>
double dist(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s = 0;
  for (int k = 0; k < Dim; ++k) {
    const double d = static_cast<double>(a[k]) - static_cast<double>(b[k]);
    s += d * d;
  }
  return std::sqrt(s);
}

// A move or cut is kept when it shortens the path by at least this share of its length: far
// above the rounding of a double sum of a few thousand terms, so the recomputed length falls too.
constexpr double kGain = 1e-10;

}  // namespace

template <int Dim>
double polyline_length(const Scalar* xs, std::int32_t count) {
  double length = 0;
  for (std::int32_t i = 0; i + 1 < count; ++i) {
    length += dist<Dim>(Vec<Dim>(Eigen::Map<const Vec<Dim>>(xs + Dim * i)),
                        Vec<Dim>(Eigen::Map<const Vec<Dim>>(xs + Dim * (i + 1))));
  }
  return length;
}

template <int Dim>
void PathOptimizer<Dim>::finish_load(std::int32_t count, Scalar reported, PathWork& work) {
  count_ = count;
  length_ = polyline_length<Dim>(xs_, count_);
  // The double sum can exceed the trees' float sum of the same path by rounding (fuzz_planner:
  // a start-goal segment reported 1 ulp dearer at the first step). The two differ by rounding
  // only, so the path keeps the cost already reported for it.
  if (length_ > static_cast<double>(reported)) length_ = static_cast<double>(reported);
  work.walk += static_cast<std::uint32_t>(count_);
  for (std::int32_t i = 0; i < count_; ++i) levels_[i] = axis_levels_[i] = 1;
  cursor_ = 1;
  span_ = 2;
}

template <int Dim>
bool PathOptimizer<Dim>::free(const World<Dim>& world, const Vec<Dim>& a, const Vec<Dim>& b,
                              PathWork& work) const {
  ++work.checks;
  CollisionStats stats;
  const bool ok = world.motion_clear(a, b, margin_, &stats);
  work.narrowphase += stats.narrowphase;
  return ok;
}

template <int Dim>
void PathOptimizer<Dim>::erase(std::int32_t from, std::int32_t to, PathWork& work) {
  const std::int32_t gone = to - from;
  for (std::int32_t i = to; i < count_; ++i) {
    set_point(i - gone, point(i));
    levels_[i - gone] = levels_[i];
    axis_levels_[i - gone] = axis_levels_[i];
  }
  work.walk += static_cast<std::uint32_t>(count_ - to);
  count_ -= gone;
}

template <int Dim>
void PathOptimizer<Dim>::insert(std::int32_t at, const Vec<Dim>& x, PathWork& work) {
  for (std::int32_t i = count_; i > at; --i) {
    set_point(i, point(i - 1));
    levels_[i] = levels_[i - 1];
    axis_levels_[i] = axis_levels_[i - 1];
  }
  work.walk += static_cast<std::uint32_t>(count_ - at);
  set_point(at, x);
  levels_[at] = axis_levels_[at] = 1;
  ++count_;
}

template <int Dim>
bool PathOptimizer<Dim>::improve(const World<Dim>& world, std::int32_t checks, std::int32_t visits,
                                 PathWork& work) {
  bool changed = false;
  while (visits > 0 && checks > 0 && count_ >= 3) {
    if (cursor_ < 1 || cursor_ > count_ - 2) {
      cursor_ = 1;  // a sweep ended
      span_ = 2;
      ++sweep_;
    }
    --visits;
    ++work.vertices;
    const std::int32_t i = cursor_, a = i - 1;
    const double min_gain = kGain * length_;
    // 1. Shortcut p_a -> p_j.
    const std::int32_t j = a + span_ < count_ - 1 ? a + span_ : count_ - 1;
    const Vec<Dim> pa = point(a), pj = point(j);
    double along = 0;
    for (std::int32_t k = a; k < j; ++k) along += dist<Dim>(point(k), point(k + 1));
    work.walk += static_cast<std::uint32_t>(j - a);
    --checks;
    if (dist<Dim>(pa, pj) <= along && free(world, pa, pj, work)) {
      erase(a + 1, j, work);
      changed = true;
      if (span_ < count_) span_ *= 2;
      continue;  // the same anchor, a longer reach
    }
    if (span_ > 2) {
      span_ /= 2;
      continue;
    }
    // 2. Move p_i: by turns towards p_{i-1}, towards p_{i+1} (sliding along one of its own
    // segments) and towards the midpoint of their chord, by the fraction 2^-L of the way; the
    // vertex's level L is where its last move succeeded, so a vertex closing in on a corner
    // keeps taking the small steps that still fit (one larger first, then smaller ones).
    const Vec<Dim> prev = point(i - 1), here = point(i), next = point(i + 1);
    const double before = dist<Dim>(prev, here) + dist<Dim>(here, next);
    // (A fourth turn moves it in a random direction, as far as to the midpoint: in 3D a vertex
    // resting on an obstacle edge must slide along that edge, which no neighbour points along.)
    const auto turn = (static_cast<std::uint32_t>(sweep_) + static_cast<std::uint32_t>(i)) % 4u;
    const Vec<Dim> mid = (prev + next) / Scalar(2);
    Vec<Dim> towards = (turn == 0 ? prev : turn == 1 ? next : mid) - here;
    for (int attempt = 0; turn == 3 && attempt < 16; ++attempt) {  // (else: the midpoint)
      Vec<Dim> u;
      for (int k = 0; k < Dim; ++k) u[k] = rng_.uniform(Scalar(-1), Scalar(1));
      if (!(u.squaredNorm() <= Scalar(1) && u.squaredNorm() > Scalar(1e-4))) continue;
      towards = u * (towards.norm() / u.norm());
      break;
    }
    bool moved = false;
    const int level = levels_[i];
    int tried = level > 1 ? level - 1 : 1;
    for (; tried <= level + 1 && tried <= kMaxLevel && checks >= 2; ++tried) {
      const Vec<Dim> x = here + towards * std::ldexp(Scalar(1), -tried);
      if (!(dist<Dim>(prev, x) + dist<Dim>(x, next) < before - min_gain)) break;  // nor shorter
      --checks;
      if (!free(world, prev, x, work)) continue;
      --checks;
      if (!free(world, x, next, work)) continue;
      set_point(i, x);
      levels_[i] = static_cast<std::uint8_t>(tried);
      moved = changed = true;
      break;
    }
    // (Past the smallest step, the search starts over from the largest: a neighbour's move
    // may have freed room.)
    if (!moved) levels_[i] = static_cast<std::uint8_t>(tried < kMaxLevel ? tried : 1);
    // 2b. Or (3D) slide it, or it and its next vertex together, along a coordinate axis.
    if constexpr (Dim == 3) {
      if (!moved && axis_move(world, i, checks, work)) moved = changed = true;
    }
    // 3. Or cut its corner.
    bool cut = false;
    Scalar t = Scalar(1);
    for (int s = 0; !moved && !cut && s < kHalvings && checks >= 3 && count_ < capacity_; ++s) {
      t /= 2;
      const Vec<Dim> q1 = here + (prev - here) * t, q2 = here + (next - here) * t;
      const double after = dist<Dim>(prev, q1) + dist<Dim>(q1, q2) + dist<Dim>(q2, next);
      if (!(after < before - min_gain)) break;
      --checks;
      if (!free(world, q1, q2, work)) continue;
      checks -= 2;
      if (!free(world, prev, q1, work) || !free(world, q2, next, work)) continue;
      set_point(i, q1);
      levels_[i] = 1;
      insert(i + 1, q2, work);
      cut = changed = true;
    }
    cursor_ = cut ? i + 2 : i + 1;
  }
  if (changed) {
    // Recomputed, so that the reported cost is the sum the path's points give (and kept
    // monotone: a drop of collinear points may leave the double sum a rounding error higher).
    const double length = polyline_length<Dim>(xs_, count_);
    work.walk += static_cast<std::uint32_t>(count_);
    if (length < length_) length_ = length;
  }
  return changed;
}

template <int Dim>
bool PathOptimizer<Dim>::axis_move(const World<Dim>& world, std::int32_t i, std::int32_t& checks,
                                   PathWork& work) {
  if constexpr (Dim != 3) {  // (3D only: no code for it in a 2D image)
    (void)world, (void)i, (void)checks, (void)work;
    return false;
  } else {
    // Candidates: p_i alone (c = 0, 1, 2: along axis c) or p_i and p_{i+1} together (c = 3, 4,
    // 5), each moved by s along its axis, s the minimiser of the length of the segments that
    // move: |u - s e| + |w - s e| with u, w the fixed ends minus the moving ones (the sum of two
    // distances to a line's points; least where the line meets the segment between the
    // reflection of one end and the other: s = (a_w s_u + a_u s_w) / (a_u + a_w), s_. the
    // components along e, a_. the distances from the line).
    const std::int32_t last = count_ - 1;
    const bool pair_ok = i + 2 <= last;
    double step[2 * Dim], gain[2 * Dim];
    for (int c = 0; c < 2 * Dim; ++c) {
      step[c] = 0;
      gain[c] = 0;
      const bool pair = c >= Dim;
      if (pair && !pair_ok) continue;
      const int k = pair ? c - Dim : c;
      const std::int32_t j = pair ? i + 1 : i;  // the last vertex that moves
      const Vec<Dim> a = point(i - 1), b = point(j + 1);
      const Vec<Dim> u = a - point(i), w = b - point(j);
      const double su = static_cast<double>(u[k]), sw = static_cast<double>(w[k]);
      const double au = std::sqrt(std::max(0.0, static_cast<double>(u.squaredNorm()) - su * su));
      const double aw = std::sqrt(std::max(0.0, static_cast<double>(w.squaredNorm()) - sw * sw));
      if (!(au + aw > 0)) continue;
      const double s = (aw * su + au * sw) / (au + aw);
      const double before = std::sqrt(au * au + su * su) + std::sqrt(aw * aw + sw * sw);
      const double after =
          std::sqrt(au * au + (su - s) * (su - s)) + std::sqrt(aw * aw + (sw - s) * (sw - s));
      step[c] = s;
      gain[c] = before - after;  // (a pair's middle segment keeps its length)
    }
    const double min_gain = kGain * length_;
    // Two candidates a visit, by turns (so that one whose first candidates are blocked reaches
    // the others in later sweeps), skipping those that would not shorten the path.
    const int first = static_cast<int>(
        (static_cast<std::uint32_t>(sweep_) * 2u + static_cast<std::uint32_t>(i)) % (2u * Dim));
    int tried = 0;
    for (int q = 0; q < 2 * Dim && tried < kAxisTries; ++q) {
      const int c = (first + q) % (2 * Dim);
      if (!(gain[c] > min_gain)) continue;
      ++tried;
      const bool pair = c >= Dim;
      const int k = pair ? c - Dim : c;
      const std::int32_t j = pair ? i + 1 : i;
      const Vec<Dim> a = point(i - 1), b = point(j + 1);
      const Vec<Dim> xi = point(i), xj = point(j);
      // Fractions 2^-L of the step, from one above the level that last fitted (an edge that
      // ends short of the line's best point, or an axis not quite along the edge: a vertex closing
      // in on the end keeps the small steps that fit, as the moves do).
      const int level = axis_levels_[i];
      const int from = level > 0 ? level - 1 : 0;
      for (int tl = from; tl < from + kAxisSteps; ++tl) {
        if (tl > kMaxLevel) {
          axis_levels_[i] = 0;
          break;
        }
        axis_levels_[i] = static_cast<std::uint8_t>(tl + 1);  // (where to go on if this fails)
        const double s = std::ldexp(step[c], -tl);
        Vec<Dim> yi = xi, yj = xj;
        yi[k] = static_cast<Scalar>(static_cast<double>(xi[k]) + s);
        yj[k] = static_cast<Scalar>(static_cast<double>(xj[k]) + s);
        const double before = dist<Dim>(a, xi) + dist<Dim>(xi, xj) + dist<Dim>(xj, b);
        const double after = dist<Dim>(a, yi) + dist<Dim>(yi, yj) + dist<Dim>(yj, b);
        if (!(after < before - min_gain)) {
          axis_levels_[i] = 0;  // smaller steps gain less still: the full step next time
          break;
        }
        if (checks < (pair ? 3 : 2)) {
          axis_levels_[i] = static_cast<std::uint8_t>(level);
          return false;
        }
        if (pair) {
          --checks;
          if (!free(world, yi, yj, work)) continue;
        }
        --checks;
        const bool head = free(world, a, yi, work);
        bool tail = false;
        if (head || checks >= 3) {
          --checks;
          tail = free(world, yj, b, work);
        }
        if (head && tail) {
          set_point(i, yi);
          set_point(j, yj);
          axis_levels_[i] = static_cast<std::uint8_t>(tl);
          return true;
        }
        // One end blocked: a contact farther along that segment, not at the vertex. Split the
        // segment 1/16 of the way from the vertex (before a contact beyond that), else half way,
        // and move against the part near the vertex alone; the new point, on the old segment,
        // is then pulled onto the contact by its own moves.
        if (head == tail || count_ >= capacity_) continue;
        const Vec<Dim> near = head ? xj : xi, far = head ? b : a, moved = head ? yj : yi;
        bool split = false;
        for (int t = 0; t < 2 && !split && checks >= 2; ++t) {
          const Vec<Dim> m = near + (far - near) * (t == 0 ? Scalar(0.0625) : Scalar(0.5));
          const double via =
              after - dist<Dim>(moved, far) + dist<Dim>(moved, m) + dist<Dim>(m, far);
          if (!(via < before - min_gain)) continue;
          checks -= 2;
          if (!free(world, moved, m, work) || !free(world, m, far, work)) continue;
          set_point(i, yi);
          set_point(j, yj);
          axis_levels_[i] = static_cast<std::uint8_t>(tl);
          insert(head ? j + 1 : i, m, work);
          split = true;
        }
        if (split) return true;
      }
    }
    return false;
  }
}

template double polyline_length<2>(const Scalar*, std::int32_t);
template double polyline_length<3>(const Scalar*, std::int32_t);
template class PathOptimizer<2>;
template class PathOptimizer<3>;

}  // namespace ibrrt::inline IBRRT_ABI::detail
