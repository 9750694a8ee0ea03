// ibrrt cortex-m port — the --wcet job: one planner in the bounded mode with a recycled node
// budget, for as many iterations as asked, every step() timed in SysTick ticks (40 executed
// instructions each under qemu -icount shift=0) into a histogram in static storage, and the
// distribution printed in instructions. It shows the worst-case targets of issue 4 in executed
// instructions, which the host (no PMU in this VM) cannot count.
//
// Output lines (all machine-dependent, hence "target " like job.hpp's timing lines):
//   target wcet SCENE planner P mode M seed S iterations N max_nodes K
//   target wcet_result status ST iterations N nodes K first_solution_iteration F cost DEC
//   target wcet_instructions min A median B p99 C p999 D max E over N (ticks x 40, ...)
//   target wcet_ratio p999/median X.XX max/median Y.YY
//   target wcet_target eps E iteration I instructions N   (or: eps E not_reached), for eps 0.01
//     and 0.001 where the scene's optimum is known: the first iteration whose best cost is within
//     (1 + E) c*, and the instructions of all steps up to it (the timer's ticks x 40, summed)
//   target wcet_bins sum N overflow O bins B instructions_per_bin 40
//   target wcet_slowest iteration I samples ... (every IterationCounters field, on three lines:
//     wcet_slowest, wcet_slowest_more, wcet_slowest_path)
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/ibrrt.hpp"
#include "job.hpp"
#include "scenes.hpp"

namespace ibrrt::cm {

// Exact per-iteration tick counts: one bin per tick value below kBins, one overflow bin for the
// rest (the maximum is kept exactly besides). One tick is the timer's resolution (40
// instructions), so the bins lose nothing the timer gives; 16,384 of them reach 655,360
// instructions, about 40 times the bounded mode's medians, in 64 KiB of .bss.
class TickHistogram {
 public:
  static constexpr std::uint32_t kBins = 16384;

  void clear();
  void add(std::uint64_t ticks) {
    ++bins_[ticks < kBins ? ticks : kBins];
    ++count_;
    min_ = ticks < min_ ? ticks : min_;
    max_ = ticks > max_ ? ticks : max_;
  }
  std::uint64_t count() const { return count_; }
  std::uint64_t min() const { return count_ ? min_ : 0; }
  std::uint64_t max() const { return max_; }
  std::uint64_t overflow() const { return bins_[kBins]; }
  std::uint64_t bin_sum() const;  // the bins added up: count() unless something is wrong
  // Nearest rank: the smallest t with at least ceil(count * num / den) samples <= t. kBins if
  // that rank lies in the overflow bin (the value is then only known to be >= kBins).
  std::uint64_t quantile(std::uint64_t num, std::uint64_t den) const;

 private:
  std::uint32_t bins_[kBins + 1] = {};
  std::uint64_t count_ = 0;
  std::uint64_t min_ = ~std::uint64_t{0};
  std::uint64_t max_ = 0;
};

struct WcetSpec {
  std::uint64_t seed = 1;
  std::int64_t iterations = 1'000'000;
  std::int32_t max_nodes = 0;
  bool tuned = false;  // tuned_params() under the caps (informed, pruning, path bias, path opt)
};

// The parameters of a --wcet run: bounded_params() with BudgetPolicy::recycle, uniform sampling
// and no pruning, or (tuned) tuned_params() under the same caps.
constexpr Params wcet_params(const WcetSpec& spec) {
  Params p = spec.tuned ? tuned_params(Params{}) : Params{};
  // Path optimisation (on in tuned_params) with a target's share: 4 motion checks and 4 vertex
  // visits per step (half the planner's own cap of 8), a path of at most 256 points (2,560 B of
  // scratch in 2D; (A)'s optimised paths have 10-30, its raw tree paths 100-300, which wait for
  // a shorter one).
  p.path_opt_checks = 4;
  p.path_opt_vertices = 4;
  p.max_path_points = 256;
  p = bounded_params(p);
  p.budget_policy = BudgetPolicy::recycle;
  p.seed = spec.seed;
  p.max_nodes = spec.max_nodes;
  return p;
}

// The distribution's lines (wcet_instructions, wcet_ratio, wcet_bins) and the slowest
// iteration's counters.
void report_wcet(const TickHistogram& hist, std::uint32_t instructions_per_tick,
                 std::int64_t slowest, const IterationCounters& c, LineSink out);

// The timer's floor: the same two tick reads around nothing, `iterations` times.
void run_empty_loop(std::int64_t iterations, std::uint64_t (*ticks)(), TickHistogram& hist,
                    std::uint32_t instructions_per_tick, LineSink out);

// Builds world from scene, initialises planner on storage with wcet_params(spec) and runs
// spec.iterations timed steps. Returns 0 when the run completed (solved or not: the figure is
// the time), 2 when the world, the parameters or the storage were rejected or a step failed.
template <class PlannerT, int Dim, std::int32_t MaxObstacles>
int run_wcet(const SceneTable& scene, StaticWorld<Dim, MaxObstacles>& world, PlannerT& planner,
             void* storage, std::size_t storage_bytes, const WcetSpec& spec,
             std::uint64_t (*ticks)(), std::uint32_t instructions_per_tick, TickHistogram& hist,
             LineSink out) {
  const Params params = wcet_params(spec);
  Line()
      .str("target wcet ")
      .str(scene.name)
      .str(" planner ")
      .str(PlannerT::kName)
      .str(" mode ")
      .str(spec.tuned ? "bounded+recycle+tuned" : "bounded+recycle")
      .str(" seed ")
      .u64(spec.seed)
      .str(" iterations ")
      .i64(spec.iterations)
      .str(" max_nodes ")
      .i64(spec.max_nodes)
      .emit(out);
  if (build_world(scene, world) != Status::ok) {
    Line().str("target wcet_result world_rejected").emit(out);
    return 2;
  }
  const Status init = planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                                   storage, storage_bytes);
  if (init != Status::ok) {
    Line().str("target wcet_result ").str(to_string(init)).emit(out);
    return 2;
  }
  hist.clear();
  // Convergence on the target: the first step that brings the best cost within (1 + eps) c*, and
  // the instructions every step took until then.
  constexpr float kEps[2] = {0.01f, 0.001f};
  std::int64_t target_iteration[2] = {-1, -1};
  std::uint64_t target_ticks[2] = {0, 0};
  std::uint64_t total_ticks = 0;
  std::int64_t slowest = -1;
  std::uint64_t slowest_ticks = 0;
  IterationCounters slowest_counters{};
  for (std::int64_t i = 0; i < spec.iterations; ++i) {
    const std::uint64_t t0 = ticks();
    const Status s = planner.step();
    const std::uint64_t t1 = ticks();
    // With recycle a full budget is not the end of the run (begin_iteration frees a leaf or
    // tries again next time), so anything but ok is a failure.
    if (s != Status::ok) {
      Line().str("target wcet_result step_failed ").str(to_string(s)).emit(out);
      return 2;
    }
    const std::uint64_t dt = t1 - t0;
    hist.add(dt);
    total_ticks += dt;
    for (int k = 0; k < 2; ++k) {
      if (target_iteration[k] < 0 && scene.optimum > 0 &&
          planner.best_cost() <= (1 + kEps[k]) * scene.optimum) {
        target_iteration[k] = planner.iterations();
        target_ticks[k] = total_ticks;
      }
    }
    if (slowest < 0 || dt > slowest_ticks) {
      slowest_ticks = dt;
      slowest = i;
      slowest_counters = planner.last_iteration();
    }
  }
  Line()
      .str("target wcet_result status ")
      .str(to_string(finish_status(planner)))
      .str(" iterations ")
      .i64(planner.iterations())
      .str(" nodes ")
      .i64(planner.node_count())
      .str(" first_solution_iteration ")
      .i64(planner.first_solution_iteration())
      .str(" cost ")
      .fixed(planner.best_cost())
      .emit(out);
  report_wcet(hist, instructions_per_tick, slowest, slowest_counters, out);
  for (int k = 0; k < 2 && scene.optimum > 0; ++k) {
    Line line;
    line.str("target wcet_target eps ").fixed(kEps[k], 3);
    if (target_iteration[k] < 0) {
      line.str(" not_reached");
    } else {
      line.str(" iteration ")
          .i64(target_iteration[k])
          .str(" instructions ")
          .u64(target_ticks[k] * instructions_per_tick);
    }
    line.emit(out);
  }
  return 0;
}

}  // namespace ibrrt::cm
