/* SPDX-License-Identifier: MIT
 * Global timer (time stamps) and private timer (a periodic interrupt) of the Cortex-A9 MPCore. */
#include "zynq.h"

#ifndef BT_GTIMER_HZ
#define BT_GTIMER_HZ 333333333u /* CPU_6x4x / 2 on the ZedBoard (667 MHz CPU) */
#endif
uint32_t gtimer_hz = BT_GTIMER_HZ;

static bt_irq_fn tick_fn;
static void *tick_ctx;

void gtimer_init(void) {
    if (!(REG32(ZYNQ_GTIMER + 0x08) & 1u)) REG32(ZYNQ_GTIMER + 0x08) = 1u; /* U-Boot may have started it */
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
