/* The C API from C (C11, -Wall -Wextra -Werror -pedantic): every entry point, with good input
 * and with bad (null pointers, short and misaligned buffers, calls in the wrong order, stale
 * handles). tests/test_c_api.cpp holds the API against the C++ library it wraps. */
#include <math.h>
#include <stdalign.h>
#include <stdio.h>
#include <string.h>

#include "ibrrt/ibrrt.h"

static int failures = 0;
static int checks = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    ++checks;                                                                  \
    if (!(cond)) {                                                             \
      ++failures;                                                              \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

/* A status check that names what came back. */
#define CHECK_STATUS(call, want)                                                     \
  do {                                                                               \
    const ibrrt_status got_ = (call);                                                \
    ++checks;                                                                        \
    if (got_ != (want)) {                                                            \
      ++failures;                                                                    \
      fprintf(stderr, "%s:%d: %s gave %s, expected %s\n", __FILE__, __LINE__, #call, \
              ibrrt_status_to_string(got_), ibrrt_status_to_string(want));           \
    }                                                                                \
  } while (0)

/* Buffers: static, 16-byte aligned, large enough for every case below. */
static alignas(16) unsigned char world_buf[256 * 1024];
static alignas(16) unsigned char world_buf2[256 * 1024];
static alignas(16) unsigned char planner_buf[512 * 1024];
static alignas(16) unsigned char planner_buf2[512 * 1024];

static ibrrt_world_def square_def(void) {
  ibrrt_world_def def = ibrrt_default_world_def();
  def.dim = 2;
  def.max_obstacles = 8;
  def.max_vertices = 16;
  def.lo[0] = 0;
  def.lo[1] = 0;
  def.hi[0] = 10;
  def.hi[1] = 10;
  return def;
}

/* [0, 10]^2 with a wall across the line from (1, 5) to (9, 5) unless open. */
static ibrrt_world* make_world(unsigned char* buf, int wall) {
  const ibrrt_world_def def = square_def();
  ibrrt_world* w = NULL;
  CHECK_STATUS(ibrrt_world_init(buf, sizeof world_buf, &def, &w), IBRRT_OK);
  if (w == NULL) return NULL;
  if (wall) {
    const double c[2] = {5, 5}, s[2] = {1, 6};
    CHECK_STATUS(ibrrt_world_add_box(w, c, s), IBRRT_OK);
  }
  CHECK_STATUS(ibrrt_world_finalize(w), IBRRT_OK);
  return w;
}

static ibrrt_params small_params(void) {
  ibrrt_params p = ibrrt_default_params();
  p.max_nodes = 2000;
  p.seed = 11;
  return p;
}

static const double kStart[2] = {1, 5};
static const double kGoal[2] = {9, 5};

static void test_statuses(void) {
  CHECK(strcmp(ibrrt_status_to_string(IBRRT_OK), "ok") == 0);
  CHECK(strcmp(ibrrt_status_to_string(IBRRT_INVALID_START), "invalid_start") == 0);
  CHECK(strcmp(ibrrt_status_to_string(IBRRT_WORLD_CHANGED), "world_changed") == 0);
  CHECK(strcmp(ibrrt_status_to_string(IBRRT_NULL_POINTER), "null_pointer") == 0);
  CHECK(strcmp(ibrrt_status_to_string(IBRRT_INVALID_HANDLE), "invalid_handle") == 0);
  CHECK(strcmp(ibrrt_status_to_string((ibrrt_status)99), "unknown") == 0);
  CHECK(strcmp(ibrrt_status_to_string((ibrrt_status)-1), "unknown") == 0);
  CHECK(ibrrt_scalar_size() == 4 || ibrrt_scalar_size() == 8);
}

static void test_params(void) {
  ibrrt_params p = ibrrt_default_params();
  CHECK(p.max_nodes == 100000 && p.max_neighbours == 128 && p.seed == 1);
  CHECK(isinf(p.max_edge_length) && p.gamma == 0 && p.path_bias_radius == 1);
  CHECK(p.sampling == IBRRT_SAMPLING_UNIFORM && p.budget_policy == IBRRT_BUDGET_STOP);
  CHECK(!p.prune && !p.path_opt && p.max_path_points == 1024);
  CHECK_STATUS(ibrrt_params_validate(&p), IBRRT_OK);
  CHECK_STATUS(ibrrt_params_validate(NULL), IBRRT_NULL_POINTER);

  p.gamma = 0.1; /* kept exactly by the transformations, which do not touch it */
  const ibrrt_params b = ibrrt_bounded_params(p);
  CHECK(b.max_neighbours == 32 && b.max_near_cells > 0 && b.max_motion_checks > 0);
  CHECK(b.gamma == 0.1 && b.max_nodes == p.max_nodes);
  const ibrrt_params t = ibrrt_tuned_params(p);
  CHECK(t.sampling == IBRRT_SAMPLING_INFORMED && t.prune &&
        t.budget_policy == IBRRT_BUDGET_RECYCLE);
  CHECK(t.path_bias == 0.5 && t.gamma == 0.1);
  CHECK_STATUS(ibrrt_params_validate(&b), IBRRT_OK);
  CHECK_STATUS(ibrrt_params_validate(&t), IBRRT_OK);

  ibrrt_params bad = ibrrt_default_params();
  bad.max_nodes = 1;
  CHECK_STATUS(ibrrt_params_validate(&bad), IBRRT_INVALID_ARGUMENT);
  bad = ibrrt_default_params();
  bad.gamma = NAN;
  CHECK_STATUS(ibrrt_params_validate(&bad), IBRRT_INVALID_ARGUMENT);
  bad = ibrrt_default_params();
  bad.path_bias = 1e300; /* beyond float: an infinity, refused */
  CHECK_STATUS(ibrrt_params_validate(&bad), IBRRT_INVALID_ARGUMENT);
  bad = ibrrt_default_params();
  bad.sampling = (ibrrt_sampling)7;
  CHECK_STATUS(ibrrt_params_validate(&bad), IBRRT_INVALID_ARGUMENT);
  CHECK(ibrrt_bounded_params(bad).sampling == (ibrrt_sampling)7); /* untouched field kept */
  bad = ibrrt_default_params();
  bad.budget_policy = (ibrrt_budget_policy)-3;
  CHECK_STATUS(ibrrt_params_validate(&bad), IBRRT_INVALID_ARGUMENT);
  CHECK(ibrrt_planner_bytes_required(IBRRT_PLANNER_BIRRT, 2, &bad) == 0);
}

static void test_world_init(void) {
  ibrrt_world_def def = square_def();
  ibrrt_world* w = (ibrrt_world*)&def; /* overwritten with NULL by every failing init */
  const size_t need = ibrrt_world_bytes_required(2, 8, 16);
  CHECK(need > 0 && need % IBRRT_STORAGE_ALIGNMENT == 0 && need <= sizeof world_buf);
  CHECK(ibrrt_world_bytes_required(4, 8, 16) == 0);
  CHECK(ibrrt_world_bytes_required(2, -1, 0) == 0);
  CHECK(ibrrt_world_bytes_required(3, 0, -1) == 0);
  CHECK(ibrrt_world_bytes_required(3, 0, 0) > 0);

  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_init(NULL, need, &def, &w), IBRRT_NULL_POINTER);
  CHECK(w == NULL);
  CHECK_STATUS(ibrrt_world_init(world_buf, need, NULL, &w), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_init(world_buf + 4, need, &def, &w), IBRRT_STORAGE_MISALIGNED);
  CHECK_STATUS(ibrrt_world_init(world_buf + 8, need, &def, &w), IBRRT_STORAGE_MISALIGNED);
  CHECK_STATUS(ibrrt_world_init(world_buf, need - 1, &def, &w), IBRRT_STORAGE_TOO_SMALL);
  CHECK_STATUS(ibrrt_world_init(world_buf, 0, &def, &w), IBRRT_STORAGE_TOO_SMALL);
  CHECK(w == NULL);

  def.dim = 1;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  def = square_def();
  def.max_obstacles = -1;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  def = square_def();
  def.hi[0] = 0; /* empty bounds */
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  def = square_def();
  def.lo[1] = NAN;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  def = square_def();
  def.robot.kind = IBRRT_ROBOT_SPHERE;
  def.robot.radius = 0;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  def.robot.kind = (ibrrt_robot_kind)9;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  def.robot.kind = IBRRT_ROBOT_BOX;
  def.robot.size[0] = 1;
  def.robot.size[1] = -1;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_INVALID_ARGUMENT);
  CHECK(w == NULL);

  /* A failed init leaves no world behind: the buffer's tag says so. */
  CHECK_STATUS(ibrrt_world_finalize((ibrrt_world*)(void*)world_buf), IBRRT_INVALID_HANDLE);

  def.robot.size[1] = 0.5;
  CHECK_STATUS(ibrrt_world_init(world_buf, need, &def, &w), IBRRT_OK);
  CHECK(w != NULL);
  int32_t dim = 0, count = -1;
  CHECK_STATUS(ibrrt_world_dim(w, &dim), IBRRT_OK);
  CHECK(dim == 2);
  CHECK_STATUS(ibrrt_world_obstacle_count(w, &count), IBRRT_OK);
  CHECK(count == 0);
  CHECK_STATUS(ibrrt_world_dim(w, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_dim(NULL, &dim), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_obstacle_count(w, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_destroy(w), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_destroy(w), IBRRT_INVALID_HANDLE);
  CHECK_STATUS(ibrrt_world_destroy(NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_dim(w, &dim), IBRRT_INVALID_HANDLE);
  CHECK_STATUS(ibrrt_world_dim((const ibrrt_world*)(const void*)(world_buf + 4), &dim),
               IBRRT_INVALID_HANDLE);
}

static void test_obstacles_2d(void) {
  const ibrrt_world_def def = square_def();
  ibrrt_world* w = NULL;
  CHECK_STATUS(ibrrt_world_init(world_buf, sizeof world_buf, &def, &w), IBRRT_OK);
  const double c[2] = {2, 2}, s[2] = {1, 1}, nan2[2] = {NAN, 1}, neg[2] = {1, -1};
  const double rot[4] = {0.6, -0.8, 0.8, 0.6}, skew[4] = {1, 0.5, 0, 1};
  const double a[2] = {6, 6}, b[2] = {7, 8};
  const double tri[6] = {3, 7, 4, 7, 3.5, 8}, big[34] = {0};
  const double axis[2] = {0, 1};

  CHECK_STATUS(ibrrt_world_add_box(NULL, c, s), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_box(w, NULL, s), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_box(w, c, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_box(w, nan2, s), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_box(w, c, neg), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_box(w, c, s), IBRRT_OK);

  CHECK_STATUS(ibrrt_world_add_oriented_box(w, c, s, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_oriented_box(w, c, s, skew), IBRRT_INVALID_ARGUMENT);
  const double oc[2] = {8, 2};
  CHECK_STATUS(ibrrt_world_add_oriented_box(w, oc, s, rot), IBRRT_OK);

  CHECK_STATUS(ibrrt_world_add_sphere(w, NULL, 1), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_sphere(w, c, 0), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_sphere(w, c, INFINITY), IBRRT_INVALID_ARGUMENT);
  const double sc[2] = {2, 8};
  CHECK_STATUS(ibrrt_world_add_sphere(w, sc, 0.5), IBRRT_OK);

  CHECK_STATUS(ibrrt_world_add_capsule(w, a, NULL, 1), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_capsule(w, a, b, -1), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_capsule(w, a, b, 0.25), IBRRT_OK);

  CHECK_STATUS(ibrrt_world_add_polytope(w, NULL, 3), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_polytope(w, tri, 2), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_polytope(w, big, 17), IBRRT_CAPACITY_EXCEEDED); /* 16 vertices */
  CHECK_STATUS(ibrrt_world_add_polytope(w, tri, 3), IBRRT_OK);

  CHECK_STATUS(ibrrt_world_add_cylinder(w, c, axis, 1, 1), IBRRT_INVALID_ARGUMENT); /* 2D */
  CHECK_STATUS(ibrrt_world_set_ccd_max_iterations(w, 0), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_set_ccd_max_iterations(NULL, 50), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_set_ccd_max_iterations(w, 50), IBRRT_OK);

  /* Fill to capacity (8): 5 so far. */
  const double f1[2] = {9, 9}, f2[2] = {9, 7}, f3[2] = {1, 9}, small[2] = {0.2, 0.2};
  CHECK_STATUS(ibrrt_world_add_box(w, f1, small), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_box(w, f2, small), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_box(w, f3, small), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_box(w, f3, small), IBRRT_CAPACITY_EXCEEDED);

  bool is_free = true;
  const double x[2] = {5, 5};
  CHECK_STATUS(ibrrt_world_state_free(w, x, &is_free), IBRRT_WORLD_NOT_FINALIZED);
  CHECK(!is_free);
  CHECK_STATUS(ibrrt_world_motion_free(w, x, x, &is_free), IBRRT_WORLD_NOT_FINALIZED);
  CHECK_STATUS(ibrrt_world_finalize(NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_finalize(w), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_box(w, c, s), IBRRT_WORLD_NOT_FINALIZED); /* closed */
  CHECK_STATUS(ibrrt_world_add_polytope(w, tri, 3), IBRRT_WORLD_NOT_FINALIZED);
  CHECK_STATUS(ibrrt_world_set_ccd_max_iterations(w, 50), IBRRT_WORLD_NOT_FINALIZED);
  int32_t count = 0;
  CHECK_STATUS(ibrrt_world_obstacle_count(w, &count), IBRRT_OK);
  CHECK(count == 8);

  CHECK_STATUS(ibrrt_world_state_free(w, x, &is_free), IBRRT_OK);
  CHECK(is_free);
  CHECK_STATUS(ibrrt_world_state_free(w, c, &is_free), IBRRT_OK);
  CHECK(!is_free); /* inside the box */
  const double in_tri[2] = {3.5, 7.4}, in_capsule[2] = {6.5, 7}, in_obox[2] = {8, 2};
  CHECK_STATUS(ibrrt_world_state_free(w, in_tri, &is_free), IBRRT_OK);
  CHECK(!is_free);
  CHECK_STATUS(ibrrt_world_state_free(w, in_capsule, &is_free), IBRRT_OK);
  CHECK(!is_free);
  CHECK_STATUS(ibrrt_world_state_free(w, in_obox, &is_free), IBRRT_OK);
  CHECK(!is_free);
  const double out[2] = {11, 5};
  CHECK_STATUS(ibrrt_world_state_free(w, out, &is_free), IBRRT_OK);
  CHECK(!is_free); /* out of bounds */
  const double p0[2] = {0.5, 2}, p1[2] = {3.5, 2}, p2[2] = {0.5, 0.5};
  CHECK_STATUS(ibrrt_world_motion_free(w, p0, p1, &is_free), IBRRT_OK);
  CHECK(!is_free); /* through the box */
  CHECK_STATUS(ibrrt_world_motion_free(w, p0, p2, &is_free), IBRRT_OK);
  CHECK(is_free);
  CHECK_STATUS(ibrrt_world_state_free(NULL, x, &is_free), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_state_free(w, NULL, &is_free), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_state_free(w, x, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_motion_free(w, x, NULL, &is_free), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_motion_free(w, x, x, NULL), IBRRT_NULL_POINTER);
}

static void test_obstacles_3d(void) {
  ibrrt_world_def def = ibrrt_default_world_def();
  def.dim = 3;
  def.max_obstacles = 6;
  def.max_vertices = 4;
  for (int k = 0; k < 3; ++k) {
    def.lo[k] = 0;
    def.hi[k] = 10;
  }
  def.robot.kind = IBRRT_ROBOT_SPHERE;
  def.robot.radius = 0.25;
  ibrrt_world* w = NULL;
  CHECK(ibrrt_world_bytes_required(3, 6, 4) <= sizeof world_buf2);
  CHECK_STATUS(ibrrt_world_init(world_buf2, sizeof world_buf2, &def, &w), IBRRT_OK);
  const double c[3] = {5, 5, 5}, s[3] = {1, 1, 1}, axis[3] = {0, 0, 1}, bad_axis[3] = {0, 0, 2};
  const double rot[9] = {1, 0, 0, 0, 0, -1, 0, 1, 0};
  const double a[3] = {2, 2, 2}, b[3] = {2, 2, 4};
  const double tet[12] = {7, 7, 7, 8, 7, 7, 7, 8, 7, 7, 7, 8};
  const double cyl[3] = {8, 2, 5}, ob[3] = {2, 8, 5};
  CHECK_STATUS(ibrrt_world_add_box(w, c, s), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_oriented_box(w, ob, s, rot), IBRRT_OK);
  const double sp[3] = {5, 5, 8};
  CHECK_STATUS(ibrrt_world_add_sphere(w, sp, 1), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_capsule(w, a, b, 0.5), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_polytope(w, tet, 3), IBRRT_INVALID_ARGUMENT); /* < dim + 1 */
  CHECK_STATUS(ibrrt_world_add_polytope(w, tet, 4), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_cylinder(w, cyl, NULL, 2, 1), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_world_add_cylinder(w, cyl, bad_axis, 2, 1), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_cylinder(w, cyl, axis, 0, 1), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_world_add_cylinder(w, cyl, axis, 2, 1), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_add_cylinder(w, cyl, axis, 2, 1), IBRRT_CAPACITY_EXCEEDED);
  CHECK_STATUS(ibrrt_world_finalize(w), IBRRT_OK);
  bool is_free = true;
  CHECK_STATUS(ibrrt_world_state_free(w, cyl, &is_free), IBRRT_OK);
  CHECK(!is_free);
  const double near_cyl[3] = {8, 3.1, 5}; /* 1.1 from the axis: the 0.25 robot touches */
  CHECK_STATUS(ibrrt_world_state_free(w, near_cyl, &is_free), IBRRT_OK);
  CHECK(!is_free);
  const double clear[3] = {8, 3.5, 5};
  CHECK_STATUS(ibrrt_world_state_free(w, clear, &is_free), IBRRT_OK);
  CHECK(is_free);
  const double in_tet[3] = {7.2, 7.2, 7.2};
  CHECK_STATUS(ibrrt_world_state_free(w, in_tet, &is_free), IBRRT_OK);
  CHECK(!is_free);

  /* Every planner in 3D finds a path around the box. */
  const double start[3] = {5, 5, 1}, goal[3] = {5, 5, 3.5};
  const double s2[3] = {1, 1, 1}, g2[3] = {9, 9, 9};
  for (int k = IBRRT_PLANNER_RRT_STAR; k <= IBRRT_PLANNER_BIRRT; ++k) {
    ibrrt_params p = ibrrt_default_params();
    p.max_nodes = 3000;
    p.seed = 3;
    ibrrt_planner* pl = NULL;
    CHECK(ibrrt_planner_bytes_required((ibrrt_planner_kind)k, 3, &p) <= sizeof planner_buf);
    CHECK_STATUS(ibrrt_planner_init(planner_buf, sizeof planner_buf, (ibrrt_planner_kind)k, &p, w,
                                    start, goal, &pl),
                 IBRRT_OK);
    CHECK_STATUS(ibrrt_planner_reinit(pl, &p, w, s2, g2), IBRRT_OK);
    CHECK_STATUS(ibrrt_planner_solve(pl, 3000), IBRRT_SOLVED);
    double points[3 * 256];
    int32_t n = 0;
    CHECK_STATUS(ibrrt_planner_best_path(pl, points, 256, &n), IBRRT_OK);
    CHECK(n >= 2 && points[0] == 1 && points[3 * (n - 1) + 2] == 9);
    for (int32_t i = 0; i + 1 < n; ++i) {
      CHECK_STATUS(ibrrt_world_motion_free(w, points + 3 * i, points + 3 * (i + 1), &is_free),
                   IBRRT_OK);
      CHECK(is_free);
    }
    CHECK_STATUS(ibrrt_planner_check_invariants(pl, true), IBRRT_OK);
    CHECK_STATUS(ibrrt_planner_destroy(pl), IBRRT_OK);
  }
}

static void test_planner_init(void) {
  ibrrt_world* w = make_world(world_buf, 1);
  ibrrt_params p = small_params();
  ibrrt_planner* pl = (ibrrt_planner*)&p;
  const size_t need = ibrrt_planner_bytes_required(IBRRT_PLANNER_IB_RRT_STAR, 2, &p);
  CHECK(need > 0 && need % IBRRT_STORAGE_ALIGNMENT == 0 && need <= sizeof planner_buf);
  CHECK(ibrrt_planner_bytes_required(IBRRT_PLANNER_IB_RRT_STAR, 2, NULL) == 0);
  CHECK(ibrrt_planner_bytes_required((ibrrt_planner_kind)4, 2, &p) == 0);
  CHECK(ibrrt_planner_bytes_required(IBRRT_PLANNER_IB_RRT_STAR, 5, &p) == 0);
  CHECK(ibrrt_planner_bytes_required(IBRRT_PLANNER_IB_RRT_STAR, 3, &p) > 0);

  const ibrrt_planner_kind k = IBRRT_PLANNER_IB_RRT_STAR;
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, kStart, kGoal, NULL),
               IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_init(NULL, need, k, &p, w, kStart, kGoal, &pl), IBRRT_NULL_POINTER);
  CHECK(pl == NULL);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, NULL, w, kStart, kGoal, &pl),
               IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, NULL, kStart, kGoal, &pl),
               IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, NULL, kGoal, &pl),
               IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, kStart, NULL, &pl),
               IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_init(planner_buf + 4, need, k, &p, w, kStart, kGoal, &pl),
               IBRRT_STORAGE_MISALIGNED);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need - 1, k, &p, w, kStart, kGoal, &pl),
               IBRRT_STORAGE_TOO_SMALL);
  CHECK_STATUS(
      ibrrt_planner_init(planner_buf, need, (ibrrt_planner_kind)9, &p, w, kStart, kGoal, &pl),
      IBRRT_INVALID_ARGUMENT);
  ibrrt_params bad = p;
  bad.max_neighbours = 0;
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &bad, w, kStart, kGoal, &pl),
               IBRRT_INVALID_ARGUMENT);
  const double blocked[2] = {5, 5}, outside[2] = {-1, 5}, nan2[2] = {NAN, 5};
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, blocked, kGoal, &pl),
               IBRRT_INVALID_START);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, nan2, kGoal, &pl),
               IBRRT_INVALID_START);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, kStart, outside, &pl),
               IBRRT_INVALID_GOAL);
  CHECK(pl == NULL);
  /* A world handle that is not one (a planner's buffer, a misaligned pointer). */
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, (const ibrrt_world*)(void*)planner_buf2,
                                  kStart, kGoal, &pl),
               IBRRT_INVALID_HANDLE);
  /* Wrong order: a world not finalized yet. */
  const ibrrt_world_def def = square_def();
  ibrrt_world* open = NULL;
  CHECK_STATUS(ibrrt_world_init(world_buf2, sizeof world_buf2, &def, &open), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, open, kStart, kGoal, &pl),
               IBRRT_WORLD_NOT_FINALIZED);
  CHECK(pl == NULL);
  /* A failed init leaves no planner behind. */
  ibrrt_planner* stale = (ibrrt_planner*)(void*)planner_buf;
  CHECK_STATUS(ibrrt_planner_step(stale), IBRRT_INVALID_HANDLE);

  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &p, w, kStart, kGoal, &pl), IBRRT_OK);
  CHECK(pl != NULL);
  /* Init calls refused on their arguments leave a live planner's and world's buffers alone. */
  ibrrt_planner* refused = NULL;
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need - 1, k, &p, w, kStart, kGoal, &refused),
               IBRRT_STORAGE_TOO_SMALL);
  CHECK_STATUS(ibrrt_planner_init(planner_buf, need, k, &bad, w, kStart, kGoal, &refused),
               IBRRT_INVALID_ARGUMENT);
  ibrrt_world* refused_world = NULL;
  CHECK_STATUS(ibrrt_world_init(world_buf, 16, &def, &refused_world), IBRRT_STORAGE_TOO_SMALL);
  CHECK(refused == NULL && refused_world == NULL);
  CHECK_STATUS(ibrrt_planner_check_invariants(pl, true), IBRRT_OK);
  bool is_free = false;
  CHECK_STATUS(ibrrt_world_state_free(w, kStart, &is_free), IBRRT_OK);
  CHECK(is_free);
  /* Queries before any step: no path yet; init's direct check counted one motion check. */
  ibrrt_counters counters;
  CHECK_STATUS(ibrrt_planner_last_iteration(pl, &counters), IBRRT_OK);
  CHECK(counters.motion_checks == 1);
  CHECK_STATUS(ibrrt_planner_last_iteration(pl, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_last_iteration(NULL, &counters), IBRRT_NULL_POINTER);
  double cost = 0;
  CHECK_STATUS(ibrrt_planner_best_cost(pl, &cost), IBRRT_OK);
  CHECK(isinf(cost));
  int32_t n = 7;
  double points[2 * 512];
  CHECK_STATUS(ibrrt_planner_best_path(pl, points, 512, &n), IBRRT_NO_SOLUTION_YET);
  CHECK(n == 0);

  /* reinit: bad input changes nothing, another world of another dimension is refused. */
  CHECK_STATUS(ibrrt_planner_solve(pl, 5000), IBRRT_SOLVED);
  ibrrt_progress before, after;
  CHECK_STATUS(ibrrt_planner_progress(pl, &before), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_reinit(pl, &p, w, nan2, kGoal), IBRRT_INVALID_START);
  CHECK_STATUS(ibrrt_planner_reinit(pl, &bad, w, kStart, kGoal), IBRRT_INVALID_ARGUMENT);
  CHECK_STATUS(ibrrt_planner_reinit(pl, &p, open, kStart, kGoal), IBRRT_WORLD_NOT_FINALIZED);
  CHECK_STATUS(ibrrt_planner_reinit(pl, NULL, w, kStart, kGoal), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_planner_reinit(NULL, &p, w, kStart, kGoal), IBRRT_NULL_POINTER);
  ibrrt_params huge = p;
  huge.max_nodes = 1000000; /* more than the buffer holds */
  CHECK_STATUS(ibrrt_planner_reinit(pl, &huge, w, kStart, kGoal), IBRRT_STORAGE_TOO_SMALL);
  CHECK_STATUS(ibrrt_planner_progress(pl, &after), IBRRT_OK);
  CHECK(after.iterations == before.iterations && after.node_count == before.node_count);
  CHECK(after.has_solution && after.best_cost == before.best_cost);
  CHECK_STATUS(ibrrt_world_destroy(open), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_destroy(pl), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_destroy(pl), IBRRT_INVALID_HANDLE);
  CHECK_STATUS(ibrrt_planner_destroy(NULL), IBRRT_NULL_POINTER);
}

static void test_planning_2d(void) {
  ibrrt_world* w = make_world(world_buf, 1);
  for (int k = IBRRT_PLANNER_RRT_STAR; k <= IBRRT_PLANNER_BIRRT; ++k) {
    const ibrrt_planner_kind kind = (ibrrt_planner_kind)k;
    for (int variant = 0; variant < 3; ++variant) {
      ibrrt_params p = small_params();
      if (variant == 1) p = ibrrt_bounded_params(p);
      if (variant == 2) {
        p = ibrrt_tuned_params(p);
        p.path_opt = true;
      }
      ibrrt_planner* pl = NULL;
      CHECK_STATUS(
          ibrrt_planner_init(planner_buf, sizeof planner_buf, kind, &p, w, kStart, kGoal, &pl),
          IBRRT_OK);
      if (pl == NULL) continue;
      ibrrt_counters bound;
      CHECK_STATUS(ibrrt_work_bound(kind, &p, w, &bound), IBRRT_OK);
      for (int i = 0; i < 50; ++i) {
        CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_OK);
        ibrrt_counters c;
        CHECK_STATUS(ibrrt_planner_last_iteration(pl, &c), IBRRT_OK);
        if (variant == 1) {
          CHECK(c.motion_checks <= bound.motion_checks && c.hash_cells <= bound.hash_cells);
          CHECK(c.near_entries <= bound.near_entries && c.inserted <= bound.inserted);
        }
      }
      const ibrrt_status solved = ibrrt_planner_solve(pl, 20000);
      CHECK_STATUS(solved, IBRRT_SOLVED);
      ibrrt_progress pr;
      CHECK_STATUS(ibrrt_planner_progress(pl, &pr), IBRRT_OK);
      CHECK(pr.has_solution && pr.iterations > 50 && pr.node_count <= pr.max_nodes);
      CHECK(pr.max_nodes == 2000 && pr.first_solution_iteration >= 0);
      CHECK(pr.best_cost <= pr.first_solution_cost);
      double cost = 0;
      CHECK_STATUS(ibrrt_planner_best_cost(pl, &cost), IBRRT_OK);
      CHECK(cost == pr.best_cost && cost > 8 && cost < 20);
      CHECK_STATUS(ibrrt_planner_best_cost(pl, NULL), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_best_cost(NULL, &cost), IBRRT_NULL_POINTER);

      /* Path: the size query, a short buffer, the real thing. */
      int32_t n = -1;
      CHECK_STATUS(ibrrt_planner_best_path(pl, NULL, 0, &n), IBRRT_BUFFER_TOO_SMALL);
      CHECK(n >= 2);
      const int32_t size = n;
      double points[2 * 2048];
      CHECK_STATUS(ibrrt_planner_best_path(pl, points, size - 1, &n), IBRRT_BUFFER_TOO_SMALL);
      CHECK(n == size);
      CHECK_STATUS(ibrrt_planner_best_path(pl, NULL, size, &n), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_best_path(pl, points, -1, &n), IBRRT_INVALID_ARGUMENT);
      CHECK_STATUS(ibrrt_planner_best_path(pl, points, 2048, NULL), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_best_path(pl, points, 2048, &n), IBRRT_OK);
      CHECK(n == size);
      CHECK(points[0] == 1 && points[1] == 5 && points[2 * n - 2] == 9 && points[2 * n - 1] == 5);
      double length = 0;
      for (int32_t i = 0; i + 1 < n; ++i) {
        bool is_free = false;
        CHECK_STATUS(ibrrt_world_motion_free(w, points + 2 * i, points + 2 * i + 2, &is_free),
                     IBRRT_OK);
        CHECK(is_free);
        length += hypot(points[2 * i + 2] - points[2 * i], points[2 * i + 3] - points[2 * i + 1]);
      }
      CHECK(fabs(length - cost) <= 1e-4 * cost);
      CHECK_STATUS(ibrrt_planner_check_invariants(pl, true), IBRRT_OK);
      CHECK_STATUS(ibrrt_planner_check_invariants(NULL, true), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_solve(pl, -1), IBRRT_INVALID_ARGUMENT);
      CHECK_STATUS(ibrrt_planner_solve(NULL, 1), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_step(NULL), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_progress(pl, NULL), IBRRT_NULL_POINTER);
      CHECK_STATUS(ibrrt_planner_destroy(pl), IBRRT_OK);
      CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_INVALID_HANDLE);
      CHECK_STATUS(ibrrt_planner_best_path(pl, points, 2048, &n), IBRRT_INVALID_HANDLE);
      CHECK(n == 0);
    }
  }
  ibrrt_params p = small_params();
  ibrrt_counters bound;
  CHECK_STATUS(ibrrt_work_bound(IBRRT_PLANNER_BIRRT, NULL, w, &bound), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_work_bound(IBRRT_PLANNER_BIRRT, &p, NULL, &bound), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_work_bound(IBRRT_PLANNER_BIRRT, &p, w, NULL), IBRRT_NULL_POINTER);
  CHECK_STATUS(ibrrt_work_bound((ibrrt_planner_kind)-1, &p, w, &bound), IBRRT_INVALID_ARGUMENT);
  p.max_nodes = 0;
  CHECK_STATUS(ibrrt_work_bound(IBRRT_PLANNER_BIRRT, &p, w, &bound), IBRRT_INVALID_ARGUMENT);
  /* The node budget: a planner with 2 nodes cannot grow. */
  p = small_params();
  p.max_nodes = 2;
  ibrrt_planner* pl = NULL;
  CHECK_STATUS(ibrrt_planner_init(planner_buf, sizeof planner_buf, IBRRT_PLANNER_B_RRT_STAR, &p, w,
                                  kStart, kGoal, &pl),
               IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_NODE_BUDGET_REACHED);
  CHECK_STATUS(ibrrt_planner_solve(pl, 10), IBRRT_NODE_BUDGET_REACHED);
  CHECK_STATUS(ibrrt_planner_destroy(pl), IBRRT_OK);
}

/* The world changes under a live planner: every call says so, until init again. */
static void test_world_changed(void) {
  ibrrt_world* w = make_world(world_buf, 0);
  ibrrt_params p = small_params();
  ibrrt_planner* pl = NULL;
  CHECK_STATUS(ibrrt_planner_init(planner_buf, sizeof planner_buf, IBRRT_PLANNER_RRT_STAR, &p, w,
                                  kStart, kGoal, &pl),
               IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_solve(pl, 10), IBRRT_SOLVED); /* the straight line */
  double cost = 0;
  CHECK_STATUS(ibrrt_planner_best_cost(pl, &cost), IBRRT_OK);
  CHECK(cost == 8);

  /* Rebuilt the same way: the same world, the planner goes on. */
  ibrrt_world* same = make_world(world_buf, 0);
  CHECK(same == w);
  CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_OK);

  /* Rebuilt with a wall across the old path. */
  w = make_world(world_buf, 1);
  CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_WORLD_CHANGED);
  CHECK_STATUS(ibrrt_planner_solve(pl, 10), IBRRT_WORLD_CHANGED);
  CHECK_STATUS(ibrrt_planner_best_cost(pl, &cost), IBRRT_WORLD_CHANGED);
  CHECK(isinf(cost));
  int32_t n = 5;
  double points[2 * 64];
  CHECK_STATUS(ibrrt_planner_best_path(pl, points, 64, &n), IBRRT_WORLD_CHANGED);
  CHECK(n == 0);
  ibrrt_progress pr;
  CHECK_STATUS(ibrrt_planner_progress(pl, &pr), IBRRT_WORLD_CHANGED);
  CHECK(!pr.has_solution && isinf(pr.best_cost));
  CHECK_STATUS(ibrrt_planner_check_invariants(pl, false), IBRRT_WORLD_CHANGED);
  CHECK_STATUS(ibrrt_planner_reinit(pl, &p, w, kStart, kGoal), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_solve(pl, 20000), IBRRT_SOLVED);
  CHECK_STATUS(ibrrt_planner_best_cost(pl, &cost), IBRRT_OK);
  CHECK(cost > 8);

  /* Destroyed: the same. */
  CHECK_STATUS(ibrrt_world_destroy(w), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_WORLD_CHANGED);
  CHECK_STATUS(ibrrt_planner_best_path(pl, points, 64, &n), IBRRT_WORLD_CHANGED);
  /* Its buffer reused for a planner: still not a world. */
  ibrrt_planner* other = NULL;
  ibrrt_world* w2 = make_world(world_buf2, 0);
  CHECK_STATUS(ibrrt_planner_init(world_buf, sizeof world_buf, IBRRT_PLANNER_BIRRT, &p, w2, kStart,
                                  kGoal, &other),
               IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_WORLD_CHANGED);
  CHECK_STATUS(ibrrt_world_finalize((ibrrt_world*)(void*)world_buf), IBRRT_INVALID_HANDLE);
  CHECK_STATUS(ibrrt_planner_step(other), IBRRT_OK);
  /* A planner handle is not a world handle, and the reverse. */
  CHECK_STATUS(ibrrt_planner_step((ibrrt_planner*)(void*)w2), IBRRT_INVALID_HANDLE);
  bool is_free = false;
  CHECK_STATUS(ibrrt_world_state_free((const ibrrt_world*)(void*)other, kStart, &is_free),
               IBRRT_INVALID_HANDLE);
  /* A planner made anew over a live one replaces it: the old handle names the new planner. */
  ibrrt_planner* again = NULL;
  CHECK_STATUS(ibrrt_planner_init(planner_buf, sizeof planner_buf, IBRRT_PLANNER_IB_RRT_STAR, &p,
                                  w2, kStart, kGoal, &again),
               IBRRT_OK);
  CHECK(again == pl);
  CHECK_STATUS(ibrrt_planner_step(pl), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_destroy(again), IBRRT_OK);
  CHECK_STATUS(ibrrt_planner_destroy(other), IBRRT_OK);
  CHECK_STATUS(ibrrt_world_destroy(w2), IBRRT_OK);
}

int main(void) {
  test_statuses();
  test_params();
  test_world_init();
  test_obstacles_2d();
  test_obstacles_3d();
  test_planner_init();
  test_planning_2d();
  test_world_changed();
  printf("c_api_c11: %d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
