// ibrrt — the world: bounds, a translating convex robot, and a fixed-capacity set of closed convex
// obstacles, with exact state and swept-motion tests.
//
// Exactness: the robot swept along a straight segment is convex (its support function is the
// robot's support plus the segment's), so "does the motion collide" is one convex-vs-convex
// intersection test per candidate obstacle, decided by libccd or by an analytic fast path that
// gives the same answer. No resolution parameter is involved.
//
// Obstacles are closed sets: touching is a collision. The analytic paths (every robot against
// boxes and spheres, point and sphere robots against oriented boxes and capsules; see
// detail/collision.hpp) are exact on closed sets. The libccd path inflates the obstacle by
// kContactMargin so that contact is a strict overlap, which libccd decides robustly; a motion
// that passes within kContactMargin of such an obstacle counts as a collision.
//
// Bounds constrain the robot's reference point (its centre): X = [lo, hi] is the configuration
// space, as in OMPL's real-vector bounds. A segment between two in-bounds points stays in bounds.
//
// Memory: all obstacle, vertex and broadphase storage is carved from a caller's buffer at init()
// (bytes_required()), or owned inline by StaticWorld. Nothing allocates.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ibrrt/config.hpp"
#include "ibrrt/status.hpp"

namespace ibrrt::inline IBRRT_ABI {

// cylinder last: fuzz inputs decode the first five kinds from a byte, and keep their meaning.
enum class ShapeKind : std::uint8_t { box, oriented_box, sphere, capsule, polytope, cylinder };
enum class RobotKind : std::uint8_t { point, sphere, box };

template <int Dim>
struct Aabb {
  Vec<Dim> lo;
  Vec<Dim> hi;
};

template <int Dim>
struct Robot {
  RobotKind kind = RobotKind::point;
  Scalar radius = 0;                         // sphere (disc in 2D)
  Vec<Dim> half_extents = Vec<Dim>::Zero();  // axis-aligned box

  static Robot point() { return Robot{}; }
  static Robot sphere(Scalar r) {
    Robot b;
    b.kind = RobotKind::sphere;
    b.radius = r;
    return b;
  }
  static Robot box(const Vec<Dim>& full_size) {
    Robot b;
    b.kind = RobotKind::box;
    b.half_extents = full_size / Scalar(2);
    return b;
  }
};

// One obstacle. Which fields mean something depends on kind:
//   box:          center, half_extents
//   oriented_box: center, half_extents, rotation (columns are the box axes in world frame)
//   sphere:       center, radius
//   capsule:      a, b (segment end points), radius; center = (a + b) / 2
//   polytope:     the convex hull of vertices [first_vertex, first_vertex + vertex_count) of the
//                 world's vertex pool; center = their mean
//   cylinder:     (3D) a finite solid cylinder: center, rotation (column 2 is the unit axis,
//                 columns 0 and 1 complete an orthonormal frame), radius, half_extents =
//                 (radius, radius, half height), a and b = the centres of the two caps
// aabb always holds the obstacle's own bounding box (not inflated by the robot).
template <int Dim>
struct Obstacle {
  ShapeKind kind = ShapeKind::box;
  Vec<Dim> center = Vec<Dim>::Zero();
  Vec<Dim> half_extents = Vec<Dim>::Zero();
  Mat<Dim> rotation = Mat<Dim>::Identity();
  Scalar radius = 0;
  Vec<Dim> a = Vec<Dim>::Zero();
  Vec<Dim> b = Vec<Dim>::Zero();
  std::int32_t first_vertex = 0;
  std::int32_t vertex_count = 0;
  Aabb<Dim> aabb{};
};

// Work done by collision queries, for the per-iteration counters.
struct CollisionStats {
  std::uint32_t queries = 0;           // state_free + motion_free calls
  std::uint32_t broadphase_nodes = 0;  // BVH nodes visited
  std::uint32_t narrowphase = 0;       // robot-vs-obstacle tests (analytic or libccd)
  std::uint32_t ccd_calls = 0;         // of which went to libccd
};

template <int Dim>
class World {
 public:
  static_assert(Dim == 2 || Dim == 3, "ibrrt worlds are R^2 or R^3");

  // How far a libccd-decided obstacle is grown so that touching is a strict overlap.
  static constexpr Scalar kContactMargin = Scalar(1e-5);

  // Storage for up to max_obstacles obstacles, max_vertices polytope vertices, and the BVH
  // (at most 2 * max_obstacles nodes and max_obstacles leaf items). 0 for negative arguments.
  static constexpr std::size_t bytes_required(std::int32_t max_obstacles,
                                              std::int32_t max_vertices) {
    if (max_obstacles < 0 || max_vertices < 0) return 0;
    const auto o = static_cast<std::size_t>(max_obstacles);
    const auto v = static_cast<std::size_t>(max_vertices);
    return round_up(o * sizeof(Obstacle<Dim>)) + round_up(v * sizeof(Vec<Dim>)) +
           round_up(2 * o * sizeof(BvhNode)) + round_up(o * sizeof(std::int32_t));
  }

  // Bounds must be finite with lo < hi on every axis; robot sizes finite and >= 0 (sphere
  // radius > 0, box sizes > 0). Storage: at least bytes_required(), aligned to kStorageAlignment.
  [[nodiscard]] Status init(const Aabb<Dim>& bounds, const Robot<Dim>& robot, void* storage,
                            std::size_t storage_bytes, std::int32_t max_obstacles,
                            std::int32_t max_vertices);

  // Adding: each returns invalid_argument for non-finite or non-positive sizes,
  // capacity_exceeded when full, world_not_finalized (misuse) after finalize().
  [[nodiscard]] Status add_box(const Vec<Dim>& center, const Vec<Dim>& full_size);
  [[nodiscard]] Status add_oriented_box(const Vec<Dim>& center, const Vec<Dim>& full_size,
                                        const Mat<Dim>& rotation);  // rotation must be orthonormal
  [[nodiscard]] Status add_sphere(const Vec<Dim>& center, Scalar radius);
  [[nodiscard]] Status add_capsule(const Vec<Dim>& a, const Vec<Dim>& b, Scalar radius);
  // The convex hull of count points (count >= Dim + 1). The points are copied.
  [[nodiscard]] Status add_polytope(const Vec<Dim>* vertices, std::int32_t count);
  // A solid cylinder of the given full height and radius, centred on center, along axis (unit
  // length to 1e-4; stored normalised). 3D only: a cylinder seen from the side is a box, so 2D
  // scenes use add_box / add_oriented_box. Decided by libccd (an exact support function).
  [[nodiscard]] Status add_cylinder(const Vec<Dim>& center, const Vec<Dim>& axis, Scalar height,
                                    Scalar radius) requires(Dim == 3);

  // Builds the broadphase. After it the world is read-only and the queries below work.
  [[nodiscard]] Status finalize();

  bool initialized() const { return initialized_; }
  bool finalized() const { return finalized_; }

  // Closed bounds test on the robot's reference point.
  bool in_bounds(const Vec<Dim>& x) const;
  // The robot at x is in bounds and touches no obstacle.
  bool state_free(const Vec<Dim>& x, CollisionStats* stats = nullptr) const;
  // Both end points in bounds and the robot swept from a to b touches no obstacle.
  bool motion_free(const Vec<Dim>& a, const Vec<Dim>& b, CollisionStats* stats = nullptr) const;
  // motion_free for the robot grown by margin >= 0: a point robot becomes a ball of radius
  // margin, a ball's radius grows by margin, a box's half extents by margin (so the motion keeps
  // at least margin from every obstacle, in the Euclidean sense, and a box robot keeps it along
  // every axis). Bounds still constrain the reference point alone. margin 0 is motion_free. The
  // path optimiser's test, with a rounding guard as the margin: a path pulled taut onto
  // obstacle corners would otherwise graze them to within float rounding.
  bool motion_clear(const Vec<Dim>& a, const Vec<Dim>& b, Scalar margin,
                    CollisionStats* stats = nullptr) const;

  const Aabb<Dim>& bounds() const { return bounds_; }
  const Robot<Dim>& robot() const { return robot_; }
  std::int32_t obstacle_count() const { return obstacle_count_; }
  std::int32_t max_obstacles() const { return max_obstacles_; }
  const Obstacle<Dim>& obstacle(std::int32_t i) const { return obstacles_[i]; }
  const Vec<Dim>* vertex_pool() const { return vertices_; }
  // Lebesgue measure of the bounds (the configuration space volume).
  Scalar bounds_measure() const;

  // libccd's iteration cap (finite; default 100). A test that exhausts it reports a collision
  // (conservative), so a cap of 0 would make every libccd-decided test a collision: n must be
  // >= kMinCcdIterations (else invalid_argument). Set before finalize(): afterwards the world is
  // read-only (a planner may be running on it) and the call returns world_not_finalized.
  static constexpr std::uint32_t kMinCcdIterations = 1;
  [[nodiscard]] Status set_ccd_max_iterations(std::uint32_t n) {
    if (finalized_) return Status::world_not_finalized;
    if (n < kMinCcdIterations) return Status::invalid_argument;
    ccd_max_iterations_ = n;
    return Status::ok;
  }
  std::uint32_t ccd_max_iterations() const { return ccd_max_iterations_; }
  // Testing aid: route every narrowphase test to libccd (no analytic fast path). Allowed on a
  // finalized world, where tests compare both paths on the same obstacles, but it counts as a
  // change: a planner initialised on this world answers world_changed afterwards.
  void set_force_ccd(bool on) {
    if (on != force_ccd_) ++generation_;
    force_ccd_ = on;
  }

  // Bumped by every change (init, add_*, finalize, set_force_ccd) and by destruction. A planner
  // copies it at init() and answers world_changed once it differs (planner.hpp).
  std::uint64_t generation() const { return generation_; }

  // A World is a view of its caller's storage (StaticWorld: of its own): a copy would share the
  // storage or point into the original's, so worlds are neither copied nor moved.
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  // Destruction is a change too: a planner still pointing here sees a new generation as long as
  // the memory is not reused (best effort: using a planner after its world is gone is a bug
  // that this check usually, not always, turns into world_changed).
  ~World() { static_cast<volatile std::uint64_t&>(generation_) = generation_ + 1; }

 private:
  // One broadphase node. Nodes are in depth-first order: an inner node's left child follows it
  // and its right child is at `index`; a subtree over m obstacles holds 2m - 1 nodes.
  struct BvhNode {
    Aabb<Dim> box;       // inflated by the robot's bounding box; inner nodes padded (finalize)
    std::int32_t index;  // inner: right child; leaf: obstacle index
    std::int32_t tag;    // kInner, kLeafExact or kLeafNarrow
  };
  static constexpr std::int32_t kInner = 0;
  static constexpr std::int32_t kLeafExact = 1;   // the leaf box test is the exact narrowphase
  static constexpr std::int32_t kLeafNarrow = 2;  // the leaf box prunes; a narrowphase decides
  // Balanced tree: depth <= ceil(log2 max_obstacles) <= 30 (see finalize()).
  static constexpr std::int32_t kMaxObstaclesLimit = std::int32_t{1} << 30;
  static constexpr int kBvhStackSize = 64;

  static constexpr std::size_t round_up(std::size_t n) {
    return (n + kStorageAlignment - 1) / kStorageAlignment * kStorageAlignment;
  }

  [[nodiscard]] Status add(const Obstacle<Dim>& o);
  Aabb<Dim> leaf_box(const Obstacle<Dim>& o) const;
  bool hits(const Robot<Dim>& robot, const Obstacle<Dim>& o, const Vec<Dim>& a, const Vec<Dim>& b,
            CollisionStats* stats) const;
  Robot<Dim> grown_robot(Scalar margin) const;
  template <bool kGrown>
  bool sweep_free(const Vec<Dim>& a, const Vec<Dim>& b, const Robot<Dim>& robot, Scalar grow,
                  CollisionStats* stats) const;

  Aabb<Dim> bounds_{};
  Robot<Dim> robot_{};
  Vec<Dim> robot_half_ = Vec<Dim>::Zero();  // the robot's bounding box half extents
  Obstacle<Dim>* obstacles_ = nullptr;
  Vec<Dim>* vertices_ = nullptr;
  BvhNode* bvh_nodes_ = nullptr;
  std::int32_t* bvh_items_ = nullptr;
  std::int32_t max_obstacles_ = 0;
  std::int32_t max_vertices_ = 0;
  std::int32_t obstacle_count_ = 0;
  std::int32_t vertex_count_ = 0;
  std::int32_t bvh_node_count_ = 0;
  Scalar pad_ = 0;  // rounding slack of the broadphase boxes (finalize)
  std::uint32_t ccd_max_iterations_ = 100;
  std::uint64_t generation_ = 0;
  bool initialized_ = false;
  bool finalized_ = false;
  bool force_ccd_ = false;
};

// A world that owns its storage inline.
template <int Dim, std::int32_t MaxObstacles, std::int32_t MaxVertices = 0>
class StaticWorld : public World<Dim> {
 public:
  [[nodiscard]] Status init(const Aabb<Dim>& bounds, const Robot<Dim>& robot) {
    return World<Dim>::init(bounds, robot, storage_, sizeof(storage_), MaxObstacles, MaxVertices);
  }

 private:
  static constexpr std::size_t kBytes = World<Dim>::bytes_required(MaxObstacles, MaxVertices);
  alignas(kStorageAlignment) std::byte storage_[kBytes > 0 ? kBytes : 1];
};

}  // namespace ibrrt::inline IBRRT_ABI
