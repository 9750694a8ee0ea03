// ibrrt cortex-m port — SysTick clock, semihosting console, stack watermark, assert sink.
#include "board.hpp"

#include <cstdio>
#include <cstdlib>

extern "C" {
extern std::uint32_t __stack[];        // linker script: top of the main stack
extern std::uint32_t __stack_limit[];  // and its bottom
void ibrrt_cm_systick_isr();
void ibrrt_cm_fault_isr();
}

namespace ibrrt::cm {
namespace {

// SysTick registers (ARMv7-M architecture reference manual, B3.3).
struct SysTickRegs {
  volatile std::uint32_t ctrl;
  volatile std::uint32_t load;
  volatile std::uint32_t val;
  volatile std::uint32_t calib;
};
SysTickRegs& systick() { return *reinterpret_cast<SysTickRegs*>(0xE000E010u); }

constexpr std::uint32_t kCtrlEnable = 1u << 0;
constexpr std::uint32_t kCtrlTickInt = 1u << 1;
constexpr std::uint32_t kCtrlProcessorClock = 1u << 2;
constexpr std::uint32_t kReload = 0x00FF'FFFFu;  // 24 bits: a wrap every 2^24 ticks (0.67 s)

volatile std::uint32_t g_wraps = 0;
std::uint64_t g_last_ticks = 0;  // ticks()'s previous reading

// SCB's interrupt control and state register (B3.2.4): PENDSTSET reads 1 while SysTick is pending.
volatile std::uint32_t& scb_icsr() {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED04u);
}
constexpr std::uint32_t kIcsrPendStSet = 1u << 26;

constexpr std::uint32_t kStackPattern = 0x5AC3'5AC3u;

std::uint32_t* current_sp() {
  std::uint32_t* sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

}  // namespace

void clock_start() {
  SysTickRegs& st = systick();
  st.ctrl = 0;
  st.load = kReload;
  st.val = 0;  // any write clears the counter; it reloads on the next tick
  g_wraps = 0;
  g_last_ticks = 0;
  st.ctrl = kCtrlEnable | kCtrlTickInt | kCtrlProcessorClock;
}

std::uint64_t ticks() {
  // The counter counts down and wraps every 2^24 ticks; its interrupt counts the wraps. A
  // retry on a changed g_wraps is not enough: the counter can wrap while its interrupt is still
  // pending (QEMU takes interrupts only between translation blocks), and a read then lacks that
  // wrap, 2^24 ticks (671 million instructions) short. --wcet saw one such reading in 10^6
  // iterations. So, with interrupts masked (g_wraps cannot change): a pending SysTick means
  // the wrap has happened and is not counted yet, and the counter, read again, is past it.
  std::uint32_t primask;
  __asm__ volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask)::"memory");
  std::uint32_t wraps = g_wraps;
  std::uint32_t val = systick().val;
  if ((scb_icsr() & kIcsrPendStSet) != 0) {
    val = systick().val;
    ++wraps;
  }
  std::uint64_t t = (static_cast<std::uint64_t>(wraps) << 24) + (kReload - val);
  // And QEMU sets the pending bit only when its timer callback runs, between translation
  // blocks, while the counter reads wrapped at once: a read in between is 2^24 ticks behind,
  // which made readings run backwards (one iteration of 10^6 read as -2^24 + dt, another as
  // 2^24 + dt). A true reading never goes back, so one that does lacks that wrap. (Readings
  // are far less than a period apart: every step is timed.)
  if (t < g_last_ticks) t += std::uint64_t{1} << 24;
  g_last_ticks = t;
  __asm__ volatile("msr primask, %0" ::"r"(primask) : "memory");
  return t;
}

void write(const char* s) { std::fputs(s, stdout); }

void stack_guard_enable() {
  // PMSAv7 (ARMv7-M B3.5), two no-access, never-execute regions; PRIVDEFENA keeps the default
  // memory map everywhere else. Region 0: the stack's lowest 32 bytes. Region 1: the 1 MiB below
  // RAM, which on this board is RAZ/WI rather than a bus error: a frame larger than the guard
  // that jumps over it lands there and still faults instead of reading zeros.
  auto reg = [](std::uint32_t address) -> volatile std::uint32_t& {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
  };
  constexpr std::uint32_t kMpuCtrl = 0xE000ED94u, kMpuRnr = 0xE000ED98u, kMpuRbar = 0xE000ED9Cu,
                          kMpuRasr = 0xE000EDA0u, kShcsr = 0xE000ED24u;
  // RASR: ENABLE, SIZE = log2(bytes) - 1 in bits 5:1, AP = 000 (no access), XN.
  constexpr auto rasr = [](std::uint32_t log2_bytes) {
    return 1u | ((log2_bytes - 1u) << 1) | (0u << 24) | (1u << 28);
  };
  static_assert(kStackGuardBytes == 32, "region 0's size is 2^5");
  constexpr std::uint32_t kBelowRam = 0x2000'0000u - (1u << 20);
  reg(kMpuRnr) = 0;
  reg(kMpuRbar) = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_limit));
  reg(kMpuRasr) = rasr(5);
  reg(kMpuRnr) = 1;
  reg(kMpuRbar) = kBelowRam;
  reg(kMpuRasr) = rasr(20);
  reg(kShcsr) = reg(kShcsr) | (1u << 16);  // MEMFAULTENA: MemManage, not an escalated HardFault
  reg(kMpuCtrl) = (1u << 0) | (1u << 2);   // ENABLE | PRIVDEFENA
  __asm__ volatile("dsb\n isb" ::: "memory");
}

const void* stack_guard() { return __stack_limit; }

namespace {
const std::uint32_t* stack_guard_end() {
  return __stack_limit + kStackGuardBytes / sizeof(std::uint32_t);
}
}  // namespace

void stack_paint() {
  // Leave a margin below the live frame: this function's own locals and the call into it.
  std::uint32_t* const end = current_sp() - 16;
  for (std::uint32_t* p = __stack_limit; p < end; ++p) *p = kStackPattern;
}

std::size_t stack_used() {
  const std::uint32_t* p = stack_guard_end();  // the guard itself cannot be read
  while (p < __stack && *p == kStackPattern) ++p;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(__stack) -
                                  reinterpret_cast<const char*>(p));
}

std::size_t stack_size() {
  return static_cast<std::size_t>(reinterpret_cast<const char*>(__stack) -
                                  reinterpret_cast<const char*>(__stack_limit));
}

}  // namespace ibrrt::cm

extern "C" void ibrrt_cm_systick_isr() { ibrrt::cm::g_wraps = ibrrt::cm::g_wraps + 1; }

// HardFault, MemManage, BusFault, UsageFault: say which and why (the System Control Block's fault
// status and address registers, ARMv7-M B3.2), then end the run with status 5.
extern "C" void ibrrt_cm_fault_isr() {
  std::uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  auto reg = [](std::uint32_t address) {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
  };
  std::printf(
      "\nfault: exception %lu CFSR %08lx HFSR %08lx MMFAR %08lx BFAR %08lx\n",
      static_cast<unsigned long>(ipsr & 0x1FFu), static_cast<unsigned long>(reg(0xE000ED28u)),
      static_cast<unsigned long>(reg(0xE000ED2Cu)), static_cast<unsigned long>(reg(0xE000ED34u)),
      static_cast<unsigned long>(reg(0xE000ED38u)));
  std::fflush(stdout);
  std::_Exit(5);
}

// The port's assert sink: report where, then end the run with status 3 (the firmware's own
// statuses are 0-2 and 4), which QEMU passes on as its exit status.
extern "C" void ibrrt_assert_failed(const char* file, int line, const char* expression) {
  std::printf("\nibrrt assert failed: %s:%d: %s\n", file, line, expression);
  std::fflush(stdout);
  std::_Exit(3);
}
