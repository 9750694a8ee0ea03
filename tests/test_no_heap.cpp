// No heap after init: global operator new and malloc are replaced by counting versions (under
// AddressSanitizer, counted through its allocator's hook instead), and thousands of iterations of
// every planner, for every robot and obstacle kind, allocate nothing.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

#include "support/counting_allocator.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

template <template <int> class P, int Dim, class W>
long allocations_during_run(const W& world, const Vec<Dim>& start, const Vec<Dim>& goal) {
  static P<Dim> planner;
  alignas(16) static std::byte storage[4 << 20];
  Params params;
  params.max_nodes = 20000;
  REQUIRE(P<Dim>::bytes_required(params) <= sizeof(storage));
  REQUIRE(planner.init(params, world, start, goal, storage, sizeof(storage)) == Status::ok);
  g_allocations = 0;
  g_counting = true;
  const Status s = solve(planner, 5000);
  g_counting = false;
  CHECK((s == Status::solved || s == Status::no_solution_yet));
  return g_allocations.load();
}

// Every obstacle kind in one world, for the given robot.
template <int Dim>
StaticWorld<Dim, 32, 64>& mixed_world(const Robot<Dim>& robot) {
  static StaticWorld<Dim, 32, 64> w;
  REQUIRE(w.init(Aabb<Dim>{Vec<Dim>::Zero(), Vec<Dim>::Constant(100)}, robot) == Status::ok);
  Vec<Dim> c = Vec<Dim>::Constant(30), s = Vec<Dim>::Constant(8);
  REQUIRE(w.add_box(c, s) == Status::ok);
  c[0] = 60;
  REQUIRE(w.add_sphere(c, 5) == Status::ok);
  c[1] = 60;
  Mat<Dim> rot = Mat<Dim>::Identity();
  rot(0, 0) = rot(1, 1) = Scalar(0.8);
  rot(0, 1) = Scalar(-0.6);
  rot(1, 0) = Scalar(0.6);
  REQUIRE(w.add_oriented_box(c, s, rot) == Status::ok);
  Vec<Dim> a = Vec<Dim>::Constant(20), b = Vec<Dim>::Constant(20);
  a[1] = 60;
  b[1] = 75;
  REQUIRE(w.add_capsule(a, b, 3) == Status::ok);
  Vec<Dim> verts[Dim + 1];
  for (int i = 0; i <= Dim; ++i) {
    verts[i] = Vec<Dim>::Constant(75);
    if (i > 0) verts[i][i - 1] += 10;
  }
  REQUIRE(w.add_polytope(verts, Dim + 1) == Status::ok);
  REQUIRE(w.finalize() == Status::ok);
  return w;
}

template <int Dim>
void every_planner_every_shape(const Robot<Dim>& robot) {
  auto& w = mixed_world<Dim>(robot);
  const Vec<Dim> start = Vec<Dim>::Constant(5), goal = Vec<Dim>::Constant(95);
  CHECK(allocations_during_run<RrtStar, Dim>(w, start, goal) == 0);
  CHECK(allocations_during_run<BRrtStar, Dim>(w, start, goal) == 0);
  CHECK(allocations_during_run<IbRrtStar, Dim>(w, start, goal) == 0);
}

}  // namespace

TEST_CASE("the counting allocator sees an allocation when there is one") {
  g_allocations = 0;
  g_counting = true;
  auto* p = new int(3);
  g_counting = false;
  delete p;
  CHECK(g_allocations.load() == 1);  // so a zero below means something
}

TEST_CASE("no heap after init: 2D, point / sphere / box robots among all obstacle kinds") {
  every_planner_every_shape<2>(Robot<2>::point());
  every_planner_every_shape<2>(Robot<2>::sphere(1));
  every_planner_every_shape<2>(Robot<2>::box(Vec<2>(2, 1)));
}

TEST_CASE("no heap after init: 3D, point / sphere / box robots among all obstacle kinds") {
  every_planner_every_shape<3>(Robot<3>::point());
  every_planner_every_shape<3>(Robot<3>::sphere(1));
  every_planner_every_shape<3>(Robot<3>::box(Vec<3>(2, 1, 1.5f)));
}

TEST_CASE("no heap on 2D-Cluttered (A) over many iterations") {
  Query2 q;
  const auto& w = cluttered_a(q);
  CHECK(allocations_during_run<IbRrtStar, 2>(w, q.start, q.goal) == 0);
}
