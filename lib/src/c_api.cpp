// ibrrt — the C API (ibrrt/ibrrt.h) over the C++ library: handles are objects made in the
// caller's buffer, each with a tag that says what it is, in front of the C++ World or planner.
// No heap, no exceptions, no global state: everything a call needs is in its handle's buffer.
#include "ibrrt/ibrrt.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>

#include "ibrrt/ibrrt.hpp"

namespace {

using ibrrt::BiRrt;
using ibrrt::BRrtStar;
using ibrrt::IbRrtStar;
using ibrrt::IterationCounters;
using ibrrt::Mat;
using ibrrt::Params;
using ibrrt::RrtStar;
using ibrrt::Scalar;
using ibrrt::Status;
using ibrrt::Vec;
using ibrrt::World;

// ---- statuses -------------------------------------------------------------------------------

constexpr ibrrt_status to_c(Status s) { return static_cast<ibrrt_status>(static_cast<int>(s)); }

#define IBRRT_SAME_STATUS(c, cpp) static_assert(to_c(Status::cpp) == c, #c " mirrors " #cpp)
IBRRT_SAME_STATUS(IBRRT_OK, ok);
IBRRT_SAME_STATUS(IBRRT_SOLVED, solved);
IBRRT_SAME_STATUS(IBRRT_NO_SOLUTION_YET, no_solution_yet);
IBRRT_SAME_STATUS(IBRRT_NODE_BUDGET_REACHED, node_budget_reached);
IBRRT_SAME_STATUS(IBRRT_INVALID_ARGUMENT, invalid_argument);
IBRRT_SAME_STATUS(IBRRT_INVALID_START, invalid_start);
IBRRT_SAME_STATUS(IBRRT_INVALID_GOAL, invalid_goal);
IBRRT_SAME_STATUS(IBRRT_STORAGE_TOO_SMALL, storage_too_small);
IBRRT_SAME_STATUS(IBRRT_STORAGE_MISALIGNED, storage_misaligned);
IBRRT_SAME_STATUS(IBRRT_CAPACITY_EXCEEDED, capacity_exceeded);
IBRRT_SAME_STATUS(IBRRT_BUFFER_TOO_SMALL, buffer_too_small);
IBRRT_SAME_STATUS(IBRRT_NOT_INITIALIZED, not_initialized);
IBRRT_SAME_STATUS(IBRRT_WORLD_NOT_FINALIZED, world_not_finalized);
IBRRT_SAME_STATUS(IBRRT_WORLD_CHANGED, world_changed);
#undef IBRRT_SAME_STATUS
// The C-only statuses follow the C++ ones: a new C++ status must be mirrored before them.
static_assert(static_cast<int>(Status::world_changed) + 1 == IBRRT_NULL_POINTER);
static_assert(IBRRT_STORAGE_ALIGNMENT == ibrrt::kStorageAlignment);
static_assert(static_cast<int>(ibrrt::PlannerKind::rrt_star) == IBRRT_PLANNER_RRT_STAR &&
              static_cast<int>(ibrrt::PlannerKind::b_rrt_star) == IBRRT_PLANNER_B_RRT_STAR &&
              static_cast<int>(ibrrt::PlannerKind::ib_rrt_star) == IBRRT_PLANNER_IB_RRT_STAR &&
              static_cast<int>(ibrrt::PlannerKind::birrt) == IBRRT_PLANNER_BIRRT);
// Every C enum is 32 bits wide (its *_MAX_ENUM), whatever value a C caller stores in it.
static_assert(sizeof(ibrrt_status) == 4 && sizeof(ibrrt_sampling) == 4 &&
              sizeof(ibrrt_budget_policy) == 4 && sizeof(ibrrt_robot_kind) == 4 &&
              sizeof(ibrrt_planner_kind) == 4);

// A C enum as the caller stored it: read through its bytes, since a C caller may store any
// int there, and in C++ a value outside the enumerators' range is not one to load as the enum.
template <class E>
std::int32_t raw(const E& e) {
  static_assert(sizeof(E) == sizeof(std::int32_t));
  std::int32_t v = 0;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

// ---- numbers --------------------------------------------------------------------------------

// double -> Scalar, rounding to nearest; beyond the Scalar's range an infinity (never the
// undefined out-of-range conversion), NaN stays NaN.
Scalar to_scalar(double d) {
  if constexpr (std::is_same_v<Scalar, double>) {
    return d;
  } else {
    constexpr auto kMax = static_cast<double>(std::numeric_limits<Scalar>::max());
    if (d > kMax) return ibrrt::kInfinity;
    if (d < -kMax) return -ibrrt::kInfinity;
    return static_cast<Scalar>(d);
  }
}

template <int Dim>
Vec<Dim> to_vec(const double* p) {
  Vec<Dim> v;
  for (int k = 0; k < Dim; ++k) v[k] = to_scalar(p[k]);
  return v;
}

template <int Dim>
void from_vec(const Vec<Dim>& v, double* out) {
  for (int k = 0; k < Dim; ++k) out[k] = static_cast<double>(v[k]);
}

// ---- parameters: one list of the fields, converted by overloads on their types ---------------

// clang-format off: one field per line (clang-format 14 reflows such lists differently on each run)
#define IBRRT_PARAM_FIELDS(X) \
  X(max_nodes)                \
  X(gamma)                    \
  X(max_neighbours)           \
  X(max_edge_length)          \
  X(extend_step)              \
  X(seed)                     \
  X(sample_attempts)          \
  X(sampling)                 \
  X(path_bias)                \
  X(path_bias_radius)         \
  X(prune)                    \
  X(prune_budget)             \
  X(budget_policy)            \
  X(recycle_candidates)       \
  X(max_near_cells)           \
  X(max_query_visits)         \
  X(max_nearest_cells)        \
  X(propagation_budget)       \
  X(max_unlink_steps)         \
  X(max_motion_checks)        \
  X(prefault_storage)         \
  X(extend_other_tree)        \
  X(path_opt)                 \
  X(path_opt_checks)          \
  X(path_opt_vertices)        \
  X(max_path_points)
// clang-format on

#define IBRRT_COUNT_FIELD(f) +1
constexpr int kParamFields = 0 IBRRT_PARAM_FIELDS(IBRRT_COUNT_FIELD);
constexpr int kCounterFields = 0 IBRRT_ITERATION_COUNTER_FIELDS(IBRRT_COUNT_FIELD);
#undef IBRRT_COUNT_FIELD

// A field added to Params or IterationCounters breaks these bindings (their counts are fixed)
// until the C structs and the lists above have it too.
[[maybe_unused]] void field_counts_match(const Params& p, const ibrrt_params& c,
                                         const IterationCounters& k, const ibrrt_counters& ck) {
  static_assert(kParamFields == 26 && kCounterFields == 22);
  [[maybe_unused]] const auto& [p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11, p12, p13, p14, p15,
                                p16, p17, p18, p19, p20, p21, p22, p23, p24, p25, p26] = p;
  [[maybe_unused]] const auto& [c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15,
                                c16, c17, c18, c19, c20, c21, c22, c23, c24, c25, c26] = c;
  [[maybe_unused]] const auto& [k1, k2, k3, k4, k5, k6, k7, k8, k9, k10, k11, k12, k13, k14, k15,
                                k16, k17, k18, k19, k20, k21, k22] = k;
  [[maybe_unused]] const auto& [d1, d2, d3, d4, d5, d6, d7, d8, d9, d10, d11, d12, d13, d14, d15,
                                d16, d17, d18, d19, d20, d21, d22] = ck;
}
static_assert(sizeof(ibrrt_counters) == sizeof(IterationCounters));

void put(std::int32_t& c, std::int32_t p) { c = p; }
void put(std::uint64_t& c, std::uint64_t p) { c = p; }
void put(bool& c, bool p) { c = p; }
void put(double& c, Scalar p) { c = static_cast<double>(p); }
void put(ibrrt_sampling& c, ibrrt::Sampling p) { c = static_cast<ibrrt_sampling>(p); }
void put(ibrrt_budget_policy& c, ibrrt::BudgetPolicy p) { c = static_cast<ibrrt_budget_policy>(p); }

// C -> C++; ok becomes false for an enum value the C++ enum does not have.
void take(std::int32_t c, std::int32_t& p, bool&) { p = c; }
void take(std::uint64_t c, std::uint64_t& p, bool&) { p = c; }
void take(bool c, bool& p, bool&) { p = c; }
void take(double c, Scalar& p, bool&) { p = to_scalar(c); }
void take(const ibrrt_sampling& c, ibrrt::Sampling& p, bool& ok) {
  const std::int32_t v = raw(c);
  if (v == IBRRT_SAMPLING_UNIFORM || v == IBRRT_SAMPLING_INFORMED) {
    p = static_cast<ibrrt::Sampling>(v);
  } else {
    ok = false;
  }
}
void take(const ibrrt_budget_policy& c, ibrrt::BudgetPolicy& p, bool& ok) {
  const std::int32_t v = raw(c);
  if (v == IBRRT_BUDGET_STOP || v == IBRRT_BUDGET_RECYCLE) {
    p = static_cast<ibrrt::BudgetPolicy>(v);
  } else {
    ok = false;
  }
}

ibrrt_params to_c(const Params& p) {
  ibrrt_params c{};
#define IBRRT_PUT(f) put(c.f, p.f);
  IBRRT_PARAM_FIELDS(IBRRT_PUT)
#undef IBRRT_PUT
  return c;
}

// false when an enum field has no C++ value (the params are then invalid).
bool to_cpp(const ibrrt_params& c, Params* p) {
  bool ok = true;
#define IBRRT_TAKE(f) take(c.f, p->f, ok);
  IBRRT_PARAM_FIELDS(IBRRT_TAKE)
#undef IBRRT_TAKE
  return ok;
}

// Applies a C++ Params transformation to C params: the fields it changes take its values, the
// others keep the caller's doubles exactly (no round trip through a float Scalar).
template <class F>
ibrrt_params apply(ibrrt_params c, F&& f) {
  Params before;
  (void)to_cpp(c, &before);  // an invalid enum keeps its default here and the caller's value below
  const Params after = f(before);
#define IBRRT_MERGE(f) \
  if (!(after.f == before.f)) put(c.f, after.f);
  IBRRT_PARAM_FIELDS(IBRRT_MERGE)
#undef IBRRT_MERGE
  return c;
}

// Valid C params as C++ ones: ok or invalid_argument.
ibrrt_status convert_params(const ibrrt_params* c, Params* p) {
  if (c == nullptr) return IBRRT_NULL_POINTER;
  if (!to_cpp(*c, p)) return IBRRT_INVALID_ARGUMENT;
  return to_c(ibrrt::validate(*p));
}

ibrrt_counters to_c(const IterationCounters& k) {
  ibrrt_counters c{};
#define IBRRT_COPY(f) c.f = k.f;
  IBRRT_ITERATION_COUNTER_FIELDS(IBRRT_COPY)
#undef IBRRT_COPY
  return c;
}

// ---- sizes ----------------------------------------------------------------------------------

constexpr std::uint64_t round_up(std::uint64_t n, std::uint64_t a) { return (n + a - 1) / a * a; }
constexpr std::uint64_t kAlign = ibrrt::kStorageAlignment;

// The handle object sits at the first address of the buffer aligned for it; a buffer aligned to
// kAlign needs this many bytes of slack in front when the object wants more.
template <class T>
constexpr std::uint64_t slack() {
  return alignof(T) > kAlign ? alignof(T) - kAlign : 0;
}

template <class T>
T* place(void* buffer) {
  const auto addr = reinterpret_cast<std::uintptr_t>(buffer);
  const auto a = static_cast<std::uintptr_t>(alignof(T));
  return reinterpret_cast<T*>((addr + a - 1) / a * a);
}

// Bytes from buffer to the first byte after the handle object, rounded to kAlign.
template <class T>
std::uint64_t header_bytes(const void* buffer, const T* object) {
  const auto off =
      reinterpret_cast<std::uintptr_t>(object) - reinterpret_cast<std::uintptr_t>(buffer);
  return round_up(static_cast<std::uint64_t>(off) + sizeof(T), kAlign);
}

constexpr std::size_t to_size(std::uint64_t n) {
  return n > std::numeric_limits<std::size_t>::max() ? 0 : static_cast<std::size_t>(n);
}

// ---- fingerprints ---------------------------------------------------------------------------

// A world's fingerprint folds in everything that made it (def, obstacles, finalize): a world
// rebuilt in the same buffer differs from the old one unless it is built the same way.
struct Fingerprint {
  std::uint64_t h = 0x6a09e667f3bcc909u;
  void add(std::uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15u + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9u;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebu;
    h ^= h >> 31;
  }
  void add_double(double d) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &d, sizeof bits);
    add(bits);
  }
  void add_points(const double* p, std::int64_t n) {
    for (std::int64_t i = 0; i < n; ++i) add_double(p[i]);
  }
};

constexpr std::uint32_t kWorldLive = 0x69627277u;    // "ibrw"
constexpr std::uint32_t kWorldDead = 0x69627264u;    // "ibrd"
constexpr std::uint32_t kPlannerLive = 0x69627270u;  // "ibrp"
constexpr std::uint32_t kPlannerDead = 0x69627278u;  // "ibrx"

template <class A, class B>
constexpr std::size_t max_of() {
  return sizeof(A) > sizeof(B) ? sizeof(A) : sizeof(B);
}

// A planner class the C API can also read the best path out of (as doubles, with no buffer of
// its own): it adds nothing to P but access to its protected state.
template <template <int> class P, int Dim>
class Held : public P<Dim> {
 public:
  static constexpr int kDim = Dim;

  ibrrt_status copy_path(double* out, std::int32_t capacity, std::int32_t* count) const {
    *count = 0;
    if (!this->initialized()) return IBRRT_NOT_INITIALIZED;
    if (!this->world_current()) return IBRRT_WORLD_CHANGED;
    if (!this->has_solution()) return IBRRT_NO_SOLUTION_YET;
    const std::int32_t n = this->best_path_size();
    *count = n;
    if (capacity < n) return IBRRT_BUFFER_TOO_SMALL;
    if (out == nullptr) return IBRRT_NULL_POINTER;
    if (this->path_active()) {
      for (std::int32_t i = 0; i < n; ++i) from_vec<Dim>(this->path_.point(i), out + Dim * i);
      return IBRRT_OK;
    }
    // The trees' path, as PlannerBase::tree_path writes it: the start tree's branch reversed,
    // then the goal tree's branch.
    const auto& pool = this->pool_;
    std::int32_t depth_a = 0;
    for (ibrrt::NodeIndex v = this->solution_a_; v != ibrrt::kNoNode; v = pool.parents[v]) {
      ++depth_a;
    }
    std::int32_t i = depth_a;
    for (ibrrt::NodeIndex v = this->solution_a_; v != ibrrt::kNoNode; v = pool.parents[v]) {
      from_vec<Dim>(pool.position(v), out + Dim * --i);
    }
    i = depth_a;
    for (ibrrt::NodeIndex v = this->solution_b_; v != ibrrt::kNoNode; v = pool.parents[v]) {
      from_vec<Dim>(pool.position(v), out + Dim * i++);
    }
    return IBRRT_OK;
  }
};

template <int Dim>
constexpr std::size_t kHeldBytes = max_of<Held<RrtStar, Dim>, Held<BRrtStar, Dim>>() >
                                           max_of<Held<IbRrtStar, Dim>, Held<BiRrt, Dim>>()
                                       ? max_of<Held<RrtStar, Dim>, Held<BRrtStar, Dim>>()
                                       : max_of<Held<IbRrtStar, Dim>, Held<BiRrt, Dim>>();

constexpr std::size_t kHeldAlign = alignof(Held<RrtStar, 2>) > alignof(Held<RrtStar, 3>)
                                       ? alignof(Held<RrtStar, 2>)
                                       : alignof(Held<RrtStar, 3>);

}  // namespace

// The handles' types: a tag, then the C++ object in raw bytes (made with placement new).
struct ibrrt_world {
  std::uint32_t magic;
  std::int32_t dim;
  std::uint64_t fingerprint;
  void* scratch;                  // max_vertices points, for polytopes given as doubles
  std::int32_t scratch_capacity;  // in points
  alignas(World<2>) alignas(World<3>) unsigned char object[max_of<World<2>, World<3>>()];

  template <int Dim>
  World<Dim>& get() {
    return *std::launder(reinterpret_cast<World<Dim>*>(object));
  }
  template <int Dim>
  const World<Dim>& get() const {
    return *std::launder(reinterpret_cast<const World<Dim>*>(object));
  }
};

struct ibrrt_planner {
  std::uint32_t magic;
  std::int32_t kind;
  std::int32_t dim;
  const ibrrt_world* world;
  std::uint64_t world_fingerprint;  // the world's at the last successful init
  void* storage;
  std::size_t storage_bytes;
  alignas(kHeldAlign) unsigned char object[kHeldBytes<2> > kHeldBytes<3> ? kHeldBytes<2>
                                                                         : kHeldBytes<3>];

  template <class H>
  H& get() {
    return *std::launder(reinterpret_cast<H*>(object));
  }
  template <class H>
  const H& get() const {
    return *std::launder(reinterpret_cast<const H*>(object));
  }
};

namespace {

template <class H>
ibrrt_status check_handle(const H* h, std::uint32_t live) {
  if (h == nullptr) return IBRRT_NULL_POINTER;
  if (reinterpret_cast<std::uintptr_t>(h) % alignof(H) != 0) return IBRRT_INVALID_HANDLE;
  if (h->magic != live) return IBRRT_INVALID_HANDLE;
  return IBRRT_OK;
}

bool valid_dim(std::int32_t dim) { return dim == 2 || dim == 3; }

// Calls f(world.get<Dim>(), std::integral_constant<int, Dim>) for the world's dimension.
template <class W, class F>
ibrrt_status with_world(W* world, F&& f) {
  if (world->dim == 2) return f(world->template get<2>(), std::integral_constant<int, 2>{});
  return f(world->template get<3>(), std::integral_constant<int, 3>{});
}

// Calls f(held planner) for the planner's kind and dimension.
template <class Pl, class F>
ibrrt_status with_planner(Pl* p, F&& f) {
  const bool two = p->dim == 2;
  switch (p->kind) {
    case IBRRT_PLANNER_RRT_STAR:
      return two ? f(p->template get<Held<RrtStar, 2>>()) : f(p->template get<Held<RrtStar, 3>>());
    case IBRRT_PLANNER_B_RRT_STAR:
      return two ? f(p->template get<Held<BRrtStar, 2>>())
                 : f(p->template get<Held<BRrtStar, 3>>());
    case IBRRT_PLANNER_IB_RRT_STAR:
      return two ? f(p->template get<Held<IbRrtStar, 2>>())
                 : f(p->template get<Held<IbRrtStar, 3>>());
    default:
      return two ? f(p->template get<Held<BiRrt, 2>>()) : f(p->template get<Held<BiRrt, 3>>());
  }
}

// The planner's world is the one it was initialised on: alive, and built the same way.
bool world_same(const ibrrt_planner* p) {
  return check_handle(p->world, kWorldLive) == IBRRT_OK && p->world->dim == p->dim &&
         p->world->fingerprint == p->world_fingerprint;
}

// A handle check, then the planner's own state: ok, not_initialized or world_changed.
ibrrt_status check_ready(const ibrrt_planner* p) {
  if (const ibrrt_status s = check_handle(p, kPlannerLive); s != IBRRT_OK) return s;
  const bool initialized = with_planner(p, [](const auto& h) {
                             return h.initialized() ? IBRRT_OK : IBRRT_NOT_INITIALIZED;
                           }) == IBRRT_OK;
  if (!initialized) return IBRRT_NOT_INITIALIZED;
  if (!world_same(p)) return IBRRT_WORLD_CHANGED;
  return IBRRT_OK;
}

template <int Dim>
std::uint64_t world_bytes(std::int32_t max_obstacles, std::int32_t max_vertices) {
  const std::uint64_t cpp = World<Dim>::bytes_required(max_obstacles, max_vertices);
  if (cpp == 0 && (max_obstacles > 0 || max_vertices > 0)) return 0;
  return round_up(slack<ibrrt_world>() + sizeof(ibrrt_world), kAlign) + round_up(cpp, kAlign) +
         round_up(static_cast<std::uint64_t>(max_vertices) * sizeof(Vec<Dim>), kAlign);
}

template <class H>
std::uint64_t planner_bytes(const Params& params) {
  const std::uint64_t cpp = H::bytes_required(params);
  if (cpp == 0) return 0;
  return round_up(slack<ibrrt_planner>() + sizeof(ibrrt_planner), kAlign) + cpp;
}

std::uint64_t planner_bytes(std::int32_t kind, std::int32_t dim, const Params& params) {
  const bool two = dim == 2;
  switch (kind) {
    case IBRRT_PLANNER_RRT_STAR:
      return two ? planner_bytes<Held<RrtStar, 2>>(params)
                 : planner_bytes<Held<RrtStar, 3>>(params);
    case IBRRT_PLANNER_B_RRT_STAR:
      return two ? planner_bytes<Held<BRrtStar, 2>>(params)
                 : planner_bytes<Held<BRrtStar, 3>>(params);
    case IBRRT_PLANNER_IB_RRT_STAR:
      return two ? planner_bytes<Held<IbRrtStar, 2>>(params)
                 : planner_bytes<Held<IbRrtStar, 3>>(params);
    case IBRRT_PLANNER_BIRRT:
      return two ? planner_bytes<Held<BiRrt, 2>>(params) : planner_bytes<Held<BiRrt, 3>>(params);
    default:
      return 0;
  }
}

bool valid_kind(std::int32_t kind) {
  return kind >= IBRRT_PLANNER_RRT_STAR && kind <= IBRRT_PLANNER_BIRRT;
}

template <int Dim>
ibrrt_status init_world(ibrrt_world* w, void* buffer, const ibrrt_world_def& def) {
  Fingerprint fp;
  fp.add(static_cast<std::uint64_t>(Dim));
  fp.add(static_cast<std::uint64_t>(def.max_obstacles));
  fp.add(static_cast<std::uint64_t>(def.max_vertices));
  fp.add_points(def.lo, Dim);
  fp.add_points(def.hi, Dim);
  const std::int32_t robot_kind = raw(def.robot.kind);
  fp.add(static_cast<std::uint64_t>(robot_kind));
  fp.add_double(def.robot.radius);
  fp.add_points(def.robot.size, Dim);

  ibrrt::Robot<Dim> robot;
  switch (robot_kind) {
    case IBRRT_ROBOT_POINT:
      robot = ibrrt::Robot<Dim>::point();
      break;
    case IBRRT_ROBOT_SPHERE:
      robot = ibrrt::Robot<Dim>::sphere(to_scalar(def.robot.radius));
      break;
    case IBRRT_ROBOT_BOX:
      robot = ibrrt::Robot<Dim>::box(to_vec<Dim>(def.robot.size));
      break;
    default:
      return IBRRT_INVALID_ARGUMENT;
  }
  const ibrrt::Aabb<Dim> bounds{to_vec<Dim>(def.lo), to_vec<Dim>(def.hi)};

  auto* base = static_cast<unsigned char*>(buffer);
  const std::uint64_t head = header_bytes(buffer, w);
  const std::uint64_t cpp =
      round_up(World<Dim>::bytes_required(def.max_obstacles, def.max_vertices), kAlign);
  w->dim = Dim;
  w->fingerprint = fp.h;
  w->scratch = base + head + cpp;
  w->scratch_capacity = def.max_vertices;
  auto* world = new (w->object) World<Dim>();
  const Status s = world->init(bounds, robot, base + head, static_cast<std::size_t>(cpp),
                               def.max_obstacles, def.max_vertices);
  if (s != Status::ok) {
    world->~World<Dim>();
    return to_c(s);
  }
  w->magic = kWorldLive;
  return IBRRT_OK;
}

}  // namespace

extern "C" {

const char* ibrrt_status_to_string(ibrrt_status status) {
  const std::int32_t v = raw(status);
  if (v == IBRRT_NULL_POINTER) return "null_pointer";
  if (v == IBRRT_INVALID_HANDLE) return "invalid_handle";
  if (v < IBRRT_OK || v > IBRRT_WORLD_CHANGED) return "unknown";
  return ibrrt::to_string(static_cast<Status>(v));
}

size_t ibrrt_scalar_size(void) { return sizeof(Scalar); }

ibrrt_params ibrrt_default_params(void) { return to_c(Params{}); }

ibrrt_params ibrrt_bounded_params(ibrrt_params p) {
  return apply(p, [](const Params& q) { return ibrrt::bounded_params(q); });
}

ibrrt_params ibrrt_tuned_params(ibrrt_params p) {
  return apply(p, [](const Params& q) { return ibrrt::tuned_params(q); });
}

ibrrt_status ibrrt_params_validate(const ibrrt_params* params) {
  Params p;
  return convert_params(params, &p);
}

ibrrt_world_def ibrrt_default_world_def(void) {
  ibrrt_world_def d{};
  d.dim = 2;
  for (int k = 0; k < 3; ++k) d.hi[k] = 1;
  d.robot.kind = IBRRT_ROBOT_POINT;
  return d;
}

size_t ibrrt_world_bytes_required(int32_t dim, int32_t max_obstacles, int32_t max_vertices) {
  if (!valid_dim(dim) || max_obstacles < 0 || max_vertices < 0) return 0;
  return to_size(dim == 2 ? world_bytes<2>(max_obstacles, max_vertices)
                          : world_bytes<3>(max_obstacles, max_vertices));
}

ibrrt_status ibrrt_world_init(void* buffer, size_t buffer_bytes, const ibrrt_world_def* def,
                              ibrrt_world** world) {
  if (world == nullptr) return IBRRT_NULL_POINTER;
  *world = nullptr;
  if (buffer == nullptr || def == nullptr) return IBRRT_NULL_POINTER;
  if (reinterpret_cast<std::uintptr_t>(buffer) % kAlign != 0) return IBRRT_STORAGE_MISALIGNED;
  if (!valid_dim(def->dim) || def->max_obstacles < 0 || def->max_vertices < 0) {
    return IBRRT_INVALID_ARGUMENT;
  }
  const std::size_t need =
      ibrrt_world_bytes_required(def->dim, def->max_obstacles, def->max_vertices);
  if (need == 0) return IBRRT_INVALID_ARGUMENT;  // more than this target can address
  if (buffer_bytes < need) return IBRRT_STORAGE_TOO_SMALL;

  auto* w = new (place<ibrrt_world>(buffer)) ibrrt_world();
  w->magic = kWorldDead;  // until init succeeds
  const ibrrt_status s =
      def->dim == 2 ? init_world<2>(w, buffer, *def) : init_world<3>(w, buffer, *def);
  if (s == IBRRT_OK) *world = w;
  return s;
}

ibrrt_status ibrrt_world_destroy(ibrrt_world* world) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  (void)with_world(world, [](auto& w, auto) {
    using W = std::remove_reference_t<decltype(w)>;
    w.~W();
    return IBRRT_OK;
  });
  world->magic = kWorldDead;
  return IBRRT_OK;
}

}  // extern "C"

namespace {

// Every add: the handle, then f(world, dim, fingerprint); an ok folds the obstacle (tag and
// input) into the world's fingerprint.
template <class F>
ibrrt_status add_obstacle(ibrrt_world* world, std::uint64_t tag, F&& f) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  Fingerprint fp{world->fingerprint};
  fp.add(tag);
  const ibrrt_status s = with_world(world, [&](auto& w, auto dim) { return f(w, dim, fp); });
  if (s == IBRRT_OK) world->fingerprint = fp.h;
  return s;
}

template <int Dim>
Mat<Dim> to_mat(const double* rows) {
  Mat<Dim> m;
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) m(i, j) = to_scalar(rows[i * Dim + j]);
  }
  return m;
}

}  // namespace

extern "C" {

ibrrt_status ibrrt_world_add_box(ibrrt_world* world, const double* center, const double* size) {
  return add_obstacle(world, 1, [&](auto& w, auto dim, Fingerprint& fp) {
    constexpr int D = decltype(dim)::value;
    if (center == nullptr || size == nullptr) return IBRRT_NULL_POINTER;
    fp.add_points(center, D);
    fp.add_points(size, D);
    return to_c(w.add_box(to_vec<D>(center), to_vec<D>(size)));
  });
}

ibrrt_status ibrrt_world_add_oriented_box(ibrrt_world* world, const double* center,
                                          const double* size, const double* rotation) {
  return add_obstacle(world, 2, [&](auto& w, auto dim, Fingerprint& fp) {
    constexpr int D = decltype(dim)::value;
    if (center == nullptr || size == nullptr || rotation == nullptr) return IBRRT_NULL_POINTER;
    fp.add_points(center, D);
    fp.add_points(size, D);
    fp.add_points(rotation, D * D);
    return to_c(w.add_oriented_box(to_vec<D>(center), to_vec<D>(size), to_mat<D>(rotation)));
  });
}

ibrrt_status ibrrt_world_add_sphere(ibrrt_world* world, const double* center, double radius) {
  return add_obstacle(world, 3, [&](auto& w, auto dim, Fingerprint& fp) {
    constexpr int D = decltype(dim)::value;
    if (center == nullptr) return IBRRT_NULL_POINTER;
    fp.add_points(center, D);
    fp.add_double(radius);
    return to_c(w.add_sphere(to_vec<D>(center), to_scalar(radius)));
  });
}

ibrrt_status ibrrt_world_add_capsule(ibrrt_world* world, const double* a, const double* b,
                                     double radius) {
  return add_obstacle(world, 4, [&](auto& w, auto dim, Fingerprint& fp) {
    constexpr int D = decltype(dim)::value;
    if (a == nullptr || b == nullptr) return IBRRT_NULL_POINTER;
    fp.add_points(a, D);
    fp.add_points(b, D);
    fp.add_double(radius);
    return to_c(w.add_capsule(to_vec<D>(a), to_vec<D>(b), to_scalar(radius)));
  });
}

ibrrt_status ibrrt_world_add_polytope(ibrrt_world* world, const double* vertices, int32_t count) {
  return add_obstacle(world, 5, [&](auto& w, auto dim, Fingerprint& fp) {
    constexpr int D = decltype(dim)::value;
    if (vertices == nullptr) return IBRRT_NULL_POINTER;
    if (!w.initialized() || w.finalized()) {
      return to_c(w.add_polytope(nullptr, 0));  // the C++ answer for a world closed to adding
    }
    if (count < D + 1) return IBRRT_INVALID_ARGUMENT;
    // The points go through the world's scratch (max_vertices points): the C++ World copies
    // them from there into its vertex pool.
    if (count > world->scratch_capacity) return IBRRT_CAPACITY_EXCEEDED;
    auto* points = static_cast<Vec<D>*>(world->scratch);
    for (std::int32_t i = 0; i < count; ++i) {
      new (&points[i]) Vec<D>(to_vec<D>(vertices + static_cast<std::ptrdiff_t>(D) * i));
    }
    fp.add(static_cast<std::uint64_t>(count));
    fp.add_points(vertices, static_cast<std::int64_t>(D) * count);
    return to_c(w.add_polytope(points, count));
  });
}

ibrrt_status ibrrt_world_add_cylinder(ibrrt_world* world, const double* center, const double* axis,
                                      double height, double radius) {
  return add_obstacle(world, 6, [&](auto& w, auto dim, Fingerprint& fp) {
    constexpr int D = decltype(dim)::value;
    if (center == nullptr || axis == nullptr) return IBRRT_NULL_POINTER;
    if constexpr (D == 3) {
      fp.add_points(center, D);
      fp.add_points(axis, D);
      fp.add_double(height);
      fp.add_double(radius);
      return to_c(
          w.add_cylinder(to_vec<D>(center), to_vec<D>(axis), to_scalar(height), to_scalar(radius)));
    } else {
      (void)w;
      (void)fp;
      return IBRRT_INVALID_ARGUMENT;  // a 2D scene's cylinder is a box
    }
  });
}

ibrrt_status ibrrt_world_set_ccd_max_iterations(ibrrt_world* world, uint32_t iterations) {
  return add_obstacle(world, 7, [&](auto& w, auto, Fingerprint& fp) {
    fp.add(iterations);
    return to_c(w.set_ccd_max_iterations(iterations));
  });
}

ibrrt_status ibrrt_world_finalize(ibrrt_world* world) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  // A second finalize is ok and changes nothing: the fingerprint stays.
  const bool was_final = with_world(world, [](const auto& w, auto) {
                           return w.finalized() ? IBRRT_OK : IBRRT_INVALID_ARGUMENT;
                         }) == IBRRT_OK;
  if (was_final) return IBRRT_OK;
  return add_obstacle(world, 8, [&](auto& w, auto, Fingerprint&) { return to_c(w.finalize()); });
}

ibrrt_status ibrrt_world_state_free(const ibrrt_world* world, const double* x, bool* is_free) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  if (x == nullptr || is_free == nullptr) return IBRRT_NULL_POINTER;
  *is_free = false;
  return with_world(world, [&](const auto& w, auto dim) {
    constexpr int D = decltype(dim)::value;
    if (!w.finalized()) return IBRRT_WORLD_NOT_FINALIZED;
    *is_free = w.state_free(to_vec<D>(x));
    return IBRRT_OK;
  });
}

ibrrt_status ibrrt_world_motion_free(const ibrrt_world* world, const double* a, const double* b,
                                     bool* is_free) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  if (a == nullptr || b == nullptr || is_free == nullptr) return IBRRT_NULL_POINTER;
  *is_free = false;
  return with_world(world, [&](const auto& w, auto dim) {
    constexpr int D = decltype(dim)::value;
    if (!w.finalized()) return IBRRT_WORLD_NOT_FINALIZED;
    *is_free = w.motion_free(to_vec<D>(a), to_vec<D>(b));
    return IBRRT_OK;
  });
}

ibrrt_status ibrrt_world_dim(const ibrrt_world* world, int32_t* dim) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  if (dim == nullptr) return IBRRT_NULL_POINTER;
  *dim = world->dim;
  return IBRRT_OK;
}

ibrrt_status ibrrt_world_obstacle_count(const ibrrt_world* world, int32_t* count) {
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  if (count == nullptr) return IBRRT_NULL_POINTER;
  return with_world(world, [&](const auto& w, auto) {
    *count = w.obstacle_count();
    return IBRRT_OK;
  });
}

size_t ibrrt_planner_bytes_required(ibrrt_planner_kind kind, int32_t dim,
                                    const ibrrt_params* params) {
  Params p;
  const std::int32_t k = raw(kind);
  if (!valid_kind(k) || !valid_dim(dim) || convert_params(params, &p) != IBRRT_OK) return 0;
  return to_size(planner_bytes(k, dim, p));
}

}  // extern "C"

namespace {

// init() of the held planner h with the C arguments; on ok the planner's world becomes w.
template <class H>
ibrrt_status init_held(ibrrt_planner* p, H& h, const Params& params, const ibrrt_world* w,
                       const double* start, const double* goal) {
  constexpr int D = H::kDim;
  const Status s = h.init(params, w->template get<D>(), to_vec<D>(start), to_vec<D>(goal),
                          p->storage, p->storage_bytes);
  if (s == Status::ok) {
    p->world = w;
    p->world_fingerprint = w->fingerprint;
  }
  return to_c(s);
}

}  // namespace

extern "C" {

ibrrt_status ibrrt_planner_init(void* buffer, size_t buffer_bytes, ibrrt_planner_kind kind,
                                const ibrrt_params* params, const ibrrt_world* world,
                                const double* start, const double* goal, ibrrt_planner** planner) {
  if (planner == nullptr) return IBRRT_NULL_POINTER;
  *planner = nullptr;
  if (buffer == nullptr || params == nullptr || start == nullptr || goal == nullptr) {
    return IBRRT_NULL_POINTER;
  }
  if (reinterpret_cast<std::uintptr_t>(buffer) % kAlign != 0) return IBRRT_STORAGE_MISALIGNED;
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  const std::int32_t k = raw(kind);
  if (!valid_kind(k)) return IBRRT_INVALID_ARGUMENT;
  Params p;
  if (const ibrrt_status s = convert_params(params, &p); s != IBRRT_OK) return s;
  const std::uint64_t need = planner_bytes(k, world->dim, p);
  if (need == 0 || to_size(need) == 0) return IBRRT_INVALID_ARGUMENT;  // beyond the address space
  if (buffer_bytes < need) return IBRRT_STORAGE_TOO_SMALL;

  auto* h = new (place<ibrrt_planner>(buffer)) ibrrt_planner();
  h->magic = kPlannerDead;  // until init succeeds
  h->kind = k;
  h->dim = world->dim;
  h->world = nullptr;
  const std::uint64_t head = header_bytes(buffer, h);
  h->storage = static_cast<unsigned char*>(buffer) + head;
  h->storage_bytes = static_cast<std::size_t>(buffer_bytes - head);
  const ibrrt_status s = with_planner(h, [&](auto& held) {
    using H = std::remove_reference_t<decltype(held)>;
    auto* made = new (h->object) H();
    const ibrrt_status r = init_held(h, *made, p, world, start, goal);
    if (r != IBRRT_OK) made->~H();
    return r;
  });
  if (s != IBRRT_OK) return s;
  h->magic = kPlannerLive;
  *planner = h;
  return IBRRT_OK;
}

ibrrt_status ibrrt_planner_reinit(ibrrt_planner* planner, const ibrrt_params* params,
                                  const ibrrt_world* world, const double* start,
                                  const double* goal) {
  if (const ibrrt_status s = check_handle(planner, kPlannerLive); s != IBRRT_OK) return s;
  if (params == nullptr || start == nullptr || goal == nullptr) return IBRRT_NULL_POINTER;
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  if (world->dim != planner->dim) return IBRRT_INVALID_ARGUMENT;
  Params p;
  if (const ibrrt_status s = convert_params(params, &p); s != IBRRT_OK) return s;
  return with_planner(planner,
                      [&](auto& held) { return init_held(planner, held, p, world, start, goal); });
}

ibrrt_status ibrrt_planner_destroy(ibrrt_planner* planner) {
  if (const ibrrt_status s = check_handle(planner, kPlannerLive); s != IBRRT_OK) return s;
  (void)with_planner(planner, [](auto& held) {
    using H = std::remove_reference_t<decltype(held)>;
    held.~H();
    return IBRRT_OK;
  });
  planner->magic = kPlannerDead;
  return IBRRT_OK;
}

ibrrt_status ibrrt_planner_step(ibrrt_planner* planner) {
  if (const ibrrt_status s = check_ready(planner); s != IBRRT_OK) return s;
  return with_planner(planner, [](auto& held) { return to_c(held.step()); });
}

ibrrt_status ibrrt_planner_solve(ibrrt_planner* planner, int64_t iterations) {
  if (const ibrrt_status s = check_ready(planner); s != IBRRT_OK) return s;
  return with_planner(planner, [&](auto& held) { return to_c(ibrrt::solve(held, iterations)); });
}

ibrrt_status ibrrt_planner_best_cost(const ibrrt_planner* planner, double* cost) {
  if (cost != nullptr) *cost = std::numeric_limits<double>::infinity();
  if (const ibrrt_status s = check_handle(planner, kPlannerLive); s != IBRRT_OK) return s;
  if (cost == nullptr) return IBRRT_NULL_POINTER;
  if (const ibrrt_status s = check_ready(planner); s != IBRRT_OK) return s;
  return with_planner(planner, [&](const auto& held) {
    *cost = static_cast<double>(held.best_cost());
    return IBRRT_OK;
  });
}

ibrrt_status ibrrt_planner_best_path(const ibrrt_planner* planner, double* points, int32_t capacity,
                                     int32_t* count) {
  if (count != nullptr) *count = 0;
  if (const ibrrt_status s = check_handle(planner, kPlannerLive); s != IBRRT_OK) return s;
  if (count == nullptr) return IBRRT_NULL_POINTER;
  if (capacity < 0) return IBRRT_INVALID_ARGUMENT;
  if (const ibrrt_status s = check_ready(planner); s != IBRRT_OK) return s;
  return with_planner(planner,
                      [&](const auto& held) { return held.copy_path(points, capacity, count); });
}

ibrrt_status ibrrt_planner_progress(const ibrrt_planner* planner, ibrrt_progress* progress) {
  if (const ibrrt_status s = check_handle(planner, kPlannerLive); s != IBRRT_OK) return s;
  if (progress == nullptr) return IBRRT_NULL_POINTER;
  const ibrrt_status ready = check_ready(planner);
  const bool current = ready == IBRRT_OK;
  (void)with_planner(planner, [&](const auto& held) {
    ibrrt_progress r{};
    r.iterations = held.iterations();
    r.node_count = held.node_count();
    r.max_nodes = held.max_nodes();
    r.budget_reached = held.budget_reached();
    r.has_solution = current && held.has_solution();
    r.best_cost = r.has_solution ? static_cast<double>(held.best_cost())
                                 : std::numeric_limits<double>::infinity();
    r.first_solution_iteration = held.first_solution_iteration();
    r.first_solution_cost = static_cast<double>(held.first_solution_cost());
    *progress = r;
    return IBRRT_OK;
  });
  return ready;
}

ibrrt_status ibrrt_planner_last_iteration(const ibrrt_planner* planner, ibrrt_counters* counters) {
  if (const ibrrt_status s = check_handle(planner, kPlannerLive); s != IBRRT_OK) return s;
  if (counters == nullptr) return IBRRT_NULL_POINTER;
  return with_planner(planner, [&](const auto& held) {
    *counters = to_c(held.last_iteration());
    return IBRRT_OK;
  });
}

ibrrt_status ibrrt_planner_check_invariants(const ibrrt_planner* planner, bool check_edges) {
  if (const ibrrt_status s = check_ready(planner); s != IBRRT_OK) return s;
  return with_planner(
      planner, [&](const auto& held) { return to_c(held.check_invariants(check_edges).status); });
}

ibrrt_status ibrrt_work_bound(ibrrt_planner_kind kind, const ibrrt_params* params,
                              const ibrrt_world* world, ibrrt_counters* bound) {
  if (params == nullptr || bound == nullptr) return IBRRT_NULL_POINTER;
  if (const ibrrt_status s = check_handle(world, kWorldLive); s != IBRRT_OK) return s;
  const std::int32_t k = raw(kind);
  if (!valid_kind(k)) return IBRRT_INVALID_ARGUMENT;
  Params p;
  if (const ibrrt_status s = convert_params(params, &p); s != IBRRT_OK) return s;
  return with_world(world, [&](const auto& w, auto) {
    *bound = to_c(ibrrt::work_bound(static_cast<ibrrt::PlannerKind>(k), p, w));
    return IBRRT_OK;
  });
}

}  // extern "C"
