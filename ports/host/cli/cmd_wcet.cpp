// `ibrrt wcet SCENE [options]`: times every iteration of one planning run and reports the
// distribution (min, median, p99, p99.9, max, max/median) with each work counter's
// per-iteration maximum. A wall-clock tail on a host has causes outside the code, so every
// iteration is also counted (getrusage around each step): page faults and context switches,
// and where the kernel allows it the executed instructions and cache misses
// (perf_event_open). The slowest iterations are listed with those counts, so the tail can be
// attributed. `--rt` sets the process up as cyclictest (rt-tests) does before it measures:
// memory locked, pages touched before the first iteration, one core, SCHED_FIFO. `--empty`
// measures the same way on an empty loop: the machine's noise floor.
#include <fcntl.h>
#include <linux/perf_event.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "ibrrt/ibrrt.hpp"
#include "report/json.hpp"
#include "scene/world_builder.hpp"

namespace ibrrt::host {
namespace {

using Clock = std::chrono::steady_clock;

struct WcetOptions {
  std::string scene;
  std::string planner = "ib-rrt-star";
  std::int64_t iterations = 100'000;
  std::int32_t nodes = 0;  // 0: iterations + 2
  std::uint64_t seed = 1;
  bool bounded = false;
  bool path_opt = false;             // --path-opt on|off (Params::path_opt)
  std::int32_t path_opt_checks = 0;  // --path-opt-checks N (0: the Params default)
  bool json = false;
  bool empty = false;
  bool markdown = false;
  bool rt = false;
  bool prefault = false;                 // Params::prefault_storage (implied by --rt)
  bool recycle = false;                  // BudgetPolicy::recycle: a run longer than the node budget
  std::int32_t propagation_budget = -1;  // -1: the mode's (bounded_params(): 256)
  bool usage = true;                     // getrusage around every step
  int pin = -1;
  int priority = 80;      // SCHED_FIFO priority with --rt (cyclictest's examples use 80 - 99)
  int top = 10;           // slowest iterations listed
  std::int64_t work = 0;  // --empty: rounds of constant work in the loop's body
  std::string csv, svg;
};

constexpr const char* kUsage =
    "usage: ibrrt wcet SCENE [--planner P] [--iterations N] [--nodes N] [--recycle] [--seed N]\n"
    "                  [--bounded] [--rt] [--priority N] [--prefault] [--pin CPU]\n"
    "                  [--propagation-budget N] [--no-usage] [--top N] [--csv FILE]\n"
    "                  [--svg FILE] [--json | --markdown] [--path-opt on|off]\n"
    "                  [--path-opt-checks N]\n"
    "       ibrrt wcet --empty [--work N] [the same options]\n"
    "Times every iteration of one run (steady clock) and prints min, median, p99, p99.9, max,\n"
    "max/median and each work counter's per-iteration maximum. Around every step it also reads\n"
    "getrusage (page faults, context switches; --no-usage: not) and, where perf events are\n"
    "allowed, instructions and cache misses; the --top slowest iterations (10) are listed with\n"
    "them, and the iterations at or above p99.9 are split by cause. --bounded runs the bounded\n"
    "variant (ibrrt::bounded_params), --recycle BudgetPolicy::recycle (a run may then be longer\n"
    "than --nodes, as on Cortex-M), --propagation-budget N overrides Params::propagation_budget\n"
    "(0: unbounded), --pin pins the process to a core, --prefault sets\n"
    "Params::prefault_storage (init() writes the storage once). --rt: mlockall, prefault\n"
    "(Params::prefault_storage, the stack and the result arrays), /dev/cpu_dma_latency 0, pin\n"
    "(--pin, else the last core), SCHED_FIFO at --priority (80) during the loop; each step's\n"
    "result is printed. --empty times an empty loop instead (the noise floor); --work N gives\n"
    "its body N rounds of constant arithmetic. --csv writes one row per iteration, --svg a\n"
    "histogram of iteration times, --markdown one table row (header: --markdown --help-header).\n"
    "--path-opt on|off sets Params::path_opt (default off), --path-opt-checks its work cap.\n";

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "ibrrt: " << what << "\n";
  std::exit(2);
}

std::int64_t parse_int(const std::string& flag, const char* v) {
  char* end = nullptr;
  const long long x = std::strtoll(v, &end, 10);
  if (*v == '\0' || *end != '\0') fail(flag + ": not an integer: " + v);
  return x;
}

constexpr const char* kMarkdownHeader =
    "| scene | planner | mode | rt | iterations | median ns | p99 ns | p99.9 ns | max ns | "
    "p99.9/median | max/median | median instr. | max instr. | max/median instr. | "
    "minor faults | invol. switches | >= p99.9: fault / switch / neither |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";

WcetOptions parse(int argc, char** argv) {
  WcetOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(a + ": missing value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--planner") {
      o.planner = value();
    } else if (a == "--iterations") {
      o.iterations = parse_int(a, value());
    } else if (a == "--nodes") {
      o.nodes = static_cast<std::int32_t>(parse_int(a, value()));
    } else if (a == "--seed") {
      o.seed = static_cast<std::uint64_t>(parse_int(a, value()));
    } else if (a == "--pin") {
      o.pin = static_cast<int>(parse_int(a, value()));
    } else if (a == "--priority") {
      o.priority = static_cast<int>(parse_int(a, value()));
    } else if (a == "--top") {
      o.top = static_cast<int>(parse_int(a, value()));
    } else if (a == "--work") {
      o.work = parse_int(a, value());
    } else if (a == "--csv") {
      o.csv = value();
    } else if (a == "--svg") {
      o.svg = value();
    } else if (a == "--bounded") {
      o.bounded = true;
    } else if (a == "--rt") {
      o.rt = true;
    } else if (a == "--prefault") {
      o.prefault = true;
    } else if (a == "--recycle") {
      o.recycle = true;
    } else if (a == "--propagation-budget") {
      o.propagation_budget = static_cast<std::int32_t>(parse_int(a, value()));
    } else if (a == "--no-usage") {
      o.usage = false;
    } else if (a == "--path-opt") {
      const std::string v = value();
      if (v != "on" && v != "off") fail("--path-opt: not on or off: " + v);
      o.path_opt = v == "on";
    } else if (a == "--path-opt-checks") {
      o.path_opt_checks = static_cast<std::int32_t>(parse_int(a, value()));
      if (o.path_opt_checks < 1 || o.path_opt_checks > kMaxPathOptWork) {
        fail("--path-opt-checks must be in [1, " + std::to_string(kMaxPathOptWork) + "]");
      }
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--markdown") {
      o.markdown = true;
    } else if (a == "--help-header") {
      std::cout << kMarkdownHeader;
      std::exit(0);
    } else if (a == "--empty") {
      o.empty = true;
    } else if (!a.empty() && a[0] == '-') {
      fail("wcet: unknown option: " + a);
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      fail("wcet: unexpected argument: " + a);
    }
  }
  if (o.scene.empty() && !o.empty) fail("wcet: missing SCENE (see 'ibrrt wcet --help')");
  if (o.iterations < 1) fail("--iterations must be >= 1");
  if (o.top < 0 || o.top > 1000) fail("--top must be in 0..1000");
  if (o.work < 0) fail("--work must be >= 0");
  if (o.work > 0 && !o.empty) fail("--work applies to --empty only");
  const int lo = sched_get_priority_min(SCHED_FIFO), hi = sched_get_priority_max(SCHED_FIFO);
  if (o.priority < lo || o.priority > hi) {
    fail("--priority must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  if (o.planner != "rrt-star" && o.planner != "b-rrt-star" && o.planner != "ib-rrt-star" &&
      o.planner != "birrt") {
    fail("unknown planner: " + o.planner);
  }
  return o;
}

// One perf counter of this thread (user space), where the kernel allows it. This VM has no
// PMU exposed (dmesg: "PMU not available due to virtualization"), so the hardware events fail
// with ENOENT here; the reason is kept and printed.
class PerfCounter {
 public:
  PerfCounter(std::uint64_t config, const char* name) : name_(name) {
    perf_event_attr attr;
    std::memset(&attr, 0, sizeof attr);
    attr.type = PERF_TYPE_HARDWARE;
    attr.size = sizeof attr;
    attr.config = config;
    attr.exclude_kernel = 1;
    attr.exclude_hv = 1;
    fd_ = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
    if (fd_ >= 0) {
      ioctl(fd_, PERF_EVENT_IOC_ENABLE, 0);
    } else {
      error_ = std::strerror(errno);
    }
  }
  ~PerfCounter() {
    if (fd_ >= 0) close(fd_);
  }
  PerfCounter(const PerfCounter&) = delete;
  PerfCounter& operator=(const PerfCounter&) = delete;
  bool available() const { return fd_ >= 0; }
  const char* name() const { return name_; }
  // "ok", or why perf_event_open refused.
  std::string state() const { return available() ? std::string("ok") : error_; }
  std::int64_t read_now() const {
    if (fd_ < 0) return -1;
    std::int64_t v = 0;
    if (::read(fd_, &v, sizeof v) != static_cast<ssize_t>(sizeof v)) return -1;
    return v;
  }

 private:
  const char* name_;
  int fd_ = -1;
  std::string error_;
};

// This thread's page faults and context switches so far.
struct Usage {
  long minflt = 0, majflt = 0, nivcsw = 0, nvcsw = 0;
};
Usage usage_now() {
  rusage u;
  std::memset(&u, 0, sizeof u);
  getrusage(RUSAGE_THREAD, &u);
  return Usage{u.ru_minflt, u.ru_majflt, u.ru_nivcsw, u.ru_nvcsw};
}

// One CPU's interrupts (all lines of /proc/interrupts, and the local timer's alone) and steal
// time (/proc/stat, in USER_HZ ticks): what the kernel and the hypervisor took from the loop
// without a context switch. cpu < 0: all CPUs.
struct MachineCounts {
  std::int64_t interrupts = -1, timer = -1, steal_ticks = -1;
};
MachineCounts machine_counts(int cpu) {
  MachineCounts m;
  {
    std::ifstream f("/proc/interrupts");
    std::string header;
    if (f && std::getline(f, header)) {
      std::istringstream h(header);
      int cpus = 0;
      for (std::string w; h >> w;) ++cpus;
      std::int64_t all = 0, timer = 0;
      for (std::string line; std::getline(f, line);) {
        std::istringstream l(line);
        std::string name;
        l >> name;
        std::int64_t sum = 0;
        for (int c = 0; c < cpus; ++c) {
          std::int64_t v = 0;
          if (!(l >> v)) break;
          if (cpu < 0 || c == cpu) sum += v;
        }
        all += sum;
        if (name == "LOC:") timer = sum;
      }
      m.interrupts = all;
      m.timer = timer;
    }
  }
  std::ifstream s("/proc/stat");
  const std::string want = cpu < 0 ? "cpu" : "cpu" + std::to_string(cpu);
  for (std::string line; std::getline(s, line);) {
    std::istringstream l(line);
    std::string name;
    l >> name;
    if (name != want) continue;
    std::int64_t v[8] = {};
    for (auto& x : v) l >> x;
    m.steal_ticks = v[7];  // user nice system idle iowait irq softirq steal
    break;
  }
  return m;
}

// One step of --rt: what was asked, whether the kernel granted it, and the detail.
struct RtStep {
  std::string name;
  bool ok = false;
  std::string detail;
};

// The stack a step may reach, written once so that its pages are mapped (and, after
// mlockall, locked) before the loop: cyclictest's stack prefault.
constexpr std::size_t kStackPrefault = 256 * 1024;
[[gnu::noinline]] void prefault_stack() {
  unsigned char stack[kStackPrefault];
  // Through a volatile pointer, so the writes stay.
  volatile unsigned char* p = stack;
  for (std::size_t i = 0; i < kStackPrefault; i += 64) p[i] = 0;
}

struct Distribution {
  double min = 0, median = 0, p99 = 0, p999 = 0, max = 0;
};

Distribution distribution(std::vector<std::int64_t> v) {
  Distribution d;
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  auto at = [&v](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
    return static_cast<double>(v[std::min(i, v.size() - 1)]);
  };
  d.min = static_cast<double>(v.front());
  d.median = at(0.5);
  d.p99 = at(0.99);
  d.p999 = at(0.999);
  d.max = static_cast<double>(v.back());
  return d;
}

// The counters wcet reports, per step and as maxima: IBRRT_ITERATION_COUNTER_FIELDS (planner.hpp)
// without the five added with pruning, recycling and path bias (inserted_goal_tree,
// removal_steps, removed, unlink_steps, path_bias_steps), which its CSV and JSON columns have
// never carried; adding them changes the outputs that scripts/core-figures.sh reads.
// clang-format off: one field per line (clang-format 14 reflows such lists differently on each run)
#define IBRRT_COUNTERS(X) \
  X(samples)              \
  X(state_checks)         \
  X(motion_checks)        \
  X(narrowphase)          \
  X(hash_cells)           \
  X(hash_nodes)           \
  X(near_entries)         \
  X(inserted)             \
  X(rewired)              \
  X(propagation_steps)    \
  X(child_list_steps)     \
  X(connections)          \
  X(hash_rebuild_nodes)   \
  X(rewires_deferred)     \
  X(path_opt_checks)      \
  X(path_opt_vertices)    \
  X(path_opt_walk)
// clang-format on

struct Slow {
  std::size_t iteration = 0;  // 0-based
  std::int64_t ns = 0;
  IterationCounters c{};
};

struct Run {
  // Per iteration; sized and written before the loop, so that storing a sample maps no page.
  std::vector<std::int64_t> ns, instructions, cache_misses;
  std::vector<std::uint32_t> minflt, majflt, nivcsw, nvcsw;  // empty with --no-usage
  IterationCounters worst{}, bound{};
  std::vector<IterationCounters> all;  // only with --csv
  std::vector<Slow> slowest;           // the --top slowest, in no order until sorted
  double cost = -1;
  std::int32_t nodes = 0;
  std::uint64_t storage_bytes = 0;
  bool prefault = false;
  double init_ms = 0;
  Usage init_usage;  // page faults and switches of the planner's init (its storage included)
  MachineCounts before, after;
  std::string perf_instructions = "not tried", perf_cache_misses = "not tried";
};

// What --rt and the loop share: the steps taken and their results, and the CPU pinned to.
struct Context {
  std::vector<RtStep> steps;
  int cpu = -1;
  // --rt without the right to lock unlimited memory: mlockall just before the loop (after the
  // allocations, which MCL_FUTURE would make fail above RLIMIT_MEMLOCK), and undone after it.
  bool lock_before_loop = false;
};

void note_slow(Run& r, std::size_t top, std::size_t i, std::int64_t ns,
               const IterationCounters& c) {
  if (top == 0) return;
  if (r.slowest.size() < top) {
    r.slowest.push_back(Slow{i, ns, c});  // capacity reserved before the loop
    return;
  }
  std::size_t least = 0;
  for (std::size_t k = 1; k < r.slowest.size(); ++k) {
    if (r.slowest[k].ns < r.slowest[least].ns) least = k;
  }
  if (ns > r.slowest[least].ns) r.slowest[least] = Slow{i, ns, c};
}

std::string errno_text() { return std::string(std::strerror(errno)); }

// The loop every measurement shares. Only `step` is inside the two clock reads; the counter
// reads are outside them, so they cost the iteration nothing it reports (the empty loop shows
// what the clock reads themselves cost). With --rt the loop runs under SCHED_FIFO, and the
// process goes back to SCHED_OTHER after it, so sorting and printing do not hold the core.
template <class Step, class After>
void measure(const WcetOptions& o, Context& ctx, Run& r, Step&& step, After&& after) {
  const auto n = static_cast<std::size_t>(o.iterations);
  r.ns.assign(n, 0);
  if (o.usage) {
    r.minflt.assign(n, 0);
    r.majflt.assign(n, 0);
    r.nivcsw.assign(n, 0);
    r.nvcsw.assign(n, 0);
  }
  if (!o.csv.empty()) r.all.assign(n, IterationCounters{});
  r.slowest.reserve(static_cast<std::size_t>(o.top));
  PerfCounter instructions(PERF_COUNT_HW_INSTRUCTIONS, "instructions");
  PerfCounter misses(PERF_COUNT_HW_CACHE_MISSES, "cache-misses");
  r.perf_instructions = instructions.state();
  r.perf_cache_misses = misses.state();
  if (instructions.available()) r.instructions.assign(n, 0);
  if (misses.available()) r.cache_misses.assign(n, 0);
  if (o.rt && ctx.lock_before_loop) {
    rlimit limit;
    std::memset(&limit, 0, sizeof limit);
    getrlimit(RLIMIT_MEMLOCK, &limit);
    const bool locked = mlockall(MCL_CURRENT) == 0;
    ctx.steps.push_back(
        {"mlockall", locked,
         (locked
              ? std::string("MCL_CURRENT, just before the loop")
              : "mlockall(MCL_CURRENT): " + errno_text() + "; the pages are written, not locked") +
             " (RLIMIT_MEMLOCK " + std::to_string(limit.rlim_cur / 1024) + " KiB)"});
  }
  if (o.rt) {
    sched_param sp;
    std::memset(&sp, 0, sizeof sp);
    sp.sched_priority = o.priority;
    const bool ok = sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
    ctx.steps.push_back(
        {"sched_fifo", ok,
         ok ? "SCHED_FIFO priority " + std::to_string(o.priority) + " during the loop"
            : "sched_setscheduler(SCHED_FIFO): " + errno_text() +
                  "; the loop runs under SCHED_OTHER"});
  }
  r.before = machine_counts(ctx.cpu);
  std::size_t i = 0;
  for (; i < n; ++i) {
    const Usage u0 = o.usage ? usage_now() : Usage{};
    const std::int64_t m0 = misses.read_now();
    const std::int64_t i0 = instructions.read_now();
    const auto t0 = Clock::now();
    const bool ok = step();
    const auto t1 = Clock::now();
    const std::int64_t i1 = instructions.read_now();
    const std::int64_t m1 = misses.read_now();
    const Usage u1 = o.usage ? usage_now() : Usage{};
    if (!ok) break;
    const std::int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    r.ns[i] = ns;
    if (o.usage) {
      r.minflt[i] = static_cast<std::uint32_t>(u1.minflt - u0.minflt);
      r.majflt[i] = static_cast<std::uint32_t>(u1.majflt - u0.majflt);
      r.nivcsw[i] = static_cast<std::uint32_t>(u1.nivcsw - u0.nivcsw);
      r.nvcsw[i] = static_cast<std::uint32_t>(u1.nvcsw - u0.nvcsw);
    }
    if (instructions.available()) r.instructions[i] = i1 - i0;
    if (misses.available()) r.cache_misses[i] = m1 - m0;
    after(i, ns);
  }
  r.after = machine_counts(ctx.cpu);
  if (o.rt) {
    sched_param sp;
    std::memset(&sp, 0, sizeof sp);
    sched_setscheduler(0, SCHED_OTHER, &sp);
    if (ctx.lock_before_loop) munlockall();
  }
  for (auto* v : {&r.ns, &r.instructions, &r.cache_misses}) v->resize(std::min(v->size(), i));
  for (auto* v : {&r.minflt, &r.majflt, &r.nivcsw, &r.nvcsw}) v->resize(std::min(v->size(), i));
  if (r.all.size() > i) r.all.resize(i);
}

// Planner storage as a user of the library gets it from malloc or a static buffer: not yet
// written, so its pages are mapped at their first write (unless Params::prefault_storage or
// mlockall did that before the loop). The host's AlignedBuffer zero-fills and would hide this.
class RawStorage {
 public:
  explicit RawStorage(std::size_t bytes) : size_(bytes) {
    const std::size_t rounded =
        (bytes + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
    data_ = std::aligned_alloc(kStorageAlignment, std::max(rounded, kStorageAlignment));
    if (data_ == nullptr) fail("cannot allocate " + std::to_string(bytes) + " bytes of storage");
  }
  ~RawStorage() { std::free(data_); }
  RawStorage(const RawStorage&) = delete;
  RawStorage& operator=(const RawStorage&) = delete;
  void* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

template <int Dim, template <int> class P>
Run run(const WcetOptions& o, Context& ctx, const SceneDesc& scene, const World<Dim>& world,
        bool prefault) {
  Params params;
  if (o.bounded) params = bounded_params(params);
  params.seed = o.seed;
  params.prefault_storage = prefault;
  if (o.recycle) params.budget_policy = BudgetPolicy::recycle;
  if (o.propagation_budget >= 0) params.propagation_budget = o.propagation_budget;
  params.path_opt = o.path_opt;
  if (o.path_opt_checks > 0) params.path_opt_checks = params.path_opt_vertices = o.path_opt_checks;
  params.max_nodes =
      o.nodes > 0
          ? o.nodes
          : static_cast<std::int32_t>(std::min<std::int64_t>(o.iterations + 2, kMaxNodesLimit));
  if (validate(params) != Status::ok) fail("--nodes or --propagation-budget out of range");
  Run r;
  r.prefault = prefault;
  // Allocated outside the timed init: under mlockall(MCL_FUTURE) the allocation maps every page,
  // so init_ms is then the prefault pass alone; otherwise the pass also takes the page faults.
  RawStorage storage(P<Dim>::bytes_required(params));
  P<Dim> planner;
  const Usage u0 = usage_now();
  const auto t0 = Clock::now();
  const Status s = planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                                storage.data(), storage.size());
  const auto t1 = Clock::now();
  const Usage u1 = usage_now();
  if (s != Status::ok) fail(std::string("init: ") + to_string(s));
  r.init_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  r.init_usage = Usage{u1.minflt - u0.minflt, u1.majflt - u0.majflt, u1.nivcsw - u0.nivcsw,
                       u1.nvcsw - u0.nvcsw};
  r.storage_bytes = storage.size();
  r.bound = work_bound<Dim>(P<Dim>::kKind, params, world);
  const auto top = static_cast<std::size_t>(o.top);
  measure(
      o, ctx, r, [&planner] { return planner.step() == Status::ok; },
      [&](std::size_t i, std::int64_t ns) {
        const IterationCounters& c = planner.last_iteration();
#define IBRRT_MAX(f) r.worst.f = std::max(r.worst.f, c.f);
        IBRRT_COUNTERS(IBRRT_MAX)
#undef IBRRT_MAX
        if (!r.all.empty()) r.all[i] = c;
        note_slow(r, top, i, ns, c);
      });
  r.cost = planner.has_solution() ? static_cast<double>(planner.best_cost()) : -1;
  r.nodes = planner.node_count();
  return r;
}

template <int Dim>
Run dispatch(const WcetOptions& o, Context& ctx, const SceneDesc& scene, const World<Dim>& world,
             bool prefault) {
  if (o.planner == "rrt-star") return run<Dim, RrtStar>(o, ctx, scene, world, prefault);
  if (o.planner == "b-rrt-star") return run<Dim, BRrtStar>(o, ctx, scene, world, prefault);
  if (o.planner == "birrt") return run<Dim, BiRrt>(o, ctx, scene, world, prefault);
  return run<Dim, IbRrtStar>(o, ctx, scene, world, prefault);
}

// The noise floor: the same loop, clock reads and counter reads around a body that does
// nothing, or `--work N` rounds of a dependent multiply-add chain (the same instructions every
// iteration, no memory traffic), which shows what the machine does to an iteration of
// constant work as long as a planner's.
Run empty_loop(const WcetOptions& o, Context& ctx) {
  Run r;
  volatile std::uint64_t sink = 0;
  const std::int64_t rounds = o.work;
  const auto top = static_cast<std::size_t>(o.top);
  measure(
      o, ctx, r,
      [&sink, rounds] {
        std::uint64_t x = sink + 1;
        for (std::int64_t k = 0; k < rounds; ++k)
          x = x * 6364136223846793005ull + 1442695040888963407ull;
        sink = x;
        return true;
      },
      [&](std::size_t i, std::int64_t ns) { note_slow(r, top, i, ns, IterationCounters{}); });
  return r;
}

// How the iterations at or above a threshold (p99.9) split by what the OS counted in them,
// and the totals of the loop.
struct Attribution {
  bool counted = false;                                         // false with --no-usage
  std::uint64_t minflt = 0, majflt = 0, nivcsw = 0, nvcsw = 0;  // totals in the loop
  std::size_t with_fault = 0, with_invol = 0, with_vol = 0;     // iterations with >= 1
  std::size_t tail = 0, tail_fault = 0, tail_invol = 0, tail_vol = 0, tail_neither = 0;
  std::size_t clean = 0;  // iterations with no fault and no switch
  Distribution clean_ns;  // their distribution
};

Attribution attribute(const Run& r, double threshold) {
  Attribution a;
  if (r.minflt.size() != r.ns.size()) return a;
  a.counted = true;
  std::vector<std::int64_t> clean;
  clean.reserve(r.ns.size());
  for (std::size_t i = 0; i < r.ns.size(); ++i) {
    const bool fault = r.minflt[i] + r.majflt[i] > 0, invol = r.nivcsw[i] > 0, vol = r.nvcsw[i] > 0;
    a.minflt += r.minflt[i];
    a.majflt += r.majflt[i];
    a.nivcsw += r.nivcsw[i];
    a.nvcsw += r.nvcsw[i];
    a.with_fault += fault;
    a.with_invol += invol;
    a.with_vol += vol;
    if (static_cast<double>(r.ns[i]) >= threshold) {
      ++a.tail;
      a.tail_fault += fault;
      a.tail_invol += invol;
      a.tail_vol += vol;
      a.tail_neither += !fault && !invol && !vol;
    }
    if (!fault && !invol && !vol) clean.push_back(r.ns[i]);
  }
  a.clean = clean.size();
  a.clean_ns = distribution(std::move(clean));
  return a;
}

double ratio_of(double x, double y) { return y > 0 ? x / y : 0; }

std::string nonzero_counters(const IterationCounters& c) {
  std::string s;
#define IBRRT_NZ(f) \
  if (c.f != 0) s += (s.empty() ? "" : " ") + std::string(#f "=") + std::to_string(c.f);
  IBRRT_COUNTERS(IBRRT_NZ)
#undef IBRRT_NZ
  return s.empty() ? "-" : s;
}

// A histogram of iteration times on log-spaced bins, as a small standalone SVG.
std::string histogram_svg(const std::vector<std::int64_t>& ns, const std::string& title) {
  const double lo =
      std::log10(std::max<double>(1, static_cast<double>(*std::min_element(ns.begin(), ns.end()))));
  const double hi = std::log10(std::max<double>(
                        10, static_cast<double>(*std::max_element(ns.begin(), ns.end())))) +
                    1e-9;
  constexpr int kBins = 60;
  std::vector<std::int64_t> count(kBins, 0);
  for (std::int64_t v : ns) {
    const double x = (std::log10(std::max<double>(1, static_cast<double>(v))) - lo) / (hi - lo);
    ++count[static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>(x * kBins)))];
  }
  const double peak =
      std::log10(static_cast<double>(*std::max_element(count.begin(), count.end())) + 1);
  const double w = 640, h = 320, left = 60, bottom = 40, top = 30;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n<text x=\""
      << left << "\" y=\"18\">" << title << " (iterations per bin, log scale)</text>\n";
  const double bw = (w - left - 20) / kBins;
  for (int b = 0; b < kBins; ++b) {
    if (count[static_cast<std::size_t>(b)] == 0) continue;
    const double bh = (h - bottom - top) *
                      std::log10(static_cast<double>(count[static_cast<std::size_t>(b)]) + 1) /
                      peak;
    svg << "<rect x=\"" << left + b * bw << "\" y=\"" << h - bottom - bh << "\" width=\""
        << bw * 0.9 << "\" height=\"" << bh << "\" fill=\"#3b6ea5\"/>\n";
  }
  for (double e = std::ceil(lo); e <= hi; e += 1) {
    const double x = left + (e - lo) / (hi - lo) * (w - left - 20);
    svg << "<line x1=\"" << x << "\" y1=\"" << h - bottom << "\" x2=\"" << x << "\" y2=\""
        << h - bottom + 5 << "\" stroke=\"black\"/>\n<text x=\"" << x - 12 << "\" y=\""
        << h - bottom + 18 << "\">1e" << e << " ns</text>\n";
  }
  svg << "<line x1=\"" << left << "\" y1=\"" << h - bottom << "\" x2=\"" << w - 20 << "\" y2=\""
      << h - bottom << "\" stroke=\"black\"/>\n</svg>\n";
  return svg.str();
}

}  // namespace

int cmd_wcet(int argc, char** argv) {
  const WcetOptions o = parse(argc, argv);
  Context ctx;
  int latency_fd = -1;
  if (o.rt) {
    // First, as cyclictest does: MCL_FUTURE then maps and locks every later allocation too.
    // Root (CAP_IPC_LOCK) or an unlimited RLIMIT_MEMLOCK may lock every later allocation too.
    rlimit limit;
    std::memset(&limit, 0, sizeof limit);
    const bool unlimited = geteuid() == 0 || (getrlimit(RLIMIT_MEMLOCK, &limit) == 0 &&
                                              limit.rlim_cur == RLIM_INFINITY);
    if (unlimited) {
      const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
      ctx.steps.push_back({"mlockall", locked,
                           locked ? "MCL_CURRENT | MCL_FUTURE, before any allocation"
                                  : "mlockall: " + errno_text() + "; pages may fault in the loop"});
    } else {
      ctx.lock_before_loop = true;
    }
    // Keeps the CPU out of deep idle states while open (the PM QoS interface cyclictest uses).
    latency_fd = open("/dev/cpu_dma_latency", O_WRONLY);
    const std::int32_t zero = 0;
    const bool latency = latency_fd >= 0 && write(latency_fd, &zero, sizeof zero) == sizeof zero;
    ctx.steps.push_back(
        {"cpu_dma_latency", latency,
         latency ? "0 us while the run lasts" : "/dev/cpu_dma_latency: " + errno_text()});
  }
  if (o.rt || o.pin >= 0) {
    const int cpu = o.pin >= 0 ? o.pin : static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)) - 1;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    const bool pinned = sched_setaffinity(0, sizeof set, &set) == 0;
    if (!pinned && !o.rt) fail("--pin: cannot pin to that CPU");
    if (pinned) ctx.cpu = cpu;
    if (o.rt) {
      ctx.steps.push_back(
          {"pin", pinned,
           pinned ? "CPU " + std::to_string(cpu)
                  : "sched_setaffinity(CPU " + std::to_string(cpu) + "): " + errno_text()});
    }
  }
  if (o.rt) {
    prefault_stack();
    ctx.steps.push_back(
        {"prefault_stack", true,
         std::to_string(kStackPrefault / 1024) + " KiB of stack written before the loop"});
  }
  Run r;
  SceneDesc scene;
  const bool prefault = o.rt || o.prefault;
  if (o.empty) {
    r = empty_loop(o, ctx);
  } else {
    SceneLines lines;
    SceneError err;
    if (!load_scene(o.scene, scene, lines, err)) {
      std::cerr << err.to_string() << "\n";
      return 2;
    }
    if (scene.dim == 2) {
      HostWorld<2> world;
      if (!build_world<2>(scene, lines, world, err)) {
        std::cerr << err.to_string() << "\n";
        return 2;
      }
      r = dispatch<2>(o, ctx, scene, world, prefault);
    } else {
      HostWorld<3> world;
      if (!build_world<3>(scene, lines, world, err)) {
        std::cerr << err.to_string() << "\n";
        return 2;
      }
      r = dispatch<3>(o, ctx, scene, world, prefault);
    }
  }
  if (latency_fd >= 0) close(latency_fd);
  if (r.ns.empty()) fail("no iteration ran");
  const Distribution t = distribution(r.ns);
  const Distribution ins = distribution(r.instructions);
  const Distribution miss = distribution(r.cache_misses);
  const Attribution a = attribute(r, t.p999);
  std::sort(r.slowest.begin(), r.slowest.end(), [](const Slow& x, const Slow& y) {
    return x.ns > y.ns || (x.ns == y.ns && x.iteration < y.iteration);
  });
  auto delta = [](std::int64_t x0, std::int64_t x1) { return x0 < 0 || x1 < 0 ? -1 : x1 - x0; };
  const std::int64_t interrupts = delta(r.before.interrupts, r.after.interrupts);
  const std::int64_t timer = delta(r.before.timer, r.after.timer);
  const std::int64_t steal = delta(r.before.steal_ticks, r.after.steal_ticks);
  const long hz = sysconf(_SC_CLK_TCK);
  const double steal_ms =
      steal < 0 || hz <= 0 ? -1 : 1000.0 * static_cast<double>(steal) / static_cast<double>(hz);
  std::string load;
  {
    std::ifstream f("/proc/loadavg");
    std::string l1, l5, l15;
    if (f >> l1 >> l5 >> l15) load = l1 + " " + l5 + " " + l15;
  }
  const std::string cpu_name = ctx.cpu >= 0 ? "CPU " + std::to_string(ctx.cpu) : "all CPUs";
  const bool fifo = std::any_of(ctx.steps.begin(), ctx.steps.end(),
                                [](const RtStep& s) { return s.name == "sched_fifo" && s.ok; });
  if (o.markdown) {
    std::string name = o.empty ? std::string("empty loop") : o.scene;
    const std::size_t slash = name.find_last_of('/');
    if (slash != std::string::npos) name = name.substr(slash + 1);
    if (o.empty && o.work > 0) name += " (work " + std::to_string(o.work) + ")";
    std::printf("| %s | %s | %s | %s | %zu | %.0f | %.0f | %.0f | %.0f | %.2f | %.1f |",
                name.c_str(), o.empty ? "-" : o.planner.c_str(),
                o.empty ? "-" : (o.bounded ? "bounded" : "paper"),
                o.rt ? (fifo ? "yes" : "yes, no FIFO") : "no", r.ns.size(), t.median, t.p99, t.p999,
                t.max, ratio_of(t.p999, t.median), ratio_of(t.max, t.median));
    if (!r.instructions.empty()) {
      std::printf(" %.0f | %.0f | %.1f |", ins.median, ins.max, ratio_of(ins.max, ins.median));
    } else {
      std::printf(" n/a | n/a | n/a |");
    }
    if (a.counted) {
      std::printf(" %llu | %llu | %zu / %zu / %zu |\n",
                  static_cast<unsigned long long>(a.minflt + a.majflt),
                  static_cast<unsigned long long>(a.nivcsw), a.tail_fault, a.tail_invol,
                  a.tail_neither);
    } else {
      std::printf(" n/a | n/a | n/a |\n");
    }
  } else if (o.json) {
    // Every percentile is one of the samples (nearest rank), so a whole number of ns or counts.
    auto whole = [](double v) { return static_cast<std::int64_t>(v); };
    Json j;
    j["scene"] = o.empty ? std::string("empty-loop") : o.scene;
    j["planner"] = o.empty ? std::string("none") : o.planner;
    j["bounded"] = o.bounded;
    j["seed"] = std::uint64_t(o.seed);
    if (o.empty) j["work"] = std::int64_t(o.work);
    j["iterations"] = std::int64_t(r.ns.size());
    j["nodes"] = std::int64_t(r.nodes);
    j["min_ns"] = whole(t.min);
    j["median_ns"] = whole(t.median);
    j["p99_ns"] = whole(t.p99);
    j["p999_ns"] = whole(t.p999);
    j["max_ns"] = whole(t.max);
    j["max_over_median"] = ratio_of(t.max, t.median);
    j["p999_over_median"] = ratio_of(t.p999, t.median);
    auto perf = [&](const char* key, const std::vector<std::int64_t>& v, const Distribution& d,
                    const std::string& state) {
      if (!v.empty()) {
        j[key] = {{"min", whole(d.min)}, {"median", whole(d.median)},
                  {"p99", whole(d.p99)}, {"p999", whole(d.p999)},
                  {"max", whole(d.max)}, {"max_over_median", ratio_of(d.max, d.median)}};
      } else {
        j[key] = nullptr;
      }
      j[std::string(key) + "_perf_event_open"] = state;
    };
    perf("instructions", r.instructions, ins, r.perf_instructions);
    perf("cache_misses", r.cache_misses, miss, r.perf_cache_misses);
    j["rt"] = o.rt;
    Json& steps = j["rt_steps"] = Json::array();
    for (const RtStep& s : ctx.steps) {
      steps.push_back({{"step", s.name}, {"ok", s.ok}, {"detail", s.detail}});
    }
    if (!o.empty) {
      j["storage_bytes"] = std::uint64_t(r.storage_bytes);
      j["prefault_storage"] = r.prefault;
      j["init_ms"] = r.init_ms;
      j["init_minor_faults"] = std::int64_t(r.init_usage.minflt);
    }
    if (a.counted) {
      Json& u = j["usage"];
      u["minor_faults"] = a.minflt;
      u["major_faults"] = a.majflt;
      u["involuntary_switches"] = a.nivcsw;
      u["voluntary_switches"] = a.nvcsw;
      u["iterations_with_fault"] = std::uint64_t(a.with_fault);
      u["iterations_with_involuntary_switch"] = std::uint64_t(a.with_invol);
      u["iterations_with_voluntary_switch"] = std::uint64_t(a.with_vol);
      u["at_or_above_p999"] = {{"iterations", std::uint64_t(a.tail)},
                               {"with_fault", std::uint64_t(a.tail_fault)},
                               {"with_involuntary_switch", std::uint64_t(a.tail_invol)},
                               {"with_voluntary_switch", std::uint64_t(a.tail_vol)},
                               {"with_neither", std::uint64_t(a.tail_neither)}};
      u["without_fault_or_switch"] = {
          {"iterations", std::uint64_t(a.clean)},
          {"median_ns", whole(a.clean_ns.median)},
          {"p999_ns", whole(a.clean_ns.p999)},
          {"max_ns", whole(a.clean_ns.max)},
          {"p999_over_median", ratio_of(a.clean_ns.p999, a.clean_ns.median)},
          {"max_over_median", ratio_of(a.clean_ns.max, a.clean_ns.median)}};
    } else {
      j["usage"] = nullptr;
    }
    j["machine"] = {{"cpu", std::int64_t(ctx.cpu)},
                    {"interrupts", interrupts},
                    {"timer_interrupts", timer},
                    {"steal_ms", steal_ms},
                    {"loadavg", load}};
    Json& slowest = j["slowest"] = Json::array();
    for (const Slow& s : r.slowest) {
      Json& e = slowest.emplace_back();
      e["iteration"] = std::uint64_t(s.iteration + 1);
      e["ns"] = s.ns;
      if (a.counted) {
        e["minor_faults"] = std::uint64_t(r.minflt[s.iteration]);
        e["major_faults"] = std::uint64_t(r.majflt[s.iteration]);
        e["involuntary_switches"] = std::uint64_t(r.nivcsw[s.iteration]);
        e["voluntary_switches"] = std::uint64_t(r.nvcsw[s.iteration]);
      }
      if (!r.instructions.empty()) e["instructions"] = r.instructions[s.iteration];
      if (!o.empty) e["counters"] = nonzero_counters(s.c);
    }
    j["cost"] = r.cost;
    Json& worst = j["counter_max"] = Json::object();
#define IBRRT_JSON(f) worst[#f] = std::uint64_t(r.worst.f);
    IBRRT_COUNTERS(IBRRT_JSON)
#undef IBRRT_JSON
    if (!o.empty) {
      Json& bound = j["counter_bound"] = Json::object();
#define IBRRT_JSON(f) bound[#f] = std::uint64_t(r.bound.f);
      IBRRT_COUNTERS(IBRRT_JSON)
#undef IBRRT_JSON
    }
    std::cout << json_line(j) << "\n";
  } else {
    std::printf("%s%s%s%s, %zu iterations, %d nodes\n",
                o.empty ? (o.work > 0 ? ("empty loop, work " + std::to_string(o.work)).c_str()
                                      : "empty loop")
                        : o.scene.c_str(),
                o.empty ? "" : " ", o.empty ? "" : o.planner.c_str(), o.bounded ? " (bounded)" : "",
                r.ns.size(), r.nodes);
    for (const RtStep& s : ctx.steps) {
      std::printf("rt: %-16s %s (%s)\n", s.name.c_str(), s.ok ? "ok" : "FAILED", s.detail.c_str());
    }
    if (!o.empty) {
      std::printf("init: %.2f ms, %ld minor faults, storage %llu bytes%s\n", r.init_ms,
                  r.init_usage.minflt, static_cast<unsigned long long>(r.storage_bytes),
                  r.prefault ? " (prefaulted by init)" : "");
    }
    std::printf(
        "time ns: min %.0f  median %.0f  p99 %.0f  p99.9 %.0f  max %.0f  max/median %.1f  "
        "p99.9/median %.2f\n",
        t.min, t.median, t.p99, t.p999, t.max, ratio_of(t.max, t.median),
        ratio_of(t.p999, t.median));
    if (!r.instructions.empty()) {
      std::printf(
          "instructions: min %.0f  median %.0f  p99 %.0f  p99.9 %.0f  max %.0f  max/median %.1f\n",
          ins.min, ins.median, ins.p99, ins.p999, ins.max, ratio_of(ins.max, ins.median));
    } else {
      std::printf("instructions: not counted (perf_event_open: %s)\n", r.perf_instructions.c_str());
    }
    if (!r.cache_misses.empty()) {
      std::printf("cache misses: median %.0f  p99.9 %.0f  max %.0f\n", miss.median, miss.p999,
                  miss.max);
    } else {
      std::printf("cache misses: not counted (perf_event_open: %s)\n", r.perf_cache_misses.c_str());
    }
    if (a.counted) {
      std::printf(
          "in the loop: %llu minor + %llu major page faults (in %zu iterations), %llu "
          "involuntary switches (%zu iterations), %llu voluntary\n",
          static_cast<unsigned long long>(a.minflt), static_cast<unsigned long long>(a.majflt),
          a.with_fault, static_cast<unsigned long long>(a.nivcsw), a.with_invol,
          static_cast<unsigned long long>(a.nvcsw));
      std::printf(
          "at or above p99.9: %zu iterations: %zu with a page fault, %zu with an involuntary "
          "switch, %zu with a voluntary one, %zu with none of these\n",
          a.tail, a.tail_fault, a.tail_invol, a.tail_vol, a.tail_neither);
      std::printf(
          "without a fault or switch (%zu iterations): median %.0f  p99.9 %.0f  max %.0f  "
          "p99.9/median %.2f  max/median %.1f\n",
          a.clean, a.clean_ns.median, a.clean_ns.p999, a.clean_ns.max,
          ratio_of(a.clean_ns.p999, a.clean_ns.median),
          ratio_of(a.clean_ns.max, a.clean_ns.median));
    }
    std::printf("%s during the loop: %lld interrupts (%lld local timer), steal %.0f ms; load %s\n",
                cpu_name.c_str(), static_cast<long long>(interrupts), static_cast<long long>(timer),
                steal_ms, load.c_str());
    if (!r.slowest.empty()) {
      std::printf("slowest iterations: iteration ns minor major invol vol [counters]\n");
      for (const Slow& s : r.slowest) {
        if (a.counted) {
          std::printf("  %zu %lld %u %u %u %u %s\n", s.iteration + 1, static_cast<long long>(s.ns),
                      r.minflt[s.iteration], r.majflt[s.iteration], r.nivcsw[s.iteration],
                      r.nvcsw[s.iteration], o.empty ? "" : nonzero_counters(s.c).c_str());
        } else {
          std::printf("  %zu %lld - - - - %s\n", s.iteration + 1, static_cast<long long>(s.ns),
                      o.empty ? "" : nonzero_counters(s.c).c_str());
        }
      }
    }
    if (!o.empty) {
      std::printf("counter      max per iteration / bound\n");
#define IBRRT_PRINT(f)                              \
  std::printf("  %-20s %10u / %s\n", #f, r.worst.f, \
              r.bound.f == ~std::uint32_t{0} ? "unbounded" : std::to_string(r.bound.f).c_str());
      IBRRT_COUNTERS(IBRRT_PRINT)
#undef IBRRT_PRINT
    }
  }
  if (!o.csv.empty()) {
    std::ofstream f(o.csv);
    if (!f) fail("cannot write " + o.csv);
    f << "iteration,ns,instructions,cache_misses,minor_faults,major_faults,involuntary_switches,"
         "voluntary_switches";
#define IBRRT_HEAD(f_) f << "," #f_;
    IBRRT_COUNTERS(IBRRT_HEAD)
#undef IBRRT_HEAD
    f << "\n";
    for (std::size_t i = 0; i < r.ns.size(); ++i) {
      f << i + 1 << "," << r.ns[i] << "," << (i < r.instructions.size() ? r.instructions[i] : -1)
        << "," << (i < r.cache_misses.size() ? r.cache_misses[i] : -1);
      if (a.counted) {
        f << "," << r.minflt[i] << "," << r.majflt[i] << "," << r.nivcsw[i] << "," << r.nvcsw[i];
      } else {
        f << ",-1,-1,-1,-1";
      }
      if (i < r.all.size()) {
#define IBRRT_ROW(f_) f << "," << r.all[i].f_;
        IBRRT_COUNTERS(IBRRT_ROW)
#undef IBRRT_ROW
      }
      f << "\n";
    }
  }
  if (!o.svg.empty()) {
    std::ofstream f(o.svg);
    if (!f) fail("cannot write " + o.svg);
    f << histogram_svg(
        r.ns, o.empty ? "empty loop" : o.scene + " " + o.planner + (o.bounded ? " (bounded)" : ""));
  }
  return 0;
}

}  // namespace ibrrt::host
