#include "ibrrt/status.hpp"

#include "ibrrt/config.hpp"

namespace ibrrt {

const char* to_string(Status status) {
  switch (status) {
    case Status::ok:
      return "ok";
    case Status::solved:
      return "solved";
    case Status::no_solution_yet:
      return "no_solution_yet";
    case Status::node_budget_reached:
      return "node_budget_reached";
    case Status::invalid_argument:
      return "invalid_argument";
    case Status::invalid_start:
      return "invalid_start";
    case Status::invalid_goal:
      return "invalid_goal";
    case Status::storage_too_small:
      return "storage_too_small";
    case Status::storage_misaligned:
      return "storage_misaligned";
    case Status::capacity_exceeded:
      return "capacity_exceeded";
    case Status::buffer_too_small:
      return "buffer_too_small";
    case Status::not_initialized:
      return "not_initialized";
    case Status::world_not_finalized:
      return "world_not_finalized";
    case Status::world_changed:
      return "world_changed";
  }
  return "unknown";
}

}  // namespace ibrrt

// The default assert sink: lib/ cannot print, so it stops the program where a debugger sees it.
extern "C" __attribute__((weak)) void ibrrt_assert_failed(const char*, int, const char*) {
  __builtin_trap();
}
