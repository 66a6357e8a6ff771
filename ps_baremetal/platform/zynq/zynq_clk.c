/* SPDX-License-Identifier: MIT
 * zynq_clk: see zynq_clk.h (docs/hardware.md, rows CLK-1..CLK-6, UART-1, UART-2). */
#include "zynq_clk.h"

#include "xcan.h"

uint32_t zynq_pll_hz(uint32_t pll_ctrl, uint32_t ps_clk_hz) {
    if (pll_ctrl & (1u << 4)) return ps_clk_hz; /* PLL_BYPASS_FORCE */
    return (uint32_t)((uint64_t)ps_clk_hz * (pll_ctrl >> 12 & 0x7Fu));
}

uint32_t zynq_clk_source_hz(const zynq_plls *p, uint32_t clk_ctrl) {
    switch (clk_ctrl >> 4 & 3u) {
    case 2:
        return zynq_pll_hz(p->arm_pll, p->ps_clk_hz);
    case 3:
        return zynq_pll_hz(p->ddr_pll, p->ps_clk_hz);
    default:
        return zynq_pll_hz(p->io_pll, p->ps_clk_hz);
    }
}

static uint32_t div_of(uint32_t clk_ctrl, unsigned shift) {
    const uint32_t d = clk_ctrl >> shift & 0x3Fu;
    return d ? d : 1u;
}

uint32_t zynq_clk_ref_hz(const zynq_plls *p, uint32_t clk_ctrl, int two_dividers) {
    uint32_t hz = zynq_clk_source_hz(p, clk_ctrl) / div_of(clk_ctrl, 8);
    if (two_dividers) hz /= div_of(clk_ctrl, 20);
    return hz;
}

uint32_t zynq_cpu_6x4x_hz(const zynq_plls *p, uint32_t arm_clk_ctrl) {
    const uint32_t sel = arm_clk_ctrl >> 4 & 3u, pll = sel == 2 ? p->ddr_pll : sel == 3 ? p->io_pll : p->arm_pll;
    return zynq_pll_hz(pll, p->ps_clk_hz) / div_of(arm_clk_ctrl, 8);
}

uint32_t zynq_cpu_1x_hz(const zynq_plls *p, uint32_t arm_clk_ctrl, uint32_t clk_621_true) {
    return zynq_cpu_6x4x_hz(p, arm_clk_ctrl) / (4u + 2u * (clk_621_true & 1u));
}

uint32_t zynq_uart_divisors(uint32_t ref_hz, uint32_t baud, zynq_uart_div *out) {
    uint32_t best_err = UINT32_MAX;
    out->baud = 0;
    if (baud == 0) return 0;
    for (uint32_t bdiv = 4; bdiv <= 255; bdiv++) {
        const uint64_t per = (uint64_t)baud * (bdiv + 1);
        const uint64_t cd = (ref_hz + per / 2) / per;
        if (cd < 1 || cd > 65535) continue;
        const uint32_t got = (uint32_t)(ref_hz / (cd * (bdiv + 1)));
        const uint32_t err = got > baud ? got - baud : baud - got;
        if (err < best_err) best_err = err, out->cd = (uint32_t)cd, out->bdiv = bdiv, out->baud = got;
    }
    return out->baud;
}

uint32_t zynq_can_clk_ctrl(uint32_t io_pll_hz) {
    uint32_t best = 0, best_hz = 0;
    for (uint32_t d0 = 1; d0 <= 63; d0++)
        for (uint32_t d1 = 1; d1 <= 63; d1++) {
            const uint32_t hz = io_pll_hz / (d0 * d1);
            xcan_timing t;
            if (hz > ZYNQ_CAN_REF_MAX_HZ || hz <= best_hz) continue;
            if (xcan_bit_timing(hz, 1000000u, &t) != XCAN_OK) continue;
            best_hz = hz;
            best = d1 << 20 | d0 << 8 | 0x3u; /* SRCSEL 0: IO PLL; CLKACT1, CLKACT0 */
        }
    return best;
}
