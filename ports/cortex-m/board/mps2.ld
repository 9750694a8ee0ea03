/* ibrrt cortex-m port: linker script for the Arm MPS2 AN386 (Cortex-M4F) and AN500 (Cortex-M7)
 * as QEMU models them (the two share this memory map).
 *
 *   0x00000000  ZBT SSRAM1, 4 MiB: "flash" (code, read-only data, .data's load image); QEMU
 *               loads the ELF here and the core boots from the vector table at 0.
 *   0x20000000  ZBT SSRAM2/3, 4 MiB: RAM.
 *
 * The regions' lengths are the budgets an image is linked against, not the board's sizes: the
 * product image is linked with --defsym=__flash_size=64K --defsym=__ram_size=160K, so an image
 * over budget fails to link. Defaults are the board's 4 MiB.
 *
 * RAM layout: the main stack first, at the bottom, growing down towards the start of RAM, so an
 * overflow cannot silently overwrite .bss: its lowest 32 bytes and the 1 MiB below RAM are MPU
 * no-access regions (board.cpp, stack_guard_enable). Then .data
 * and .tdata (copied from flash by picolibc's crt0 in one memcpy), .tbss and .bss (zeroed in one
 * memset). Nothing follows: there is no heap (__heap_start == __heap_end).
 *
 * The symbols are the ones picolibc's crt0 and TLS code expect (see picolibc.ld).
 */
ENTRY(_start)

MEMORY
{
  flash (rx!w) : ORIGIN = 0x00000000, LENGTH = DEFINED(__flash_size) ? __flash_size : 4M
  ram (w!rx)   : ORIGIN = 0x20000000, LENGTH = DEFINED(__ram_size) ? __ram_size : 4M
}

PHDRS
{
  text PT_LOAD;
  ram PT_LOAD;
  ram_init PT_LOAD;
  tls PT_TLS;
}

__stack_size = DEFINED(__stack_size) ? __stack_size : 8K;

SECTIONS
{
  .vectors : {
    KEEP(*(.vectors))
  } >flash AT>flash :text

  .text : {
    *(.text.unlikely .text.unlikely.*)
    *(.text.startup .text.startup.*)
    *(.text .text.*)
    KEEP(*(.init .init.* .fini .fini.*))
    __text_end = .;
    *(.rodata .rodata.*)
    *(.data.rel.ro .data.rel.ro.*)
    *(.got .got.*)
    . = ALIGN(8);
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array))
    PROVIDE_HIDDEN(__preinit_array_end = .);
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*) SORT_BY_INIT_PRIORITY(.ctors.*)))
    KEEP(*(.init_array .ctors))
    PROVIDE_HIDDEN(__init_array_end = .);
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*) SORT_BY_INIT_PRIORITY(.dtors.*)))
    KEEP(*(.fini_array .dtors))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } >flash AT>flash :text

  /* Built with -fno-exceptions, but crtbegin and libgcc's helpers still carry unwind tables. */
  .ARM.extab : {
    *(.ARM.extab* .gnu.linkonce.armextab.*)
    KEEP(*(.eh_frame .eh_frame.*))
  } >flash AT>flash :text
  .ARM.exidx : {
    PROVIDE(__exidx_start = .);
    *(.ARM.exidx*)
    PROVIDE(__exidx_end = .);
  } >flash AT>flash :text

  .stack (NOLOAD) : {
    . = ALIGN(32);  /* the MPU guard's base must be aligned to its 32-byte size */
    __stack_limit = .;
    . += __stack_size;
    . = ALIGN(8);
    __stack = .;
  } >ram AT>ram :ram

  .data : ALIGN_WITH_INPUT {
    *(.data .data.*)
    . = ALIGN(8);
  } >ram AT>flash :ram_init
  PROVIDE(__data_start = ADDR(.data));
  PROVIDE(__data_source = LOADADDR(.data));

  .tdata : ALIGN_WITH_INPUT {
    *(.tdata .tdata.*)
    PROVIDE(__data_end = .);
    PROVIDE(__tdata_end = .);
  } >ram AT>flash :tls :ram_init
  PROVIDE(__tls_base = ADDR(.tdata));
  PROVIDE(__tdata_start = ADDR(.tdata));
  PROVIDE(__tdata_source = LOADADDR(.tdata));
  PROVIDE(__tdata_source_end = LOADADDR(.tdata) + SIZEOF(.tdata));
  PROVIDE(__data_source_end = __tdata_source_end);
  PROVIDE(__tdata_size = SIZEOF(.tdata));
  PROVIDE(__data_size = __data_end - __data_start);
  PROVIDE(__data_source_size = __data_source_end - __data_source);

  .tbss (NOLOAD) : {
    *(.tbss .tbss.*)
    *(.tcommon)
    PROVIDE(__tls_end = .);
    PROVIDE(__tbss_end = .);
  } >ram AT>ram :tls :ram
  PROVIDE(__bss_start = ADDR(.tbss));
  PROVIDE(__tbss_start = ADDR(.tbss));
  PROVIDE(__tbss_offset = ADDR(.tbss) - ADDR(.tdata));
  PROVIDE(__tbss_size = SIZEOF(.tbss));
  PROVIDE(__tls_size = __tls_end - __tls_base);
  PROVIDE(__tls_align = MAX(ALIGNOF(.tdata), ALIGNOF(.tbss)));
  PROVIDE(__arm32_tls_tcb_offset = MAX(8, __tls_align));

  /* The linker does not advance '.' over a .tbss section; make room for it explicitly. */
  .tbss_space (NOLOAD) : {
    . = ADDR(.tbss);
    . = . + SIZEOF(.tbss);
  } >ram AT>ram :ram

  .bss (NOLOAD) : {
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } >ram AT>ram :ram
  PROVIDE(__bss_size = __bss_end - __bss_start);
  PROVIDE(__end = __bss_end);
  PROVIDE(end = __bss_end);
  /* No heap: anything that calls malloc gets none (and the test checks that nothing does). */
  PROVIDE(__heap_start = __bss_end);
  PROVIDE(__heap_end = __bss_end);

  /* All the RAM the image needs: stack, data, bss. */
  __ram_used = __bss_end - ORIGIN(ram);

  .comment 0 : { *(.comment) }
  .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
  .debug_info 0 : { *(.debug_info .gnu.linkonce.wi.*) }
  .debug_abbrev 0 : { *(.debug_abbrev) }
  .debug_line 0 : { *(.debug_line .debug_line.* .debug_line_end) }
  .debug_frame 0 : { *(.debug_frame) }
  .debug_str 0 : { *(.debug_str) }
  .debug_aranges 0 : { *(.debug_aranges) }
  .debug_ranges 0 : { *(.debug_ranges) }
  .debug_loclists 0 : { *(.debug_loclists) }
  .debug_rnglists 0 : { *(.debug_rnglists) }
  .debug_line_str 0 : { *(.debug_line_str) }
  /DISCARD/ : { *(.note .note.*) }
}

ASSERT(__data_size == __data_source_size, "mps2.ld: .data/.tdata load and RAM sizes differ")
