// Which route the best paths take on a 3D wall-and-hole scene, and whether the path optimiser
// alone converges (docs/design.md, "Path optimisation", says what it measured). Built with the
// tests, never run by ctest: it measures, it checks nothing.
//
//   bench_path_route SCENE SEED ITERATIONS [ib|rrt] [ALONE_STEPS]
//
// Runs tuned IB-RRT* (ib, the default) or RRT* with path optimisation for ITERATIONS steps. Every
// 100 steps it asks whether the optimised path (best_path) and the trees' path (tree_path) are in
// the optimum's route: each wall the exact optimum's path crosses (ports/host/optimum) crossed
// once, through the optimum's hole. It prints how many samples were, and how many had the
// trees' path in the optimum's route while the optimised one was not (the take-over rule copies
// a tree path only when it is cheaper). With ALONE_STEPS, it then runs the optimiser alone on the
// final path that many steps (16 checks each) and prints its cost as it goes.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "optimum/optimum_3d.hpp"
#include "scene/world_builder.hpp"

using namespace ibrrt;
using namespace ibrrt::host;

namespace {

bool in_route(const std::vector<Vec<3>>& p, const ExactOptimum& opt) {
  for (const WallCrossing& w : opt.crossings) {
    const double mid = 0.5 * (w.w0 + w.w1);
    int in_hole = 0, elsewhere = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double a = double(p[i][w.axis]), b = double(p[i + 1][w.axis]);
      if ((a - mid) * (b - mid) > 0 || a == b || (a == mid && i > 0)) continue;
      const double t = (mid - a) / (b - a);
      bool chamber = true, hole = true;
      for (int k = 0; k < 3; ++k) {
        if (k == w.axis) continue;
        const auto kk = static_cast<std::size_t>(k);
        const double q = double(p[i][k]) + t * (double(p[i + 1][k]) - double(p[i][k]));
        if (q < w.chamber.lo[kk] - 1e-6 || q > w.chamber.hi[kk] + 1e-6) chamber = false;
        if (q < w.hole.lo[kk] - 1e-3 || q > w.hole.hi[kk] + 1e-3) hole = false;
      }
      if (chamber) ++(hole ? in_hole : elsewhere);
    }
    if (in_hole != 1 || elsewhere != 0) return false;
  }
  return true;
}

template <template <int> class P>
int run(const SceneDesc& desc, const HostWorld<3>& world, const ExactOptimum& opt,
        std::uint64_t seed, long iterations, long alone) {
  Params params = tuned_params(Params{});
  params.path_opt = true;
  params.seed = seed;
  params.max_nodes = 100000;
  AlignedBuffer storage(P<3>::bytes_required(params));
  P<3> planner;
  if (planner.init(params, world, to_vec<3>(desc.start), to_vec<3>(desc.goal), storage.data(),
                   storage.size()) != Status::ok) {
    return 2;
  }
  std::vector<Vec<3>> a(static_cast<std::size_t>(params.max_path_points)),
      b(static_cast<std::size_t>(params.max_nodes));
  long samples = 0, opt_in = 0, tree_in = 0, tree_only = 0;
  for (long it = 1; it <= iterations; ++it) {
    if (planner.step() != Status::ok) return 2;
    if (!planner.has_solution() || it % 100 != 0) continue;
    std::int32_t n = 0, m = 0;
    if (planner.best_path(a.data(), std::int32_t(a.size()), &n) != Status::ok) return 2;
    if (planner.tree_path(b.data(), std::int32_t(b.size()), &m) != Status::ok) return 2;
    const bool ra = in_route(std::vector<Vec<3>>(a.begin(), a.begin() + n), opt);
    const bool rb = in_route(std::vector<Vec<3>>(b.begin(), b.begin() + m), opt);
    ++samples;
    opt_in += ra;
    tree_in += rb;
    tree_only += rb && !ra;
  }
  std::printf(
      "%s seed %llu, %ld iterations: %.5f c*; of %ld samples, optimised path in the optimum's "
      "route %ld, trees' path %ld, trees' path only %ld\n",
      P<3>::kName, static_cast<unsigned long long>(seed), iterations,
      double(planner.best_cost()) / opt.cost, samples, opt_in, tree_in, tree_only);
  if (alone <= 0 || !planner.has_solution()) return 0;
  std::int32_t n = 0;
  if (planner.best_path(a.data(), std::int32_t(a.size()), &n) != Status::ok) return 2;
  std::vector<std::byte> scratch(detail::PathOptimizer<3>::bytes(params.max_path_points));
  detail::PathOptimizer<3> po;
  po.init(scratch.data(), params.max_path_points, seed,
          detail::path_rounding_guard<3>(world.bounds()));
  for (std::int32_t i = 0; i < n; ++i) po.set_point(i, a[static_cast<std::size_t>(i)]);
  detail::PathWork work;
  po.finish_load(n, planner.best_cost(), work);
  for (long s = 1; s <= alone; ++s) {
    (void)po.improve(world, 16, 16, work);
    if ((s & (s - 1)) == 0 || s == alone) {
      std::printf("  alone, step %ld: %.6f c*, %d points\n", s, po.length() / opt.cost, po.size());
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_path_route SCENE SEED ITERATIONS [ib|rrt] [ALONE_STEPS]\n");
    return 2;
  }
  SceneDesc desc;
  SceneLines lines;
  SceneError err;
  ExactOptimum opt;
  HostWorld<3> world;
  if (!load_scene(argv[1], desc, lines, err) || desc.dim != 3 ||
      !optimal_path_3d(desc, lines, opt, err) || !build_world<3>(desc, lines, world, err)) {
    std::fprintf(stderr, "bench_path_route: %s: not a 3D scene with an exact optimum\n", argv[1]);
    return 2;
  }
  const auto seed = std::strtoull(argv[2], nullptr, 10);
  const long iterations = std::atol(argv[3]);
  const bool rrt = argc > 4 && std::string(argv[4]) == "rrt";
  const long alone = argc > 5 ? std::atol(argv[5]) : 0;
  return rrt ? run<RrtStar>(desc, world, opt, seed, iterations, alone)
             : run<IbRrtStar>(desc, world, opt, seed, iterations, alone);
}
