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
#define IBRRT_FOR_COUNTER(field) f(#field, &C::field);
  IBRRT_ITERATION_COUNTER_FIELDS(IBRRT_FOR_COUNTER)
#undef IBRRT_FOR_COUNTER
}

}  // namespace ibrrt::test
