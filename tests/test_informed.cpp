// Informed sampling: uniform over the prolate hyperspheroid {x : |x - s| + |x - g| <= c}, never
// outside it, and planners that use it keep every conformance promise.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "ibrrt/ibrrt.hpp"
#include "support/scenes.hpp"

using namespace ibrrt;
using namespace ibrrt::test;

namespace {

// Exposes the sampler of an initialised planner.
template <int Dim>
struct Probe : IbRrtStar<Dim> {
  using PlannerBase<Dim>::sample_informed;
};

template <int Dim>
void check_spheroid(const Vec<Dim>& s, const Vec<Dim>& g, Scalar c) {
  StaticWorld<Dim, 1> world;
  REQUIRE(world.init(Aabb<Dim>{Vec<Dim>::Constant(-100), Vec<Dim>::Constant(100)},
                     Robot<Dim>::point()) == Status::ok);
  REQUIRE(world.finalize() == Status::ok);
  static Probe<Dim> probe;
  Params p;
  p.max_nodes = 64;
  p.seed = 99;
  std::vector<std::byte> buf(Probe<Dim>::bytes_required(p) + 16);
  void* storage =
      reinterpret_cast<void*>((reinterpret_cast<std::uintptr_t>(buf.data()) + 15) / 16 * 16);
  REQUIRE(probe.init(p, world, s, g, storage, Probe<Dim>::bytes_required(p)) == Status::ok);
  // Back to the unit ball: b = L^-1 C^T (x - centre); C is a reflection onto the s-g axis.
  const double c_min = double((g - s).norm());
  const Eigen::Matrix<double, Dim, 1> a = ((g - s).template cast<double>() / c_min);
  const Eigen::Matrix<double, Dim, 1> centre = ((s + g).template cast<double>() / 2);
  const double r1 = double(c) / 2, r2 = std::sqrt(double(c) * double(c) - c_min * c_min) / 2;
  // A direction across the axis, to test the two sides.
  Eigen::Matrix<double, Dim, 1> perp =
      Eigen::Matrix<double, Dim, 1>::Unit(std::abs(a[0]) < 0.9 ? 0 : 1);
  perp -= perp.dot(a) * a;
  constexpr int kDraws = 200000;
  int inner = 0, positive_axis = 0, positive_side = 0;
  for (int i = 0; i < kDraws; ++i) {
    const Vec<Dim> x = probe.sample_informed(c);
    const double len = double((x - s).norm()) + double((x - g).norm());
    REQUIRE(len <= double(c) * (1 + 1e-5));  // never outside the spheroid
    const Eigen::Matrix<double, Dim, 1> d = x.template cast<double>() - centre;
    const double along = d.dot(a);
    const Eigen::Matrix<double, Dim, 1> across = d - along * a;
    const double b2 = (along / r1) * (along / r1) + across.squaredNorm() / (r2 * r2);
    if (b2 <= std::pow(0.5, 2)) ++inner;  // the inner half-radius ball
    if (along > 0) ++positive_axis;
    if (across.dot(perp) > 0) ++positive_side;
  }
  // Uniform in the ball: P(|b| <= 1/2) = 2^-Dim; halves are equally likely. 5 sigma of a
  // binomial(200000, p) is at most 5 * sqrt(200000 / 4) = 1118.
  const double p_inner = std::pow(0.5, Dim);
  CHECK(std::abs(inner - kDraws * p_inner) < 1118);
  CHECK(std::abs(positive_axis - kDraws / 2) < 1118);
  CHECK(std::abs(positive_side - kDraws / 2) < 1118);
}

}  // namespace

TEST_CASE("informed samples are uniform in the spheroid and never outside it") {
  check_spheroid<2>(v<2>(-15, -60), v<2>(25, -75), Scalar(95));
  check_spheroid<2>(v<2>(0, 0), v<2>(10, 0), Scalar(10.5));
  check_spheroid<3>(v<3>(5, 50, 50), v<3>(95, 20, 40), Scalar(120));
  check_spheroid<3>(v<3>(0, 0, 0), v<3>(0, 0, 10), Scalar(30));  // axis along z
}

TEST_CASE("informed planners keep the conformance promises and beat uniform sampling here") {
  Query2 q;
  const auto& world = cluttered_a(q);
  for (std::uint64_t seed : {1u, 2u}) {
    double cost[2] = {0, 0};
    for (Sampling mode : {Sampling::uniform, Sampling::informed}) {
      Params p;
      p.seed = seed;
      p.max_nodes = 60000;
      p.sampling = mode;
      std::vector<std::byte> buf(IbRrtStar<2>::bytes_required(p) + 16);
      void* storage =
          reinterpret_cast<void*>((reinterpret_cast<std::uintptr_t>(buf.data()) + 15) / 16 * 16);
      IbRrtStar<2> planner;
      REQUIRE(planner.init(p, world, q.start, q.goal, storage, IbRrtStar<2>::bytes_required(p)) ==
              Status::ok);
      Scalar previous = kInfinity;
      for (int i = 0; i < 50000; ++i) {
        REQUIRE(planner.step() == Status::ok);
        REQUIRE(planner.best_cost() <= previous);
        previous = planner.best_cost();
        if (i % 5000 == 0) REQUIRE(planner.check_invariants(true).status == Status::ok);
      }
      REQUIRE(planner.has_solution());
      CHECK(double(planner.best_cost()) >= kClutteredAOptimum - 1e-3);
      cost[mode == Sampling::informed ? 1 : 0] = double(planner.best_cost());
    }
    MESSAGE("seed " << seed << ": uniform " << cost[0] << ", informed " << cost[1]);
    CHECK(cost[1] < cost[0]);
  }
}
