# SPDX-License-Identifier: MIT
"""The Zynq-7000 clock tree as docs/hardware.md describes it (rows CLK-1 to CLK-7, UART-1), written from
UG585, Linux drivers/clk/zynq and xilinx_uartps.c, U-Boot's zynq-zed ps7_init_gpl.c and QEMU's
zynq_slcr.c, not from the firmware: the tests compare the firmware's C with it."""
from __future__ import annotations

PS_CLK = 33_333_333  # CLK-1

# CLK-4: the ZedBoard after U-Boot's SPL (ps7_init_gpl.c); CLK-5: QEMU's reset values
ZEDBOARD = {"arm_pll": 40 << 12, "ddr_pll": 32 << 12, "io_pll": 30 << 12, "uart_clk": 0x1402,
            "fpga0_clk": 0x00100A00, "arm_clk": 0x1F000200, "clk_621": 1}
QEMU_RESET = {"arm_pll": 0x0001A008, "ddr_pll": 0x0001A008, "io_pll": 0x0001A008, "uart_clk": 0x3F03,
              "can_clk": 0x00501903, "arm_clk": 0x1F000400}


def pll_hz(ctrl: int, ps_clk: int = PS_CLK) -> int:
    """CLK-2: FDIV in bits 18:12; PLL_BYPASS_FORCE (bit 4) passes PS_CLK."""
    return ps_clk if ctrl >> 4 & 1 else ps_clk * (ctrl >> 12 & 0x7F)


def source_hz(regs: dict, ctrl: int) -> int:
    """CLK-3: SRCSEL bits 5:4 -> 0, 1 IO PLL; 2 ARM PLL; 3 DDR PLL."""
    sel = ctrl >> 4 & 3
    return pll_hz(regs["arm_pll"] if sel == 2 else regs["ddr_pll"] if sel == 3 else regs["io_pll"])


def ref_hz(regs: dict, ctrl: int, two_dividers: bool = False) -> int:
    """CLK-3: DIVISOR0 bits 13:8 (and DIVISOR1 bits 25:20); 0 divides by 1."""
    d0, d1 = (ctrl >> 8 & 0x3F) or 1, (ctrl >> 20 & 0x3F) or 1
    hz = source_hz(regs, ctrl) // d0
    return hz // d1 if two_dividers else hz


def cpu_3x2x_hz(regs: dict) -> int:
    """CLK-7: ARM_CLK_CTRL SRCSEL 0/1 ARM PLL, 2 DDR PLL, 3 IO PLL; DIVISOR 13:8; the timers count half."""
    ctrl = regs["arm_clk"]
    sel = ctrl >> 4 & 3
    pll = regs["ddr_pll"] if sel == 2 else regs["io_pll"] if sel == 3 else regs["arm_pll"]
    return pll_hz(pll) // ((ctrl >> 8 & 0x3F) or 1) // 2


def cpu_1x_hz(regs: dict) -> int:
    """CLK-8: CPU_1x = CPU_6x4x / 6 in 6:2:1 mode (CLK_621_TRUE bit 0 set, U-Boot's ps7_init writes 1), / 4 in
    4:2:1 (Linux clkc.c: cpu_1x_div = cpu_div / (4 + 2 tmp))."""
    return cpu_3x2x_hz(regs) * 2 // (6 if regs.get("clk_621", 1) & 1 else 4)


def uart_divisors(ref: int, baud: int) -> tuple[int, int, int] | None:
    """UART-1, as Linux's cdns_uart_calc_baud_divs describes it: (cd, bdiv, actual baud), None when no
    divisor pair fits."""
    best = None
    for bdiv in range(4, 256):
        cd = (ref + baud * (bdiv + 1) // 2) // (baud * (bdiv + 1))
        if not 1 <= cd <= 65535:
            continue
        got = ref // (cd * (bdiv + 1))
        if best is None or abs(got - baud) < abs(best[2] - baud):
            best = (cd, bdiv, got)
    return best
