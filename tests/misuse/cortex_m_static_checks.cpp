// The compile-time misuse rules (tests/misuse_static_checks.hpp) on the Cortex-M4, where size_t
// has 32 bits: compiled with arm-none-eabi-g++ by tests/misuse.cmake.
#include "misuse_static_checks.hpp"

static_assert(sizeof(std::size_t) == 4, "this check is meant for a 32-bit target");
