// Compiled by tests/misuse.cmake (misuse_nodiscard): with PROBE unset every Status is used and
// the file compiles under -Werror; with PROBE=n the n-th way of dropping a result is compiled
// and must be refused (GCC and clang: "ignoring return value").
#include "ibrrt/ibrrt.hpp"

// A user's own function returning Status: [[nodiscard]] comes with the type.
ibrrt::Status user_step(ibrrt::IbRrtStar<2>& planner) { return planner.step(); }

int probe(ibrrt::IbRrtStar<2>& planner, ibrrt::World<2>& world, const ibrrt::Params& params) {
#if PROBE == 1
  user_step(planner);
#elif PROBE == 2
  planner.check_invariants(true);
#elif PROBE == 3
  ibrrt::solve(planner, 10);
#elif PROBE == 4
  world.set_ccd_max_iterations(10);
#elif PROBE == 5
  ibrrt::validate(params);
#elif PROBE == 6
  // A double narrowed into a float Scalar argument at the call site: -Wfloat-conversion sees it.
  (void)world.add_sphere(ibrrt::Vec<2>::Zero(), 0.1);
#endif
  int used = 0;
  used += user_step(planner) == ibrrt::Status::ok;
  used += planner.check_invariants(true).status == ibrrt::Status::ok;
  used += ibrrt::solve(planner, 10) == ibrrt::Status::solved;
  used += world.set_ccd_max_iterations(10) == ibrrt::Status::ok;
  used += ibrrt::validate(params) == ibrrt::Status::ok;
  (void)world.add_sphere(ibrrt::Vec<2>::Zero(), 0.1f);  // ignored on purpose: a probe of the flags
  return used;
}
