// ibrrt cortex-m port — the board's facts and services: the clock (SysTick), the console
// (semihosting), the stack watermark, and the assert sink (board.cpp defines
// ibrrt_assert_failed, which overrides lib's weak default).
#pragma once

#include <cstddef>
#include <cstdint>

#ifndef IBRRT_CM_BOARD_NAME  // set by ports/cortex-m/CMakeLists.txt from IBRRT_CM_BOARD
#define IBRRT_CM_BOARD_NAME "mps2-an386"
#define IBRRT_CM_CORE_NAME "cortex-m4f"
#endif

namespace ibrrt::cm {

// The board (QEMU machine) and core the port was built for.
inline constexpr const char* kBoardName = IBRRT_CM_BOARD_NAME;
inline constexpr const char* kCoreName = IBRRT_CM_CORE_NAME;

// The core clock of both MPS2 boards (AN386 and AN500), which clocks SysTick (CLKSOURCE =
// processor clock).
inline constexpr std::uint32_t kCoreClockHz = 25'000'000;

// Under `qemu -icount shift=0` every executed instruction advances virtual time by 1 ns, so one
// SysTick tick (40 ns at 25 MHz) is 40 instructions: ticks measure instruction counts, with a
// resolution of 40. Without -icount ticks follow the host's wall clock and mean nothing. (The DWT
// cycle counter would be the usual tool on silicon; QEMU does not model it and it reads 0.)
inline constexpr std::uint32_t kInstructionsPerTick = 1'000'000'000u / kCoreClockHz;

// Starts SysTick free-running over its full 24-bit range; its interrupt counts wraps.
void clock_start();
// Ticks since clock_start(), monotonic, 64-bit.
std::uint64_t ticks();

// Writes s to the host's console (semihosting stdout).
void write(const char* s);

// Makes the lowest kStackGuardBytes of the main stack, and the 1 MiB below RAM under it, MPU
// no-access regions, so that an overflow faults (MemManage, then the fault handler: status 5)
// whatever the size of the frame that overflows.
inline constexpr std::size_t kStackGuardBytes = 32;
void stack_guard_enable();
const void* stack_guard();  // its address (for the test that it faults)

// Fills the unused part of the main stack (above the guard) with a pattern; stack_used()
// reports how deep the stack has been since (bytes below its top), stack_size() its size.
// Call stack_paint() before stack_guard_enable().
void stack_paint();
std::size_t stack_used();
std::size_t stack_size();

}  // namespace ibrrt::cm
