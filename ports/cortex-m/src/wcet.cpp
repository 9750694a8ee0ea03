// ibrrt cortex-m port — the --wcet job's histogram and report (wcet.hpp).
#include "wcet.hpp"

namespace ibrrt::cm {

void TickHistogram::clear() {
  for (std::uint32_t& b : bins_) b = 0;
  count_ = 0;
  min_ = ~std::uint64_t{0};
  max_ = 0;
}

std::uint64_t TickHistogram::bin_sum() const {
  std::uint64_t sum = 0;
  for (const std::uint32_t b : bins_) sum += b;
  return sum;
}

std::uint64_t TickHistogram::quantile(std::uint64_t num, std::uint64_t den) const {
  if (count_ == 0) return 0;
  // ceil(count * num / den), at least 1: count <= 2^30 and num <= den, so no overflow.
  std::uint64_t rank = (count_ * num + den - 1) / den;
  rank = rank ? rank : 1;
  std::uint64_t seen = 0;
  for (std::uint32_t t = 0; t < kBins; ++t) {
    seen += bins_[t];
    if (seen >= rank) return t;
  }
  return kBins;
}

namespace {

// a / b to two decimals, rounded half up, from integers (no float formatting).
Line& ratio(Line& l, std::uint64_t a, std::uint64_t b) {
  if (b == 0) return l.str("inf");
  const std::uint64_t hundredths = (a * 200 + b) / (2 * b);
  l.u64(hundredths / 100).str(".");
  if (hundredths % 100 < 10) l.str("0");
  return l.u64(hundredths % 100);
}

// An instruction count from a tick quantile: "+" marks a quantile in the overflow bin, whose
// value is only known to be at least this.
Line& instructions(Line& l, std::uint64_t ticks, std::uint32_t k) {
  l.u64(ticks * k);
  return ticks >= TickHistogram::kBins ? l.str("+") : l;
}

}  // namespace

void report_wcet(const TickHistogram& hist, std::uint32_t k, std::int64_t slowest,
                 const IterationCounters& c, LineSink out) {
  const std::uint64_t median = hist.quantile(1, 2);
  const std::uint64_t p99 = hist.quantile(99, 100);
  const std::uint64_t p999 = hist.quantile(999, 1000);
  Line l;
  l.str("target wcet_instructions min ");
  instructions(l, hist.min(), k).str(" median ");
  instructions(l, median, k).str(" p99 ");
  instructions(l, p99, k).str(" p999 ");
  instructions(l, p999, k).str(" max ").u64(hist.max() * k).str(" over ").u64(hist.count());
  l.str(" (ticks x ").u64(k).str(", qemu -icount shift=0)").emit(out);
  Line r;
  r.str("target wcet_ratio p999/median ");
  ratio(r, p999, median).str(" max/median ");
  ratio(r, hist.max(), median).emit(out);
  Line()
      .str("target wcet_bins sum ")
      .u64(hist.bin_sum())
      .str(" overflow ")
      .u64(hist.overflow())
      .str(" bins ")
      .u64(TickHistogram::kBins)
      .str(" instructions_per_bin ")
      .u64(k)
      .emit(out);
  Line()
      .str("target wcet_slowest iteration ")
      .i64(slowest)
      .str(" samples ")
      .u64(c.samples)
      .str(" state_checks ")
      .u64(c.state_checks)
      .str(" motion_checks ")
      .u64(c.motion_checks)
      .str(" narrowphase ")
      .u64(c.narrowphase)
      .str(" hash_cells ")
      .u64(c.hash_cells)
      .str(" hash_nodes ")
      .u64(c.hash_nodes)
      .str(" near_entries ")
      .u64(c.near_entries)
      .str(" inserted ")
      .u64(c.inserted)
      .str(" rewired ")
      .u64(c.rewired)
      .str(" propagation_steps ")
      .u64(c.propagation_steps)
      .str(" child_list_steps ")
      .u64(c.child_list_steps)
      .emit(out);
  // The rest of the counters on a second line (a Line holds 255 characters).
  Line()
      .str("target wcet_slowest_more connections ")
      .u64(c.connections)
      .str(" hash_rebuild_nodes ")
      .u64(c.hash_rebuild_nodes)
      .str(" rewires_deferred ")
      .u64(c.rewires_deferred)
      .str(" removal_steps ")
      .u64(c.removal_steps)
      .str(" removed ")
      .u64(c.removed)
      .str(" unlink_steps ")
      .u64(c.unlink_steps)
      .str(" path_bias_steps ")
      .u64(c.path_bias_steps)
      .emit(out);
  Line()
      .str("target wcet_slowest_path path_opt_checks ")
      .u64(c.path_opt_checks)
      .str(" path_opt_vertices ")
      .u64(c.path_opt_vertices)
      .str(" path_opt_walk ")
      .u64(c.path_opt_walk)
      .emit(out);
}

void run_empty_loop(std::int64_t iterations, std::uint64_t (*ticks)(), TickHistogram& hist,
                    std::uint32_t k, LineSink out) {
  Line()
      .str("target wcet empty-loop planner empty mode - seed 0 iterations ")
      .i64(iterations)
      .str(" max_nodes 0")
      .emit(out);
  hist.clear();
  for (std::int64_t i = 0; i < iterations; ++i) {
    const std::uint64_t t0 = ticks();
    // Keeps the compiler from merging the two reads or moving work between them.
    asm volatile("" ::: "memory");
    const std::uint64_t t1 = ticks();
    hist.add(t1 - t0);
  }
  Line().str("target wcet_result status - iterations ").i64(iterations).emit(out);
  report_wcet(hist, k, -1, IterationCounters{}, out);
}

}  // namespace ibrrt::cm
