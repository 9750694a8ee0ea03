// OccupancyGrid (lib/include/ibrrt/occupancy_grid.hpp) against its box form: random 2D and 3D
// grids, every blocked cell also a World box (the cell's centre and full size), the same robot;
// thousands of segments per grid and robot (uniform, on grid lines and through cell corners, axis
// parallel, zero length, ending on faces, grazing the corners of the robot-grown cells). The
// grid must agree with World::motion_free / state_free on every one, except where it is
// conservative (blocked where World says free), which is counted and must stay within the
// header's rounding growth tau of a blocked cell; it must never be free where World is not. The
// cells visited stay within max_cells_visited() on every query. Then validation, no heap after
// init, and one MovingAI map against the importer's merged boxes (agreement and time per check).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "ibrrt/detail/collision.hpp"
#include "ibrrt/detail/rng.hpp"
#include "ibrrt/occupancy_grid.hpp"
#include "ibrrt/world.hpp"
#include "import/movingai.hpp"

// The counting allocator (this file is its own executable).
#include "support/counting_allocator.hpp"

using namespace ibrrt;
using ibrrt::detail::Pcg32;

namespace {

struct alignas(kStorageAlignment) Block {
  std::byte bytes[kStorageAlignment];
};
std::vector<Block> blocks_for(std::size_t bytes) {
  return std::vector<Block>((bytes + sizeof(Block) - 1) / sizeof(Block) + 1);
}

template <int Dim>
struct GridSpec {
  Vec<Dim> origin;
  Scalar cell;
  std::int32_t dims[Dim];
};

// A grid of the spec with each cell blocked with probability `density`.
template <int Dim>
struct RandomGrid {
  std::vector<Block> storage;
  OccupancyGrid<Dim> grid;
  std::vector<std::array<std::int32_t, Dim>> blocked;

  RandomGrid(const GridSpec<Dim>& spec, double density, std::uint64_t seed) {
    storage = blocks_for(OccupancyGrid<Dim>::bytes_required(spec.dims));
    REQUIRE(grid.init(spec.origin, spec.cell, spec.dims, storage.data(),
                      storage.size() * sizeof(Block)) == Status::ok);
    Pcg32 rng(seed);
    std::int32_t c[Dim] = {};
    const std::uint64_t n = grid.cell_count();
    for (std::uint64_t k = 0; k < n; ++k) {
      std::uint64_t rest = k;
      for (int i = 0; i < Dim; ++i) {
        c[i] = static_cast<std::int32_t>(rest % static_cast<std::uint64_t>(spec.dims[i]));
        rest /= static_cast<std::uint64_t>(spec.dims[i]);
      }
      if (rng.next_unit_double() < density) {
        REQUIRE(grid.set(c, true) == Status::ok);
        std::array<std::int32_t, Dim> cc;
        for (int i = 0; i < Dim; ++i) cc[static_cast<std::size_t>(i)] = c[i];
        blocked.push_back(cc);
      }
    }
    REQUIRE(grid.occupied_count() == blocked.size());
  }

  Aabb<Dim> box_of(const std::array<std::int32_t, Dim>& cc) const {
    std::int32_t c[Dim];
    for (int i = 0; i < Dim; ++i) c[i] = cc[static_cast<std::size_t>(i)];
    return grid.cell_box(c);
  }
};

// The box form: one World box per blocked cell, bounds the grid grown by `margin`.
template <int Dim>
struct BoxWorld {
  std::vector<Block> storage;
  World<Dim> world;
  BoxWorld(const RandomGrid<Dim>& g, const Robot<Dim>& robot, const Aabb<Dim>& bounds) {
    const auto n = static_cast<std::int32_t>(g.blocked.size());
    storage = blocks_for(World<Dim>::bytes_required(n, 0));
    REQUIRE(world.init(bounds, robot, storage.data(), storage.size() * sizeof(Block), n, 0) ==
            Status::ok);
    for (const auto& cc : g.blocked) {
      const Aabb<Dim> b = g.box_of(cc);
      REQUIRE(world.add_box(Vec<Dim>((b.lo + b.hi) / Scalar(2)), Vec<Dim>(b.hi - b.lo)) ==
              Status::ok);
    }
    REQUIRE(world.finalize() == Status::ok);
  }
};

template <int Dim>
Vec<Dim> reach_of(const Robot<Dim>& robot) {
  return detail::robot_half_extents(robot);
}

// The distance from the segment to the nearest blocked cell grown by the robot (Euclidean; for
// a box robot to the cell grown by the half extents).
template <int Dim>
double distance_to_blocked(const RandomGrid<Dim>& g, const Robot<Dim>& robot, const Vec<Dim>& a,
                           const Vec<Dim>& b) {
  double best = std::numeric_limits<double>::infinity();
  const Vec<Dim> half =
      robot.kind == RobotKind::box ? robot.half_extents : Vec<Dim>(Vec<Dim>::Zero());
  const double r = robot.kind == RobotKind::sphere ? static_cast<double>(robot.radius) : 0.0;
  for (const auto& cc : g.blocked) {
    const Aabb<Dim> box = g.box_of(cc);
    const double d = std::sqrt(static_cast<double>(detail::segment_box_distance_sq<Dim>(
                         a, b, Vec<Dim>(box.lo - half), Vec<Dim>(box.hi + half)))) -
                     r;
    best = std::min(best, d);
  }
  return best;
}

// The closed slab test in double on the cell grown by the half extents (point and box robots):
// the reference for what float rounding does to World's and the grid's answers. The float
// inputs are exact in double, and so are lo - h and hi + h here.
template <int Dim>
bool hits_in_double(const RandomGrid<Dim>& g, const Vec<Dim>& half, const Vec<Dim>& a,
                    const Vec<Dim>& b) {
  for (const auto& cc : g.blocked) {
    const Aabb<Dim> box = g.box_of(cc);
    double t0 = 0;
    double t1 = 1;
    bool hit = true;
    for (int i = 0; i < Dim && hit; ++i) {
      const double lo = static_cast<double>(box.lo[i]) - static_cast<double>(half[i]);
      const double hi = static_cast<double>(box.hi[i]) + static_cast<double>(half[i]);
      const double ai = static_cast<double>(a[i]);
      const double d = static_cast<double>(b[i]) - ai;
      if (d == 0) {
        hit = ai >= lo && ai <= hi;
        continue;
      }
      double ta = (lo - ai) / d;
      double tb = (hi - ai) / d;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      hit = t0 <= t1;
    }
    if (hit) return true;
  }
  return false;
}

// Test segments. Coordinates are drawn from a mixture: uniform in the bounds, grid-line values
// (cell faces), grid lines shifted by the robot's reach (the faces of the grown cells), and cell
// centres; the segment kinds add zero-length, axis-parallel, through-a-corner and grazing ones.
template <int Dim>
struct SegmentSource {
  const GridSpec<Dim>& spec;
  Vec<Dim> reach;
  Aabb<Dim> bounds;
  Pcg32 rng;

  std::uint32_t below(std::uint32_t n) { return rng.next_u32() % n; }
  Scalar line(int i, std::int32_t k) { return spec.origin[i] + static_cast<Scalar>(k) * spec.cell; }
  Scalar clamp_to(int i, Scalar x) const { return std::clamp(x, bounds.lo[i], bounds.hi[i]); }
  Scalar coordinate(int i) {
    const std::int32_t k =
        static_cast<std::int32_t>(below(static_cast<std::uint32_t>(spec.dims[i] + 5))) - 2;
    switch (below(10)) {
      case 0:
      case 1:
      case 2:
      case 3:
        return rng.uniform(bounds.lo[i], bounds.hi[i]);
      case 4:
      case 5:
      case 6:
        return clamp_to(i, line(i, k));
      case 7:
        return clamp_to(i, line(i, k) - reach[i]);
      case 8:
        return clamp_to(i, line(i, k) + reach[i]);
      default:
        return clamp_to(i, line(i, k) + spec.cell / Scalar(2));
    }
  }
  Vec<Dim> point() {
    Vec<Dim> p;
    for (int i = 0; i < Dim; ++i) p[i] = coordinate(i);
    return p;
  }
  // A corner of a grown cell: grid lines shifted by -reach, 0 or +reach per axis.
  Vec<Dim> corner() {
    Vec<Dim> c;
    for (int i = 0; i < Dim; ++i) {
      const std::int32_t k =
          static_cast<std::int32_t>(below(static_cast<std::uint32_t>(spec.dims[i] + 1)));
      const Scalar shift = below(3) == 0 ? Scalar(0) : (below(2) == 0 ? -reach[i] : reach[i]);
      c[i] = clamp_to(i, line(i, k) + shift);
    }
    return c;
  }
  Vec<Dim> clamp(const Vec<Dim>& p) const {
    Vec<Dim> q;
    for (int i = 0; i < Dim; ++i) q[i] = clamp_to(i, p[i]);
    return q;
  }
  void next(Vec<Dim>& a, Vec<Dim>& b) {
    a = point();
    switch (below(8)) {
      case 0:
      case 1:
        b = point();
        return;
      case 2:  // zero length
        b = a;
        return;
      case 3: {  // axis parallel
        b = a;
        const auto i = static_cast<int>(below(Dim));
        b[i] = coordinate(i);
        return;
      }
      case 4:  // corner to corner: along grid lines and diagonals through corners
        a = corner();
        b = corner();
        return;
      case 5: {  // through a corner, from anywhere
        const Vec<Dim> c = corner();
        const Scalar u = rng.uniform(Scalar(0.25), Scalar(1.5));
        b = clamp(Vec<Dim>(c + u * (c - a)));
        return;
      }
      default: {  // grazing a corner: a short segment through it or just beside it
        const Vec<Dim> c = corner();
        Vec<Dim> v;
        Vec<Dim> off;
        for (int i = 0; i < Dim; ++i) {
          v[i] = rng.uniform(Scalar(-0.05), Scalar(0.05)) * spec.cell;
          off[i] = below(2) == 0 ? Scalar(0) : rng.uniform(Scalar(-1e-4), Scalar(1e-4)) * spec.cell;
        }
        a = clamp(Vec<Dim>(c + off + v));
        b = clamp(Vec<Dim>(c + off - v));
        return;
      }
    }
  }
};

struct Tally {
  long segments = 0;
  long agree = 0;
  long conservative = 0;  // grid blocked, World free
  long missed = 0;        // grid free, World blocked: must stay 0
  long asymmetric = 0;    // grid(a, b) != grid(b, a): must stay 0
  long over_bound = 0;    // cells visited > max_cells_visited(): must stay 0
  long states = 0;
  long states_agree = 0;
  long states_conservative = 0;
  long states_missed = 0;
  long double_checked = 0;  // point and box robots: against hits_in_double
  long double_hits = 0;
  long world_misses = 0;           // the double test hits, World says free
  long grid_misses = 0;            // the double test hits, the grid says free: must stay 0
  double worst_distance = 0;       // of a conservative answer to the nearest blocked grown cell
  double worst_tau = 0;            // the largest tau of those queries
  double max_ratio = 0;            // cells visited / bound
  std::uint64_t free_visited = 0;  // over the free motions (no early exit)
  std::uint64_t free_bound = 0;
  std::uint64_t visited = 0;
  std::uint64_t bound = 0;
};

template <int Dim>
void compare(const GridSpec<Dim>& spec, double density, const Robot<Dim>& robot, std::uint64_t seed,
             int segments, Tally& t) {
  const RandomGrid<Dim> g(spec, density, seed);
  const Vec<Dim> reach = reach_of(robot);
  Aabb<Dim> bounds;
  for (int i = 0; i < Dim; ++i) {
    bounds.lo[i] = spec.origin[i] - Scalar(2) * spec.cell - reach[i];
    bounds.hi[i] = spec.origin[i] + static_cast<Scalar>(spec.dims[i] + 2) * spec.cell + reach[i];
  }
  const BoxWorld<Dim> w(g, robot, bounds);
  SegmentSource<Dim> src{spec, reach, bounds, Pcg32(seed * 7919 + 13)};
  // The header's M and tau for a query inside these bounds.
  Scalar m = 0;
  for (int i = 0; i < Dim; ++i) {
    m = std::max({m, std::fabs(bounds.lo[i]), std::fabs(bounds.hi[i])});
  }
  const double tau = 16.0 * static_cast<double>(std::numeric_limits<Scalar>::epsilon()) *
                     static_cast<double>(m + reach.maxCoeff() + spec.cell);
  for (int k = 0; k < segments; ++k) {
    Vec<Dim> a;
    Vec<Dim> b;
    src.next(a, b);
    GridStats st;
    const bool gf = g.grid.motion_free(a, b, robot, &st);
    const bool wf = w.world.motion_free(a, b);
    ++t.segments;
    if (gf == wf) {
      ++t.agree;
    } else if (wf) {
      ++t.conservative;
      t.worst_distance = std::max(t.worst_distance, distance_to_blocked(g, robot, a, b));
      t.worst_tau = std::max(t.worst_tau, tau);
    } else {
      ++t.missed;
      MESSAGE("missed: a = " << a.transpose() << ", b = " << b.transpose());
    }
    if (g.grid.motion_free(b, a, robot) != gf) ++t.asymmetric;
    if (robot.kind != RobotKind::sphere) {
      ++t.double_checked;
      if (hits_in_double(g, reach, a, b)) {
        ++t.double_hits;
        t.world_misses += wf ? 1 : 0;
        t.grid_misses += gf ? 1 : 0;
      }
    }
    const std::uint64_t bound = g.grid.max_cells_visited(a, b, robot);
    if (st.cells_visited > bound) ++t.over_bound;
    // The bound by length alone holds the per-axis one (the length rounded up for its float
    // norm).
    const Scalar length = (b - a).norm() * (Scalar(1) + Scalar(1e-6));
    const Scalar query_m = m + reach.maxCoeff() + spec.cell;
    if (OccupancyGrid<Dim>::max_cells_visited(length, spec.cell, reach.maxCoeff(), query_m) <
        bound) {
      ++t.over_bound;
    }
    CHECK(st.max_visited == st.cells_visited);
    t.visited += st.cells_visited;
    t.bound += bound;
    if (gf) {
      t.free_visited += st.cells_visited;
      t.free_bound += bound;
    }
    if (bound > 0) {
      t.max_ratio =
          std::max(t.max_ratio, static_cast<double>(st.cells_visited) / static_cast<double>(bound));
    }
    // state_free at the segment's first end.
    const bool gs = g.grid.state_free(a, robot);
    const bool ws = w.world.state_free(a);
    ++t.states;
    if (gs == ws) {
      ++t.states_agree;
    } else if (ws) {
      ++t.states_conservative;
      t.worst_distance = std::max(t.worst_distance, distance_to_blocked(g, robot, a, a));
      t.worst_tau = std::max(t.worst_tau, tau);
    } else {
      ++t.states_missed;
    }
  }
}

template <int Dim>
std::vector<Robot<Dim>> robots_for(Scalar s) {
  std::vector<Robot<Dim>> r;
  r.push_back(Robot<Dim>::point());
  r.push_back(Robot<Dim>::sphere(Scalar(0.37) * s));
  r.push_back(Robot<Dim>::sphere(Scalar(1.5) * s));
  Vec<Dim> f1;
  Vec<Dim> f2;
  for (int i = 0; i < Dim; ++i) {
    f1[i] = (i % 2 == 0 ? Scalar(0.625) : Scalar(1.25)) * s;
    f2[i] = (i % 2 == 0 ? Scalar(2.5) : Scalar(0.375)) * s;
  }
  r.push_back(Robot<Dim>::box(f1));
  r.push_back(Robot<Dim>::box(f2));
  return r;
}

template <int Dim>
void run_against_boxes(const GridSpec<Dim>& spec, const char* name, int segments) {
  Tally t;
  const double densities[] = {0.05, 0.25, 0.6};
  std::uint64_t seed = 1;
  for (const Robot<Dim>& robot : robots_for<Dim>(spec.cell)) {
    for (const double density : densities) compare(spec, density, robot, seed++, segments, t);
  }
  MESSAGE(std::string(name) << ": " << t.segments << " segments, " << t.agree
                            << " agree with World, " << t.conservative << " conservative, "
                            << t.missed << " missed; states " << t.states_agree << " of "
                            << t.states << " agree, " << t.states_conservative << " conservative, "
                            << t.states_missed << " missed; worst conservative distance "
                            << t.worst_distance << " (tau " << t.worst_tau << "); cells visited "
                            << t.visited << " against a bound of " << t.bound << ", worst ratio "
                            << t.max_ratio << "; free motions (no early exit): " << t.free_visited
                            << " against " << t.free_bound << "; of " << t.double_checked
                            << " point and box motions, " << t.double_hits
                            << " touch in double, of which " << t.world_misses
                            << " free for World, " << t.grid_misses << " for the grid");
  CHECK(t.grid_misses == 0);
  CHECK(t.missed == 0);
  CHECK(t.states_missed == 0);
  CHECK(t.asymmetric == 0);
  CHECK(t.over_bound == 0);
  // Within tau of a blocked cell, give or take the rounding of the predicate and of this
  // distance (both in Scalar).
  CHECK(t.worst_distance <= 2 * t.worst_tau);
  // Conservative answers are the knife-edge exception, even among segments aimed at faces and
  // corners.
  CHECK(t.conservative * 20 <= t.segments);
  CHECK(t.states_conservative * 20 <= t.states);
  CHECK(t.agree + t.conservative == t.segments);
}

}  // namespace

TEST_CASE("2D grids agree with their box form") {
  // Dyadic: the World's boxes are the grid's cells to the bit.
  run_against_boxes<2>({Vec<2>(Scalar(-3.5), Scalar(2.25)), Scalar(0.5), {24, 17}}, "2D dyadic",
                       1500);
  // Not dyadic: add_box(centre, size) rounds the cell's faces on its own.
  run_against_boxes<2>({Vec<2>(Scalar(0.3), Scalar(-1.7)), Scalar(0.1), {19, 23}}, "2D cell 0.1",
                       1500);
}

TEST_CASE("3D grids agree with their box form") {
  run_against_boxes<3>({Vec<3>(Scalar(1), Scalar(-2), Scalar(0.5)), Scalar(1), {9, 7, 6}},
                       "3D dyadic", 800);
  run_against_boxes<3>({Vec<3>(Scalar(-0.7), Scalar(0.2), Scalar(3.1)), Scalar(0.3), {8, 6, 7}},
                       "3D cell 0.3", 800);
}

TEST_CASE("hand-made cases: closed cells, corners, faces") {
  const std::int32_t dims[2] = {4, 4};
  alignas(kStorageAlignment) std::byte storage[16];
  OccupancyGrid<2> g;
  REQUIRE(g.init(Vec<2>(0, 0), 1, dims, storage, sizeof(storage)) == Status::ok);
  const std::int32_t c[2] = {1, 1};  // [1, 2] x [1, 2]
  REQUIRE(g.set(c, true) == Status::ok);
  const auto point = Robot<2>::point();
  GridStats st;
  // Through the corner (1, 1) diagonally: touches it.
  CHECK_FALSE(g.motion_free(Vec<2>(0, 2), Vec<2>(2, 0), point, &st));
  // Along the cell's lower face line, outside it, then along it.
  CHECK(g.motion_free(Vec<2>(2.5f, 1), Vec<2>(3.5f, 1), point));
  CHECK_FALSE(g.motion_free(Vec<2>(0, 1), Vec<2>(4, 1), point));
  // Ending on a face.
  CHECK_FALSE(g.motion_free(Vec<2>(0.5f, 1.5f), Vec<2>(1, 1.5f), point));
  CHECK(g.motion_free(Vec<2>(0.5f, 1.5f), Vec<2>(0.999f, 1.5f), point));
  // A state on the corner, one just off it.
  CHECK_FALSE(g.state_free(Vec<2>(2, 2), point));
  CHECK(g.state_free(Vec<2>(2.001f, 2), point));
  // A disc of radius 0.5 at (2.5, 2.5) is sqrt(0.5) > 0.5 from the corner: free; at (2.5, 2)
  // it touches the face.
  CHECK(g.state_free(Vec<2>(2.5f, 2.5f), Robot<2>::sphere(0.5f)));
  CHECK_FALSE(g.state_free(Vec<2>(2.5f, 2), Robot<2>::sphere(0.5f)));
  // A 1 x 1 box at (2.5, 2.5) touches the corner.
  CHECK_FALSE(g.state_free(Vec<2>(2.5f, 2.5f), Robot<2>::box(Vec<2>(1, 1))));
  // Outside the grid nothing is blocked.
  CHECK(g.motion_free(Vec<2>(-5, -5), Vec<2>(-5, 9), point));
  CHECK(g.cell_count() == 16);
  CHECK(g.occupied_count() == 1);
  // cell_of: faces go to the upper cell, the far face to the last one.
  std::int32_t k[2] = {-7, -7};
  CHECK(g.cell_of(Vec<2>(1, 2), k));
  CHECK((k[0] == 1 && k[1] == 2));
  CHECK(g.cell_of(Vec<2>(4, 0.5f), k));
  CHECK((k[0] == 3 && k[1] == 0));
  k[0] = -7;
  CHECK_FALSE(g.cell_of(Vec<2>(4.01f, 0.5f), k));
  CHECK_FALSE(g.cell_of(Vec<2>(std::numeric_limits<Scalar>::quiet_NaN(), 0.5f), k));
  CHECK(k[0] == -7);
  g.clear_all();
  CHECK(g.occupied_count() == 0);
  CHECK_FALSE(g.occupied(c));
  CHECK(g.motion_free(Vec<2>(0, 2), Vec<2>(2, 0), point));
}

TEST_CASE("bytes_required and validation") {
  using G2 = OccupancyGrid<2>;
  using G3 = OccupancyGrid<3>;
  CHECK(G2::bytes_required({1, 1}) == 16);
  CHECK(G2::bytes_required({128, 1}) == 16);
  CHECK(G2::bytes_required({129, 1}) == 32);
  CHECK(G2::bytes_required({256, 256}) == 8192);
  CHECK(G3::bytes_required({64, 64, 64}) == 32768);
  CHECK(G2::bytes_required({0, 5}) == 0);
  CHECK(G2::bytes_required({5, -1}) == 0);
  CHECK(G2::bytes_required({std::numeric_limits<std::int32_t>::max(),
                            std::numeric_limits<std::int32_t>::max()}) == 0);
  CHECK(G3::bytes_required({1 << 20, 1 << 20, 2}) == 0);  // 2^41 cells
  CHECK(G3::bytes_required({1 << 20, 1 << 20, 1}) == (std::size_t{1} << 37));
  // The bound by length: ((2W)^Dim + sqrt(Dim) L (2W)^(Dim-1)) / s^Dim, W = e + s + 2 delta.
  CHECK(G2::max_cells_visited(0, 1, 0, 0) == 4);
  CHECK(G3::max_cells_visited(0, 1, 0, 0) == 8);
  CHECK(G2::max_cells_visited(10, 1, 0, 0) == 32);         // 4 + 20 sqrt(2) = 32.28
  CHECK(G2::max_cells_visited(10, 0.5f, 0.25f, 0) == 93);  // (2.25 + 15 sqrt(2)) / 0.25 = 93.9
  CHECK(G3::max_cells_visited(2, 1, 1, 0) == 119);         // 64 + 32 sqrt(3) = 119.4
  CHECK(G2::max_cells_visited(-1, 1, 0, 0) == 0);
  CHECK(G2::max_cells_visited(1, 0, 0, 0) == 0);

  constexpr std::size_t kBytes = 64;
  alignas(kStorageAlignment) std::byte storage[kBytes + 16];
  std::memset(storage, 0xab, sizeof(storage));
  std::byte pristine[sizeof(storage)];
  std::memcpy(pristine, storage, sizeof(storage));
  const std::int32_t dims[2] = {16, 16};  // 256 cells: 32 bytes
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  G2 g;
  auto init = [&](const Vec<2>& o, Scalar s, const std::int32_t(&d)[2], void* p, std::size_t n) {
    const Status st = g.init(o, s, d, p, n);
    if (st != Status::ok) {
      CHECK_FALSE(g.initialized());
      CHECK(std::memcmp(storage, pristine, sizeof(storage)) == 0);
    }
    return st;
  };
  const Vec<2> o(0, 0);
  CHECK(init(o, 1, {0, 16}, storage, kBytes) == Status::invalid_argument);
  CHECK(init(o, 1, {16, -3}, storage, kBytes) == Status::invalid_argument);
  CHECK(init(Vec<2>(nan, 0), 1, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(init(Vec<2>(0, inf), 1, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(init(o, 0, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(init(o, -1, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(init(o, nan, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(init(o, inf, dims, storage, kBytes) == Status::invalid_argument);
  // The far corner overflows.
  CHECK(init(Vec<2>(3e38f, 0), 1e37f, dims, storage, kBytes) == Status::invalid_argument);
  // Cells too small for their coordinates' precision.
  CHECK(init(Vec<2>(1e6f, 0), 1e-3f, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(init(o, 1, dims, nullptr, kBytes) == Status::storage_too_small);
  CHECK(init(o, 1, dims, storage, 31) == Status::storage_too_small);
  CHECK(init(o, 1, dims, storage + 8, kBytes) == Status::storage_misaligned);
  // Before init.
  const std::int32_t c00[2] = {0, 0};
  CHECK(g.set(c00, true) == Status::not_initialized);
  CHECK_FALSE(g.occupied(c00));
  CHECK_FALSE(g.motion_free(o, o, Robot<2>::point()));
  CHECK_FALSE(g.state_free(o, Robot<2>::point()));
  CHECK(g.max_cells_visited(o, o, Robot<2>::point()) == 0);
  std::int32_t k[2] = {5, 5};
  CHECK_FALSE(g.cell_of(o, k));

  REQUIRE(init(Vec<2>(1, 2), 0.5f, dims, storage, 32) == Status::ok);
  for (int i = 0; i < 32; ++i) CHECK(storage[i] == std::byte{0});
  for (std::size_t i = 32; i < sizeof(storage); ++i) CHECK(storage[i] == std::byte{0xab});
  const std::int32_t c3[2] = {3, 5};
  REQUIRE(g.set(c3, true) == Status::ok);
  REQUIRE(g.set(c3, true) == Status::ok);  // idempotent
  CHECK(g.occupied_count() == 1);
  std::byte after[sizeof(storage)];
  std::memcpy(after, storage, sizeof(storage));
  const std::int32_t bad[][2] = {{-1, 0}, {0, -1}, {16, 0}, {0, 16}, {-2147483647 - 1, 3}};
  for (const auto& b : bad) {
    CHECK(g.set(b, true) == Status::invalid_argument);
    CHECK_FALSE(g.occupied(b));
  }
  CHECK(std::memcmp(storage, after, sizeof(storage)) == 0);
  CHECK(g.occupied_count() == 1);
  // A failed re-init leaves the grid as it was.
  CHECK(g.init(o, -1, dims, storage, kBytes) == Status::invalid_argument);
  CHECK(g.initialized());
  CHECK(g.occupied(c3));
  CHECK(g.cell_size() == 0.5f);
  CHECK(std::memcmp(storage, after, sizeof(storage)) == 0);
  // Bad query inputs answer "not free".
  CHECK_FALSE(g.motion_free(Vec<2>(nan, 0), o, Robot<2>::point()));
  CHECK_FALSE(g.motion_free(o, Vec<2>(0, inf), Robot<2>::point()));
  CHECK_FALSE(g.state_free(o, Robot<2>::sphere(-1)));
  CHECK_FALSE(g.state_free(o, Robot<2>::sphere(nan)));
  CHECK_FALSE(g.state_free(o, Robot<2>::box(Vec<2>(1, -1))));
  CHECK(g.state_free(o, Robot<2>::point()));
  REQUIRE(g.set(c3, false) == Status::ok);
  CHECK(g.occupied_count() == 0);
}

TEST_CASE("no heap after init") {
  static constexpr std::int32_t dims[3] = {10, 9, 8};
  alignas(kStorageAlignment) static std::byte storage[OccupancyGrid<3>::bytes_required(dims)];
  OccupancyGrid<3> g;
  Pcg32 rng(5);
  g_allocations = 0;
  g_counting = true;
  REQUIRE(g.init(Vec<3>(0, 0, 0), 1, dims, storage, sizeof(storage)) == Status::ok);
  for (std::int32_t x = 0; x < 10; ++x) {
    for (std::int32_t y = 0; y < 9; ++y) {
      for (std::int32_t z = 0; z < 8; ++z) {
        const std::int32_t c[3] = {x, y, z};
        if (rng.next_unit_float() < 0.2f) REQUIRE(g.set(c, true) == Status::ok);
      }
    }
  }
  GridStats st;
  int free_count = 0;
  const Robot<3> robots[] = {Robot<3>::point(), Robot<3>::sphere(0.7f),
                             Robot<3>::box(Vec<3>(0.5f, 1.5f, 1))};
  for (int k = 0; k < 3000; ++k) {
    Vec<3> a;
    Vec<3> b;
    for (int i = 0; i < 3; ++i) a[i] = rng.uniform(-1.0f, 11.0f);
    for (int i = 0; i < 3; ++i) b[i] = rng.uniform(-1.0f, 11.0f);
    const Robot<3>& r = robots[k % 3];
    free_count += g.motion_free(a, b, r, &st) ? 1 : 0;
    free_count += g.state_free(a, r, &st) ? 1 : 0;
  }
  g.clear_all();
  g_counting = false;
  CHECK(g_allocations.load() == 0);
  CHECK(st.queries == 6000);
  CHECK(free_count > 0);
  CHECK(free_count < 6000);
  CHECK(st.max_visited <= st.max_bound);
}

// One MovingAI map (the hardest of issue 20) against the importer's box form: merged rectangles,
// bounds [0, W] x [0, H], a point robot. Segments of the length a planner steers (up to 30
// cells) and across the map, from random points. Agreement, cells visited against the bound,
// time per check of both (printed: a measurement, not checked), and memory.
TEST_CASE("MovingAI maze512-2-5: grid against the merged boxes") {
  host::GridMap map;
  host::SceneError err;
  const std::string path =
      std::string(IBRRT_DATA_DIR) + "/benchmarks/movingai/maps/maze512-2-5.map";
  REQUIRE_MESSAGE(host::read_movingai_map(path, map, err), err.message);
  const std::vector<host::GridRect> rects = host::merge_blocked_cells(map);
  const std::int32_t dims[2] = {map.width, map.height};
  std::vector<Block> grid_storage = blocks_for(OccupancyGrid<2>::bytes_required(dims));
  OccupancyGrid<2> grid;
  REQUIRE(grid.init(Vec<2>(0, 0), 1, dims, grid_storage.data(),
                    grid_storage.size() * sizeof(Block)) == Status::ok);
  for (std::int32_t y = 0; y < map.height; ++y) {
    for (std::int32_t x = 0; x < map.width; ++x) {
      const std::int32_t c[2] = {x, y};
      if (map.is_blocked(x, y)) REQUIRE(grid.set(c, true) == Status::ok);
    }
  }
  const auto n = static_cast<std::int32_t>(rects.size());
  const std::size_t world_bytes = World<2>::bytes_required(n, 0);
  std::vector<Block> world_storage = blocks_for(world_bytes);
  World<2> world;
  const Aabb<2> bounds{Vec<2>(0, 0),
                       Vec<2>(static_cast<Scalar>(map.width), static_cast<Scalar>(map.height))};
  REQUIRE(world.init(bounds, Robot<2>::point(), world_storage.data(),
                     world_storage.size() * sizeof(Block), n, 0) == Status::ok);
  for (const host::GridRect& r : rects) {
    REQUIRE(world.add_box(Vec<2>(static_cast<Scalar>(r.x) + static_cast<Scalar>(r.w) / 2,
                                 static_cast<Scalar>(r.y) + static_cast<Scalar>(r.h) / 2),
                          Vec<2>(static_cast<Scalar>(r.w), static_cast<Scalar>(r.h))) ==
            Status::ok);
  }
  REQUIRE(world.finalize() == Status::ok);

  Pcg32 rng(20);
  const Robot<2> point = Robot<2>::point();
  const Scalar w = static_cast<Scalar>(map.width);
  const Scalar h = static_cast<Scalar>(map.height);
  for (const Scalar steer : {Scalar(4), Scalar(30), Scalar(1024)}) {
    std::vector<Vec<2>> from;
    std::vector<Vec<2>> to;
    while (from.size() < 20000) {
      const Vec<2> a(rng.uniform(0, w), rng.uniform(0, h));
      if (!world.state_free(a)) continue;  // from free states, as a planner's edges
      // A third of the ends on lattice points (cell corners), as the MovingAI queries are.
      Vec<2> b(rng.uniform(-steer, steer), rng.uniform(-steer, steer));
      b += a;
      if (from.size() % 3 == 0) b = Vec<2>(std::round(b[0]), std::round(b[1]));
      b = Vec<2>(std::clamp(b[0], Scalar(0), w), std::clamp(b[1], Scalar(0), h));
      from.push_back(a);
      to.push_back(b);
    }
    long agree = 0;
    long conservative = 0;
    long missed = 0;
    long over = 0;
    long free_count = 0;
    GridStats total;
    for (std::size_t i = 0; i < from.size(); ++i) {
      GridStats st;
      const bool gf = grid.motion_free(from[i], to[i], point, &st);
      const bool wf = world.motion_free(from[i], to[i]);
      agree += gf == wf;
      conservative += !gf && wf;
      missed += gf && !wf;
      free_count += gf;
      over += st.cells_visited > grid.max_cells_visited(from[i], to[i], point);
      total.cells_visited += st.cells_visited;
      total.max_bound += grid.max_cells_visited(from[i], to[i], point);
    }
    auto time_ns = [&](auto&& call) {
      long sink = 0;
      const auto start = std::chrono::steady_clock::now();
      for (int round = 0; round < 3; ++round) {
        for (std::size_t i = 0; i < from.size(); ++i) sink += call(from[i], to[i]);
      }
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      CHECK(sink >= 0);
      return 1e9 * s / (3.0 * static_cast<double>(from.size()));
    };
    const double grid_ns =
        time_ns([&](const Vec<2>& a, const Vec<2>& b) { return grid.motion_free(a, b, point); });
    const double world_ns =
        time_ns([&](const Vec<2>& a, const Vec<2>& b) { return world.motion_free(a, b); });
    MESSAGE("maze512-2-5, ends up to "
            << steer << " apart: " << from.size() << " segments (" << free_count << " free), "
            << agree << " agree, " << conservative << " conservative, " << missed
            << " missed; cells visited " << total.cells_visited << " (bound " << total.max_bound
            << "); grid " << grid_ns << " ns per check, World on " << n << " merged boxes "
            << world_ns << " ns");
    CHECK(missed == 0);
    CHECK(over == 0);
    CHECK(conservative * 1000 <= static_cast<long>(from.size()));
  }
  MESSAGE("memory: grid " << grid.storage_bytes() << " bytes (" << grid.cell_count()
                          << " cells), World box form " << world_bytes << " bytes (" << rects.size()
                          << " boxes)");
  CHECK(grid.storage_bytes() * 8 == grid.cell_count());
}
