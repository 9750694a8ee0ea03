// ibrrt — the statuses every fallible call returns. No exceptions anywhere in lib/.
#pragma once

#include <cstdint>

namespace ibrrt {

// [[nodiscard]] on the type: every call that returns a Status warns when its result is dropped.
// Ignoring one on purpose reads `(void)call();` with a comment that says why.
enum class [[nodiscard]] Status : std::uint8_t{
    ok,                   // the call did what it was asked
    solved,               // solve(): a start-to-goal path exists
    no_solution_yet,      // solve()/best_path(): no path found (yet)
    node_budget_reached,  // the node pool is full: no further insertion is possible
    invalid_argument,     // a parameter is out of its range (not finite, non-positive, ...)
    invalid_start,        // start out of bounds or in collision
    invalid_goal,         // goal out of bounds or in collision
    storage_too_small,    // the caller's buffer is smaller than bytes_required()
    storage_misaligned,   // the caller's buffer is not aligned to kStorageAlignment
    capacity_exceeded,    // a fixed-capacity container (obstacles, vertices) is full
    buffer_too_small,     // an output buffer cannot hold the result
    not_initialized,      // the object was used before a successful init()
    world_not_finalized,  // a World is queried before finalize(), or changed after it
    world_changed,        // the planner's World was re-initialised, changed or destroyed since
                          // the planner's init(): init() the planner again
};

// A stable, human-readable name ("ok", "invalid_start", ...).
const char* to_string(Status status);

}  // namespace ibrrt
