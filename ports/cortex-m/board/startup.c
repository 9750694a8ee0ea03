/* ibrrt cortex-m port: the vector table of the MPS2 AN386 (Cortex-M4F) and AN500 (Cortex-M7),
 * placed at address 0.
 *
 * Reset enters picolibc's crt0 (_start, from --crt0=semihost): it enables the FPU, copies .data,
 * zeroes .bss, sets up TLS, runs constructors, passes the semihosting command line as argv, and
 * returns main's value to the host through semihosting's exit call, which ends QEMU with it.
 * Faults go to the port's handler (board.cpp), which prints the fault status registers and exits
 * with status 5. Only the system exceptions are listed: the firmware enables no peripheral
 * interrupt.
 */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t __stack[]; /* linker script: top of the main stack */
void _start(void);
void ibrrt_cm_fault_isr(void); /* board.cpp */
void ibrrt_cm_fault_entry(void);
void ibrrt_cm_systick_isr(void); /* board.cpp */

/* Faults start on a fresh stack: after a stack overflow into the guard the old one is unusable
 * (the run ends here, so what the reset stack overwrites is no longer needed). */
__attribute__((naked)) void ibrrt_cm_fault_entry(void) {
  __asm__ volatile(
      "ldr r0, =__stack\n"
      "msr msp, r0\n"
      "b ibrrt_cm_fault_isr\n");
}

/* NMI, SVC, DebugMon, PendSV: none is expected; end the run with a status that says so. */
static void unexpected_exception(void) { _Exit(99); }

__attribute__((section(".vectors"), used)) void* const ibrrt_cm_vectors[16] = {
    (void*)__stack,              /* 0: initial main stack pointer */
    (void*)_start,               /* 1: reset */
    (void*)unexpected_exception, /* 2: NMI */
    (void*)ibrrt_cm_fault_entry, /* 3: HardFault */
    (void*)ibrrt_cm_fault_entry, /* 4: MemManage (the stack guard) */
    (void*)ibrrt_cm_fault_entry, /* 5: BusFault */
    (void*)ibrrt_cm_fault_entry, /* 6: UsageFault */
    0,
    0,
    0,
    0,                           /* 7-10: reserved */
    (void*)unexpected_exception, /* 11: SVCall */
    (void*)unexpected_exception, /* 12: DebugMonitor */
    0,                           /* 13: reserved */
    (void*)unexpected_exception, /* 14: PendSV */
    (void*)ibrrt_cm_systick_isr, /* 15: SysTick */
};

/* crt0 references the vector table by picolibc's name; this keeps picolibc's own (weak) table
 * out of the image. */
extern void* const __interrupt_vector[16] __attribute__((alias("ibrrt_cm_vectors")));
