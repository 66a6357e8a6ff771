/* SPDX-License-Identifier: MIT
 * Cortex-A9 startup for the Zynq-7000: vector table, a stack per processor mode, VFP/NEON on,
 * .bss cleared, MMU and caches (bt_mmu_init), then main(). IRQs are handled on the SVC stack
 * (SRS/RFE) with every VFP register saved, so C code that uses double may run in the handler. */
    .syntax unified
    .arm
    .section .vectors, "ax"
    .global _vectors
_vectors:
    ldr pc, =_reset
    ldr pc, =_undef
    ldr pc, =_svc
    ldr pc, =_pabort
    ldr pc, =_dabort
    nop
    ldr pc, =_irq
    ldr pc, =_fiq
    .ltorg

    .text
    .global _reset
_reset:
    cpsid if
    ldr r0, =_vectors
    mcr p15, 0, r0, c12, c0, 0          /* VBAR */
    cps #0x1B
    ldr sp, =__und_stack_top
    cps #0x17
    ldr sp, =__abt_stack_top
    cps #0x11
    ldr sp, =__fiq_stack_top
    cps #0x12
    ldr sp, =__irq_stack_top
    cps #0x13
    ldr sp, =__svc_stack_top
    mrc p15, 0, r0, c1, c0, 2           /* CPACR: cp10, cp11 full access */
    orr r0, r0, #(0xF << 20)
    mcr p15, 0, r0, c1, c0, 2
    isb
    mov r0, #0x40000000                 /* FPEXC.EN */
    vmsr fpexc, r0
    ldr r0, =__bss_start
    ldr r1, =__bss_end
    mov r2, #0
1:  cmp r0, r1
    strlo r2, [r0], #4
    blo 1b
    bl bt_mmu_init
    bl main
2:  wfi
    b 2b

_irq:
    sub lr, lr, #4
    srsdb sp!, #0x13                    /* lr_irq and spsr_irq onto the SVC stack */
    cps #0x13
    push {r0-r3, r12, lr}
    vpush {d0-d7}
    vpush {d16-d31}
    vmrs r0, fpscr
    and r1, sp, #4                      /* 8-byte stack alignment for the C call */
    sub sp, sp, r1
    push {r0, r1}
    bl bt_irq_dispatch
    pop {r0, r1}
    add sp, sp, r1
    vmsr fpscr, r0
    vpop {d16-d31}
    vpop {d0-d7}
    pop {r0-r3, r12, lr}
    rfeia sp!

_undef:
    mov r0, #1
    b bt_fault
_svc:
    mov r0, #2
    b bt_fault
_pabort:
    mov r0, #3
    b bt_fault
_dabort:
    mov r0, #4
    b bt_fault
_fiq:
    mov r0, #5
    b bt_fault
