/* ibrrt — the C API (C99 and later, and C++): the four planners in R^2 and R^3 over a world of
 * convex obstacles, for C code and for any language with a C FFI.
 *
 * Ownership and memory. The library allocates nothing. A world and a planner each live in one
 * buffer that the caller provides and owns: ibrrt_world_bytes_required() and
 * ibrrt_planner_bytes_required() give its size, and it must be aligned to
 * IBRRT_STORAGE_ALIGNMENT (16) bytes (C11: `_Alignas(16) static unsigned char buf[N];`, or
 * aligned_alloc / posix_memalign). A misaligned buffer is IBRRT_STORAGE_MISALIGNED, a short one
 * IBRRT_STORAGE_TOO_SMALL, never a crash. ibrrt_world_init() and ibrrt_planner_init() make the
 * object in the buffer and return its handle, an opaque pointer into that buffer; the handle is
 * valid until ibrrt_*_destroy() or until the buffer is reused or freed. Nothing is global: two
 * planners in two buffers are independent, and a handle may be used from one thread at a time.
 * Nothing is copied out of the buffer: copying the bytes of a buffer does not copy the object.
 *
 * A planner keeps a pointer to its world: the world must outlive the planner's use. A world
 * re-initialised (ibrrt_world_init() again on its buffer), changed (add, finalize) or destroyed
 * under a planner is noticed: the planner's calls answer IBRRT_WORLD_CHANGED until
 * ibrrt_planner_init() or ibrrt_planner_reinit() is called again. (A world rebuilt with the very
 * same bounds, robot, capacities and obstacles in the same order counts as the same world.)
 *
 * Statuses. Every entry point that can fail returns an ibrrt_status; ibrrt_status_to_string()
 * names it. A null handle or pointer is IBRRT_NULL_POINTER; a handle that does not point at a
 * live object of the right type (destroyed, never initialised, a world where a planner is
 * expected) is IBRRT_INVALID_HANDLE, checked by a tag at the start of the object. A call that
 * fails changes nothing, except where its comment says otherwise.
 *
 * Numbers. Coordinates and lengths are double at the boundary, whatever the library's internal
 * scalar (IBRRT_SCALAR, float by default: ibrrt_scalar_size() says which); they are rounded to
 * it (a value beyond its range becomes an infinity, which the checks then refuse). A point of
 * dimension d is d consecutive doubles. Paths come back as doubles too.
 */
#ifndef IBRRT_IBRRT_H
#define IBRRT_IBRRT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Statuses are [[nodiscard]] where the language has it (C++17, C23). */
#if defined(__cplusplus) && __cplusplus >= 201703L
#define IBRRT_C_NODISCARD [[nodiscard]]
#elif !defined(__cplusplus) && defined(__STDC_VERSION__) && __STDC_VERSION__ >= 202311L
#define IBRRT_C_NODISCARD [[nodiscard]]
#else
#define IBRRT_C_NODISCARD
#endif

/* Alignment every buffer handed to the library must have, in bytes. */
#define IBRRT_STORAGE_ALIGNMENT 16

/* The values 0 to 13 are the C++ ibrrt::Status's, in its order. */
typedef enum ibrrt_status {
  IBRRT_OK = 0,                      /* the call did what it was asked */
  IBRRT_SOLVED = 1,                  /* solve: a start-to-goal path exists */
  IBRRT_NO_SOLUTION_YET = 2,         /* solve, best_path: no path found (yet) */
  IBRRT_NODE_BUDGET_REACHED = 3,     /* the node pool is full (an answer, not an error) */
  IBRRT_INVALID_ARGUMENT = 4,        /* a value out of its range (NaN, non-positive size, ...) */
  IBRRT_INVALID_START = 5,           /* start out of bounds or in collision */
  IBRRT_INVALID_GOAL = 6,            /* goal out of bounds or in collision */
  IBRRT_STORAGE_TOO_SMALL = 7,       /* the buffer is smaller than *_bytes_required() */
  IBRRT_STORAGE_MISALIGNED = 8,      /* the buffer is not aligned to IBRRT_STORAGE_ALIGNMENT */
  IBRRT_CAPACITY_EXCEEDED = 9,       /* the world's obstacles or polytope vertices are full */
  IBRRT_BUFFER_TOO_SMALL = 10,       /* an output array cannot hold the result */
  IBRRT_NOT_INITIALIZED = 11,        /* the planner was used before a successful init */
  IBRRT_WORLD_NOT_FINALIZED = 12,    /* a world queried before finalize, or changed after it */
  IBRRT_WORLD_CHANGED = 13,          /* the planner's world changed since init: init again */
  IBRRT_NULL_POINTER = 14,           /* a required pointer or handle is null */
  IBRRT_INVALID_HANDLE = 15,         /* the handle names no live object of its type */
  IBRRT_STATUS_MAX_ENUM = 0x7fffffff /* (not a status: makes every enum here 32 bits wide) */
} ibrrt_status;

/* A stable lower-case name ("ok", "invalid_start", ...); "unknown" for other values. */
const char* ibrrt_status_to_string(ibrrt_status status);

/* Bytes of the library's internal scalar: 4 (float, the default) or 8 (double). */
size_t ibrrt_scalar_size(void);

/* ---- Parameters (mirror ibrrt::Params; see params.hpp for every field's meaning) ---------- */

typedef enum ibrrt_sampling {
  IBRRT_SAMPLING_UNIFORM = 0,
  IBRRT_SAMPLING_INFORMED = 1,
  IBRRT_SAMPLING_MAX_ENUM = 0x7fffffff
} ibrrt_sampling;
typedef enum ibrrt_budget_policy {
  IBRRT_BUDGET_STOP = 0,
  IBRRT_BUDGET_RECYCLE = 1,
  IBRRT_BUDGET_MAX_ENUM = 0x7fffffff
} ibrrt_budget_policy;

typedef struct ibrrt_params {
  int32_t max_nodes;                 /* hard budget, both trees (default 100000) */
  double gamma;                      /* near-radius constant; 0: the RRT* bound's default */
  int32_t max_neighbours;            /* K nearest per tree (128) */
  double max_edge_length;            /* INFINITY: no cap */
  double extend_step;                /* B-RRT*'s Extend; 0: the near radius */
  uint64_t seed;                     /* 1 */
  int32_t sample_attempts;           /* draws per iteration (8) */
  ibrrt_sampling sampling;           /* uniform */
  double path_bias;                  /* share of draws near the best path, [0, 1] (0) */
  double path_bias_radius;           /* in near radii (1) */
  bool prune;                        /* false */
  int32_t prune_budget;              /* 64 */
  ibrrt_budget_policy budget_policy; /* stop */
  int32_t recycle_candidates;        /* 8 */
  /* Bounded mode caps (0: unbounded, as in the paper); ibrrt_bounded_params() sets them. */
  int32_t max_near_cells;
  int32_t max_query_visits;
  int32_t max_nearest_cells;
  int32_t propagation_budget;
  int32_t max_unlink_steps;
  int32_t max_motion_checks;
  bool prefault_storage;     /* false */
  bool extend_other_tree;    /* IB-RRT*: the other tree steps towards each sample (false) */
  bool path_opt;             /* false */
  int32_t path_opt_checks;   /* 16 */
  int32_t path_opt_vertices; /* 16 */
  int32_t max_path_points;   /* 1024 */
} ibrrt_params;

/* The defaults of ibrrt::Params{} (the paper's planners). */
ibrrt_params ibrrt_default_params(void);
/* ibrrt::bounded_params(p): every bounded-mode cap set and K = 32; other fields as in p. */
ibrrt_params ibrrt_bounded_params(ibrrt_params p);
/* ibrrt::tuned_params(p): informed sampling, pruning, path bias, recycling, extend_other_tree;
 * others as in p. */
ibrrt_params ibrrt_tuned_params(ibrrt_params p);
/* IBRRT_OK, or IBRRT_INVALID_ARGUMENT when a field is out of its range (IBRRT_NULL_POINTER). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_params_validate(const ibrrt_params* params);

/* ---- World ------------------------------------------------------------------------------- */

typedef struct ibrrt_world ibrrt_world; /* opaque: lives in the caller's buffer */

typedef enum ibrrt_robot_kind {
  IBRRT_ROBOT_POINT = 0,
  IBRRT_ROBOT_SPHERE = 1, /* a disc in 2D: radius */
  IBRRT_ROBOT_BOX = 2,    /* axis-aligned: size (full side lengths) */
  IBRRT_ROBOT_MAX_ENUM = 0x7fffffff
} ibrrt_robot_kind;

typedef struct ibrrt_robot {
  ibrrt_robot_kind kind;
  double radius;  /* sphere: > 0 */
  double size[3]; /* box: full side lengths > 0 (the first dim entries) */
} ibrrt_robot;

typedef struct ibrrt_world_def {
  int32_t dim;           /* 2 or 3 */
  int32_t max_obstacles; /* capacity, >= 0 */
  int32_t max_vertices;  /* capacity of the polytope vertex pool, >= 0 */
  double lo[3];          /* bounds of the robot's reference point (first dim entries), lo < hi */
  double hi[3];
  ibrrt_robot robot;
} ibrrt_world_def;

/* dim 2, no capacity, bounds [0, 1]^dim, a point robot: fill in what you need. */
ibrrt_world_def ibrrt_default_world_def(void);

/* Bytes a world buffer needs (a multiple of 16); 0 when dim is not 2 or 3 or a count is < 0. */
size_t ibrrt_world_bytes_required(int32_t dim, int32_t max_obstacles, int32_t max_vertices);

/* Makes a world in buffer (buffer_bytes >= ibrrt_world_bytes_required(...), aligned) and sets
 * *world to its handle (NULL on failure). A null pointer, a misaligned or short buffer, or a bad
 * dim or capacity leave the buffer untouched; past those checks whatever it held is gone, even
 * when the call fails (bad bounds or robot): a world that lived there is then destroyed and its
 * planners answer WORLD_CHANGED. Calling it again on a live world's buffer re-initialises it. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_init(void* buffer, size_t buffer_bytes,
                                                const ibrrt_world_def* def, ibrrt_world** world);
/* Ends the world's life (its planners answer WORLD_CHANGED); the buffer may then be reused. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_destroy(ibrrt_world* world);

/* Obstacles are closed convex sets: touching is a collision. Each call copies its input and
 * returns INVALID_ARGUMENT (non-finite, non-positive size), CAPACITY_EXCEEDED (full) or
 * WORLD_NOT_FINALIZED (after finalize); points have the world's dimension. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_add_box(ibrrt_world* world, const double* center,
                                                   const double* size);
/* rotation: dim x dim, row-major (rotation[i * dim + j] is row i, column j); its columns are
 * the box's axes in the world frame; it must be orthonormal with determinant 1. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_add_oriented_box(ibrrt_world* world,
                                                            const double* center,
                                                            const double* size,
                                                            const double* rotation);
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_add_sphere(ibrrt_world* world, const double* center,
                                                      double radius);
/* The segment a-b swept by a ball of the radius. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_add_capsule(ibrrt_world* world, const double* a,
                                                       const double* b, double radius);
/* The convex hull of count points (vertices: count * dim doubles, count >= dim + 1), copied
 * into the world's vertex pool. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_add_polytope(ibrrt_world* world, const double* vertices,
                                                        int32_t count);
/* 3D only (INVALID_ARGUMENT in 2D): a solid cylinder of the full height and radius, centred on
 * center, along axis (unit length to 1e-4). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_add_cylinder(ibrrt_world* world, const double* center,
                                                        const double* axis, double height,
                                                        double radius);
/* libccd's iteration cap (>= 1, default 100); before finalize only. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_set_ccd_max_iterations(ibrrt_world* world,
                                                                  uint32_t iterations);
/* Builds the broadphase; the world is read-only afterwards and planners may use it. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_finalize(ibrrt_world* world);

/* Queries on a finalized world (WORLD_NOT_FINALIZED before): the robot at x is in bounds and
 * touches no obstacle; the robot swept from a to b does neither. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_state_free(const ibrrt_world* world, const double* x,
                                                      bool* is_free);
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_motion_free(const ibrrt_world* world, const double* a,
                                                       const double* b, bool* is_free);
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_dim(const ibrrt_world* world, int32_t* dim);
IBRRT_C_NODISCARD ibrrt_status ibrrt_world_obstacle_count(const ibrrt_world* world, int32_t* count);

/* ---- Planners ---------------------------------------------------------------------------- */

typedef struct ibrrt_planner ibrrt_planner; /* opaque: lives in the caller's buffer */

/* The values of ibrrt::PlannerKind. */
typedef enum ibrrt_planner_kind {
  IBRRT_PLANNER_RRT_STAR = 0,
  IBRRT_PLANNER_B_RRT_STAR = 1,
  IBRRT_PLANNER_IB_RRT_STAR = 2,
  IBRRT_PLANNER_BIRRT = 3,
  IBRRT_PLANNER_MAX_ENUM = 0x7fffffff
} ibrrt_planner_kind;

/* Work done by one iteration (mirror ibrrt::IterationCounters, field for field). */
typedef struct ibrrt_counters {
  uint32_t samples;
  uint32_t state_checks;
  uint32_t motion_checks;
  uint32_t narrowphase;
  uint32_t hash_cells;
  uint32_t hash_nodes;
  uint32_t near_entries;
  uint32_t inserted;
  uint32_t rewired;
  uint32_t propagation_steps;
  uint32_t child_list_steps;
  uint32_t connections;
  uint32_t hash_rebuild_nodes;
  uint32_t rewires_deferred;
  uint32_t inserted_goal_tree;
  uint32_t removal_steps;
  uint32_t removed;
  uint32_t unlink_steps;
  uint32_t path_bias_steps;
  uint32_t path_opt_checks;
  uint32_t path_opt_vertices;
  uint32_t path_opt_walk;
} ibrrt_counters;

/* Where a run stands. */
typedef struct ibrrt_progress {
  int64_t iterations;
  int32_t node_count; /* nodes in use, both trees */
  int32_t max_nodes;
  bool has_solution;
  bool budget_reached;              /* the node budget has bound at some point */
  double best_cost;                 /* INFINITY without a solution */
  int64_t first_solution_iteration; /* -1 without one */
  double first_solution_cost;       /* INFINITY without one */
} ibrrt_progress;

/* Bytes a planner buffer needs (a multiple of 16): a function of kind, dim and params alone;
 * 0 for an unknown kind, a dim not 2 or 3, null or invalid params. */
size_t ibrrt_planner_bytes_required(ibrrt_planner_kind kind, int32_t dim,
                                    const ibrrt_params* params);

/* Makes a planner in buffer for a finalized world, seeds its trees at start and goal (points of
 * the world's dimension) and sets *planner to its handle (NULL on failure). A null pointer, a
 * misaligned or short buffer, an invalid world handle, kind or params leave the buffer
 * untouched (INVALID_ARGUMENT for kind and params, STORAGE_*); past those checks whatever it
 * held is gone, even when the call fails (WORLD_NOT_FINALIZED; INVALID_START / INVALID_GOAL:
 * out of bounds, blocked, NaN). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_init(void* buffer, size_t buffer_bytes,
                                                  ibrrt_planner_kind kind,
                                                  const ibrrt_params* params,
                                                  const ibrrt_world* world, const double* start,
                                                  const double* goal, ibrrt_planner** planner);
/* Initialises a live planner again, in its own buffer and of its own kind, on world (this one or
 * another of the same dimension: INVALID_ARGUMENT otherwise). On failure nothing changes: the
 * planner keeps its tree, world and parameters. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_reinit(ibrrt_planner* planner,
                                                    const ibrrt_params* params,
                                                    const ibrrt_world* world, const double* start,
                                                    const double* goal);
/* Ends the planner's life; the buffer may then be reused. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_destroy(ibrrt_planner* planner);

/* One iteration: OK, NODE_BUDGET_REACHED (nothing done), NOT_INITIALIZED or WORLD_CHANGED. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_step(ibrrt_planner* planner);
/* iterations more iterations (fewer if the budget ends the run first; INT64_MAX: until it
 * does): SOLVED, NO_SOLUTION_YET, NODE_BUDGET_REACHED, or an error (INVALID_ARGUMENT for a
 * negative count, NOT_INITIALIZED, WORLD_CHANGED). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_solve(ibrrt_planner* planner, int64_t iterations);

/* The cost (length) of the best path; *cost is INFINITY without one. OK, or NOT_INITIALIZED /
 * WORLD_CHANGED (then *cost is INFINITY too). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_best_cost(const ibrrt_planner* planner, double* cost);
/* The best path, start first and goal last, into points (capacity points of dim doubles each).
 * *count is set to the path's number of points whenever there is a path, and the points are
 * written when it is <= capacity: OK, or BUFFER_TOO_SMALL (points may then be NULL, with
 * capacity 0, to ask for the size; NULL with a capacity that suffices is NULL_POINTER, a negative
 * capacity INVALID_ARGUMENT). NO_SOLUTION_YET (*count 0), NOT_INITIALIZED, WORLD_CHANGED. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_best_path(const ibrrt_planner* planner, double* points,
                                                       int32_t capacity, int32_t* count);
/* Fills *progress; OK, or WORLD_CHANGED (filled, with no solution and an infinite cost). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_progress(const ibrrt_planner* planner,
                                                      ibrrt_progress* progress);
/* The counters of the last iteration (of init's direct-connection check before any step). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_last_iteration(const ibrrt_planner* planner,
                                                            ibrrt_counters* counters);
/* The planner's invariants (O(n), for tests), with every edge collision-checked when
 * check_edges: OK, INVALID_ARGUMENT when one fails, NOT_INITIALIZED, WORLD_CHANGED. */
IBRRT_C_NODISCARD ibrrt_status ibrrt_planner_check_invariants(const ibrrt_planner* planner,
                                                              bool check_edges);

/* ibrrt::work_bound: the most work one iteration of kind can do in the bounded mode, counter
 * by counter, for these params on this world (UINT32_MAX for a counter whose cap is 0). */
IBRRT_C_NODISCARD ibrrt_status ibrrt_work_bound(ibrrt_planner_kind kind, const ibrrt_params* params,
                                                const ibrrt_world* world, ibrrt_counters* bound);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* IBRRT_IBRRT_H */
