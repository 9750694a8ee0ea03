// Test support: every work counter of one iteration, by name, so that a check over all of them
// (an iteration within work_bound(), say) cannot leave one out.
#pragma once

#include <cstdint>

#include "ibrrt/planner.hpp"

namespace ibrrt::test {

// f(name, &IterationCounters::field) for each field, in the struct's order.
template <class F>
void for_each_counter(F&& f) {
  using C = IterationCounters;
  f("samples", &C::samples);
  f("state_checks", &C::state_checks);
  f("motion_checks", &C::motion_checks);
  f("narrowphase", &C::narrowphase);
  f("hash_cells", &C::hash_cells);
  f("hash_nodes", &C::hash_nodes);
  f("near_entries", &C::near_entries);
  f("inserted", &C::inserted);
  f("rewired", &C::rewired);
  f("propagation_steps", &C::propagation_steps);
  f("child_list_steps", &C::child_list_steps);
  f("connections", &C::connections);
  f("hash_rebuild_nodes", &C::hash_rebuild_nodes);
  f("rewires_deferred", &C::rewires_deferred);
  f("inserted_goal_tree", &C::inserted_goal_tree);
  f("removal_steps", &C::removal_steps);
  f("removed", &C::removed);
  f("unlink_steps", &C::unlink_steps);
  f("path_bias_steps", &C::path_bias_steps);
  f("path_opt_checks", &C::path_opt_checks);
  f("path_opt_vertices", &C::path_opt_vertices);
  f("path_opt_walk", &C::path_opt_walk);
}
// A counter added to the struct must be added above.
static_assert(sizeof(IterationCounters) == 22 * sizeof(std::uint32_t),
              "for_each_counter lists every field of IterationCounters");

}  // namespace ibrrt::test
