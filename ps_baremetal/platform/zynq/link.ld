/* SPDX-License-Identifier: MIT
 * Zynq-7000 DDR layout of the firmware: loaded at 1 MiB (U-Boot's bootelf and QEMU's -kernel
 * both take the ELF's load addresses), one stack per processor mode, the rest heap-less. */
ENTRY(_reset)
MEMORY { DDR (rwx) : ORIGIN = 0x00100000, LENGTH = 63M }
SECTIONS {
  .vectors : { KEEP(*(.vectors)) } > DDR
  .text : { *(.text*) *(.rodata*) } > DDR
  .ARM.exidx : { *(.ARM.exidx*) } > DDR
  .data : { *(.data*) } > DDR
  .bss (NOLOAD) : ALIGN(8) { __bss_start = .; *(.bss*) *(COMMON) . = ALIGN(8); __bss_end = .; } > DDR
  .ttb (NOLOAD) : ALIGN(16384) { __ttb = .; . += 16384; } > DDR
  .stacks (NOLOAD) : ALIGN(8) {
    . += 0x4000; __und_stack_top = .;
    . += 0x4000; __abt_stack_top = .;
    . += 0x1000; __fiq_stack_top = .;
    . += 0x10000; __irq_stack_top = .;
    . += 0x20000; __svc_stack_top = .;
  } > DDR
  __end = .;
  end = .;
}
