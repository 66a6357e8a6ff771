/* SPDX-License-Identifier: MIT
 * Global timer (time stamps, and the platform's periodic tick through its comparator) and private
 * timer (a periodic interrupt) of the Cortex-A9 MPCore (docs/hardware.md TMR-1..TMR-3: ARM DDI 0407
 * Cortex-A9 MPCore TRM 4.3, 4.1; UG585 8.2). The global timer counts CPU_3x2x, half the CPU clock:
 * the ZedBoard build computes it from the SLCR's ARM_CLK_CTRL and PLLs; QEMU's model runs at a fixed
 * 100 MHz (../shared/FACTS.md), which the QEMU build states at compile time. */
#include "zynq.h"
#include "zynq_clk.h"

#ifndef BT_GTIMER_HZ
#define BT_GTIMER_HZ 0u /* 0: from the SLCR */
#endif
uint32_t gtimer_hz = BT_GTIMER_HZ ? BT_GTIMER_HZ : 333333333u;

enum { GT_CTRL = 0x08, GT_ISR = 0x0C, GT_CMP_LO = 0x10, GT_CMP_HI = 0x14, GT_INC = 0x18 };

static bt_irq_fn tick_fn, gt_fn;
static void *tick_ctx, *gt_ctx;

/* CPU_6x4x = the ARM_CLK_CTRL source (SRCSEL 5:4: 0x ARM PLL, 10 DDR PLL, 11 IO PLL) / DIVISOR 13:8;
 * the global timer runs at CPU_3x2x = CPU_6x4x / 2 (Linux drivers/clk/zynq/clkc.c cpu_mux, cpu_div,
 * cpu_3or2x) */
static uint32_t cpu_3x2x_hz(void) {
    const zynq_plls p = {REG32(ZYNQ_SLCR + ZYNQ_SLCR_ARM_PLL_CTRL), REG32(ZYNQ_SLCR + ZYNQ_SLCR_DDR_PLL_CTRL),
                         REG32(ZYNQ_SLCR + ZYNQ_SLCR_IO_PLL_CTRL), ZYNQ_PS_CLK_HZ};
    return zynq_cpu_6x4x_hz(&p, REG32(ZYNQ_SLCR + ZYNQ_SLCR_ARM_CLK_CTRL)) / 2u;
}

void gtimer_init(void) {
    if (!BT_GTIMER_HZ) {
        const uint32_t hz = cpu_3x2x_hz();
        if (hz) gtimer_hz = hz;
    }
    if (!(REG32(ZYNQ_GTIMER + GT_CTRL) & 1u)) REG32(ZYNQ_GTIMER + GT_CTRL) = 1u; /* U-Boot may have started it */
}

uint64_t gtimer_now(void) {
    uint32_t hi, lo;
    do {
        hi = REG32(ZYNQ_GTIMER + 0x04);
        lo = REG32(ZYNQ_GTIMER + 0x00);
    } while (hi != REG32(ZYNQ_GTIMER + 0x04));
    return (uint64_t)hi << 32 | lo;
}

static void ptimer_isr(void *ctx) {
    (void)ctx;
    REG32(ZYNQ_PTIMER + 0x0C) = 1u; /* clear the event */
    if (tick_fn) tick_fn(tick_ctx);
}

void ptimer_start(uint32_t period_us, bt_irq_fn fn, void *ctx) {
    tick_fn = fn, tick_ctx = ctx;
    REG32(ZYNQ_PTIMER + 0x08) = 0;
    REG32(ZYNQ_PTIMER + 0x00) = (uint32_t)((uint64_t)gtimer_hz * period_us / 1000000u);
    REG32(ZYNQ_PTIMER + 0x0C) = 1u;
    gic_attach(IRQ_PTIMER, ptimer_isr, 0);
    gic_enable(IRQ_PTIMER, 1);
    REG32(ZYNQ_PTIMER + 0x08) = 0x7u; /* enable, auto reload, interrupt */
}

static void gtimer_isr(void *ctx) {
    (void)ctx;
    REG32(ZYNQ_GTIMER + GT_ISR) = 1u; /* event flag, write 1 to clear */
    if (gt_fn) gt_fn(gt_ctx);
}

void gtimer_tick_start(uint32_t period_us, bt_irq_fn fn, void *ctx) {
    gt_fn = fn, gt_ctx = ctx;
    const uint32_t inc = (uint32_t)((uint64_t)gtimer_hz * period_us / 1000000u);
    REG32(ZYNQ_GTIMER + GT_CTRL) &= ~0xEu; /* comparator, its interrupt and auto-increment off */
    const uint64_t next = gtimer_now() + inc;
    REG32(ZYNQ_GTIMER + GT_CMP_LO) = (uint32_t)next;
    REG32(ZYNQ_GTIMER + GT_CMP_HI) = (uint32_t)(next >> 32);
    REG32(ZYNQ_GTIMER + GT_INC) = inc;
    REG32(ZYNQ_GTIMER + GT_ISR) = 1u;
    gic_attach(IRQ_GTIMER, gtimer_isr, 0);
    gic_enable(IRQ_GTIMER, 1);
    REG32(ZYNQ_GTIMER + GT_CTRL) |= 0xFu; /* timer, comparator, interrupt, auto-increment */
}
