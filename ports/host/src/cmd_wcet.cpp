// `ibrrt wcet SCENE [options]`: times every iteration of one planning run and reports the
// distribution (min, median, p99, p99.9, max, max/median) with each work counter's
// per-iteration maximum. Wall-clock maxima on a shared machine include preemption, so where the
// kernel allows it the executed instructions of each iteration are read too (perf_event_open),
// and `--empty` measures the same clock on an empty loop: the machine's noise floor.
#include <linux/perf_event.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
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

#include "commands.hpp"
#include "ibrrt/ibrrt.hpp"
#include "json.hpp"
#include "world_builder.hpp"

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
  bool path_opt = false;              // --path-opt on|off (Params::path_opt)
  std::int32_t path_opt_checks = 0;   // --path-opt-checks N (0: the Params default)
  bool json = false;
  bool empty = false;
  bool markdown = false;
  int pin = -1;
  std::string csv, svg;
};

constexpr const char* kUsage =
    "usage: ibrrt wcet SCENE [--planner P] [--iterations N] [--nodes N] [--seed N] [--bounded]\n"
    "                  [--pin CPU] [--csv FILE] [--svg FILE] [--json | --markdown] [--empty]\n"
    "                  [--path-opt on|off] [--path-opt-checks N]\n"
    "Times every iteration of one run (steady clock; instructions too where perf events are\n"
    "allowed) and prints min, median, p99, p99.9, max and max/median, and each work counter's\n"
    "per-iteration maximum. --bounded runs the bounded variant (ibrrt::bounded_params), --pin\n"
    "pins the process to a core, --empty times an empty loop instead (the noise floor),\n"
    "--csv writes one row per iteration, --svg a histogram of iteration times, --markdown one\n"
    "table row (scene, planner, mode, iterations, time and instruction quantiles; header with\n"
    "--markdown --help-header).\n";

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
    } else if (a == "--csv") {
      o.csv = value();
    } else if (a == "--svg") {
      o.svg = value();
    } else if (a == "--bounded") {
      o.bounded = true;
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
      std::cout
          << "| scene | planner | mode | iterations | median ns | p99 ns | p99.9 ns | max ns | "
             "p99.9/median | max/median | median instr. | max instr. | max/median instr. |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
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
  if (o.planner != "rrt-star" && o.planner != "b-rrt-star" && o.planner != "ib-rrt-star" &&
      o.planner != "birrt") {
    fail("unknown planner: " + o.planner);
  }
  return o;
}

// Executed instructions of this thread, where the kernel allows perf events; -1 otherwise.
class InstructionCounter {
 public:
  InstructionCounter() {
    perf_event_attr attr;
    std::memset(&attr, 0, sizeof attr);
    attr.type = PERF_TYPE_HARDWARE;
    attr.size = sizeof attr;
    attr.config = PERF_COUNT_HW_INSTRUCTIONS;
    attr.exclude_kernel = 1;
    attr.exclude_hv = 1;
    fd_ = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
    if (fd_ >= 0) ioctl(fd_, PERF_EVENT_IOC_ENABLE, 0);
  }
  ~InstructionCounter() {
    if (fd_ >= 0) close(fd_);
  }
  bool available() const { return fd_ >= 0; }
  std::int64_t read_now() const {
    if (fd_ < 0) return -1;
    std::int64_t v = 0;
    if (::read(fd_, &v, sizeof v) != static_cast<ssize_t>(sizeof v)) return -1;
    return v;
  }

 private:
  int fd_ = -1;
};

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

#define IBRRT_COUNTERS(X)                                                                      \
  X(samples)                                                                                   \
  X(state_checks)                                                                              \
  X(motion_checks) X(narrowphase) X(hash_cells) X(hash_nodes) X(near_entries) X(inserted)      \
      X(rewired) X(propagation_steps) X(child_list_steps) X(connections) X(hash_rebuild_nodes) \
          X(rewires_deferred) X(path_opt_checks) X(path_opt_vertices) X(path_opt_walk)

struct Run {
  std::vector<std::int64_t> ns, instructions;
  IterationCounters worst{}, bound{};
  std::vector<IterationCounters> all;  // only with --csv
  double cost = -1;
  std::int32_t nodes = 0;
};

template <int Dim, template <int> class P>
Run run(const WcetOptions& o, const SceneDesc& scene, const World<Dim>& world) {
  Params params;
  if (o.bounded) params = bounded_params(params);
  params.seed = o.seed;
  params.path_opt = o.path_opt;
  if (o.path_opt_checks > 0) params.path_opt_checks = params.path_opt_vertices = o.path_opt_checks;
  params.max_nodes =
      o.nodes > 0
          ? o.nodes
          : static_cast<std::int32_t>(std::min<std::int64_t>(o.iterations + 2, kMaxNodesLimit));
  if (validate(params) != Status::ok) fail("--nodes out of range");
  AlignedBuffer storage(P<Dim>::bytes_required(params));
  P<Dim> planner;
  const Status s = planner.init(params, world, to_vec<Dim>(scene.start), to_vec<Dim>(scene.goal),
                                storage.data(), storage.size());
  if (s != Status::ok) fail(std::string("init: ") + to_string(s));
  Run r;
  r.bound = work_bound<Dim>(P<Dim>::kKind, params, world);
  r.ns.reserve(static_cast<std::size_t>(o.iterations));
  InstructionCounter counter;
  if (counter.available()) r.instructions.reserve(static_cast<std::size_t>(o.iterations));
  for (std::int64_t i = 0; i < o.iterations; ++i) {
    const std::int64_t i0 = counter.read_now();
    const auto t0 = Clock::now();
    const Status st = planner.step();
    const auto t1 = Clock::now();
    const std::int64_t i1 = counter.read_now();
    if (st != Status::ok) break;
    r.ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
    if (counter.available()) r.instructions.push_back(i1 - i0);
    const IterationCounters& c = planner.last_iteration();
#define IBRRT_MAX(f) r.worst.f = std::max(r.worst.f, c.f);
    IBRRT_COUNTERS(IBRRT_MAX)
#undef IBRRT_MAX
    if (!o.csv.empty()) r.all.push_back(c);
  }
  r.cost = planner.has_solution() ? static_cast<double>(planner.best_cost()) : -1;
  r.nodes = planner.node_count();
  return r;
}

template <int Dim>
Run dispatch(const WcetOptions& o, const SceneDesc& scene, const World<Dim>& world) {
  if (o.planner == "rrt-star") return run<Dim, RrtStar>(o, scene, world);
  if (o.planner == "b-rrt-star") return run<Dim, BRrtStar>(o, scene, world);
  if (o.planner == "birrt") return run<Dim, BiRrt>(o, scene, world);
  return run<Dim, IbRrtStar>(o, scene, world);
}

Run empty_loop(const WcetOptions& o) {
  Run r;
  r.ns.reserve(static_cast<std::size_t>(o.iterations));
  volatile std::uint64_t sink = 0;
  // The same reads around the body as a planner iteration gets, so the floor includes them.
  InstructionCounter counter;
  if (counter.available()) r.instructions.reserve(static_cast<std::size_t>(o.iterations));
  for (std::int64_t i = 0; i < o.iterations; ++i) {
    const std::int64_t i0 = counter.read_now();
    const auto t0 = Clock::now();
    sink = sink + 1;
    const auto t1 = Clock::now();
    const std::int64_t i1 = counter.read_now();
    r.ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
    if (counter.available()) r.instructions.push_back(i1 - i0);
  }
  return r;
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
  if (o.pin >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.pin, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) fail("--pin: cannot pin to that CPU");
  }
  Run r;
  SceneDesc scene;
  int dim = 0;
  if (o.empty) {
    r = empty_loop(o);
  } else {
    SceneLines lines;
    SceneError err;
    if (!load_scene(o.scene, scene, lines, err)) {
      std::cerr << err.to_string() << "\n";
      return 2;
    }
    dim = scene.dim;
    if (dim == 2) {
      HostWorld<2> world;
      if (!build_world<2>(scene, lines, world, err)) {
        std::cerr << err.to_string() << "\n";
        return 2;
      }
      r = dispatch<2>(o, scene, world);
    } else {
      HostWorld<3> world;
      if (!build_world<3>(scene, lines, world, err)) {
        std::cerr << err.to_string() << "\n";
        return 2;
      }
      r = dispatch<3>(o, scene, world);
    }
  }
  if (r.ns.empty()) fail("no iteration ran");
  const Distribution t = distribution(r.ns);
  const Distribution ins = distribution(r.instructions);
  const double ratio = t.median > 0 ? t.max / t.median : 0;
  if (o.markdown) {
    std::string name = o.empty ? std::string("empty loop") : o.scene;
    const std::size_t slash = name.find_last_of('/');
    if (slash != std::string::npos) name = name.substr(slash + 1);
    std::printf("| %s | %s | %s | %zu | %.0f | %.0f | %.0f | %.0f | %.2f | %.1f |", name.c_str(),
                o.empty ? "-" : o.planner.c_str(),
                o.empty ? "-" : (o.bounded ? "bounded" : "paper"), r.ns.size(), t.median, t.p99,
                t.p999, t.max, t.median > 0 ? t.p999 / t.median : 0, ratio);
    if (!r.instructions.empty()) {
      std::printf(" %.0f | %.0f | %.1f |\n", ins.median, ins.max,
                  ins.median > 0 ? ins.max / ins.median : 0);
    } else {
      std::printf(" n/a | n/a | n/a |\n");
    }
  } else if (o.json) {
    JsonWriter w;
    w.begin_object();
    w.key("scene").value(o.empty ? std::string("empty-loop") : o.scene);
    w.key("planner").value(o.empty ? std::string("none") : o.planner);
    w.key("bounded").value(o.bounded).key("seed").value(std::uint64_t(o.seed));
    w.key("iterations").value(std::int64_t(r.ns.size())).key("nodes").value(std::int64_t(r.nodes));
    w.key("min_ns").value(t.min).key("median_ns").value(t.median).key("p99_ns").value(t.p99);
    w.key("p999_ns").value(t.p999).key("max_ns").value(t.max).key("max_over_median").value(ratio);
    w.key("p999_over_median").value(t.median > 0 ? t.p999 / t.median : 0);
    if (!r.instructions.empty()) {
      w.key("instructions").begin_object();
      w.key("min").value(ins.min).key("median").value(ins.median).key("p99").value(ins.p99);
      w.key("p999").value(ins.p999).key("max").value(ins.max);
      w.key("max_over_median").value(ins.median > 0 ? ins.max / ins.median : 0);
      w.end_object();
    } else {
      w.key("instructions").null();
    }
    w.key("cost").value(r.cost);
    w.key("counter_max").begin_object();
#define IBRRT_JSON(f) w.key(#f).value(std::uint64_t(r.worst.f));
    IBRRT_COUNTERS(IBRRT_JSON)
#undef IBRRT_JSON
    w.end_object();
    if (!o.empty) {
      w.key("counter_bound").begin_object();
#define IBRRT_JSON(f) w.key(#f).value(std::uint64_t(r.bound.f));
      IBRRT_COUNTERS(IBRRT_JSON)
#undef IBRRT_JSON
      w.end_object();
    }
    w.end_object();
    std::cout << w.str() << "\n";
  } else {
    std::printf("%s %s%s, %zu iterations, %d nodes\n", o.empty ? "empty loop" : o.scene.c_str(),
                o.empty ? "" : o.planner.c_str(), o.bounded ? " (bounded)" : "", r.ns.size(),
                r.nodes);
    std::printf(
        "time ns: min %.0f  median %.0f  p99 %.0f  p99.9 %.0f  max %.0f  max/median %.1f  "
        "p99.9/median %.2f\n",
        t.min, t.median, t.p99, t.p999, t.max, ratio, t.median > 0 ? t.p999 / t.median : 0);
    if (!r.instructions.empty()) {
      std::printf(
          "instructions: min %.0f  median %.0f  p99 %.0f  p99.9 %.0f  max %.0f  max/median %.1f\n",
          ins.min, ins.median, ins.p99, ins.p999, ins.max,
          ins.median > 0 ? ins.max / ins.median : 0);
    } else {
      std::printf("instructions: not available (perf events not permitted here)\n");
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
    f << "iteration,ns,instructions";
#define IBRRT_HEAD(f_) f << "," #f_;
    IBRRT_COUNTERS(IBRRT_HEAD)
#undef IBRRT_HEAD
    f << "\n";
    for (std::size_t i = 0; i < r.ns.size(); ++i) {
      f << i + 1 << "," << r.ns[i] << "," << (i < r.instructions.size() ? r.instructions[i] : -1);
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
