/* SPDX-License-Identifier: MIT
 * zynq_clk: the Zynq-7000 clock tree as the platform drivers read it, and the divisors they derive
 * from it. Pure functions of register values (no hardware access), so the host tests check them
 * against a model written from the sources below and against python-can's bit-timing oracle.
 * Register layout (docs/hardware.md, rows CLK-1..CLK-6):
 *   UG585 appendix B.28 (slcr), Linux drivers/clk/zynq/clkc.c (zynq_clk_setup,
 *   zynq_clk_register_periph_clk) and drivers/clk/zynq/pll.c:
 *   - xxx_PLL_CTRL: PLL_FDIV bits 18:12 (feedback divider), PLL_BYPASS_FORCE bit 4 (the PLL's output is
 *     PS_CLK itself); output = PS_CLK * FDIV;
 *   - peripheral clock control (UART_CLK_CTRL 0x154, CAN_CLK_CTRL 0x15C, FPGAn_CLK_CTRL 0x170 + 0x10 n):
 *     CLKACT0 bit 0, CLKACT1 bit 1, SRCSEL bits 5:4 (0 and 1: IO PLL, 2: ARM PLL, 3: DDR PLL),
 *     DIVISOR0 bits 13:8, DIVISOR1 bits 25:20 (CAN and FPGA only); a divisor of 0 divides by 1.
 *   PS_CLK is the board's oscillator: 33.333 MHz on the ZedBoard (its schematic; U-Boot's zynq-zed
 *   ps7_init_gpl.c is written for it), the same in QEMU's xilinx-zynq-a9 (ps-clk-frequency). */
#ifndef BT_ZYNQ_CLK_H
#define BT_ZYNQ_CLK_H

#include <stdint.h>

enum {
    ZYNQ_SLCR_ARM_PLL_CTRL = 0x100, ZYNQ_SLCR_DDR_PLL_CTRL = 0x104, ZYNQ_SLCR_IO_PLL_CTRL = 0x108,
    ZYNQ_SLCR_APER_CLK_CTRL = 0x12C, ZYNQ_SLCR_UART_CLK_CTRL = 0x154, ZYNQ_SLCR_CAN_CLK_CTRL = 0x15C,
    ZYNQ_SLCR_FPGA0_CLK_CTRL = 0x170, ZYNQ_SLCR_CAN_RST_CTRL = 0x220, ZYNQ_SLCR_LOCK = 0x004,
    ZYNQ_SLCR_UNLOCK = 0x008, ZYNQ_SLCR_LOCK_KEY = 0x767B, ZYNQ_SLCR_UNLOCK_KEY = 0xDF0D,
    ZYNQ_SLCR_ARM_CLK_CTRL = 0x120, ZYNQ_SLCR_CLK_621_TRUE = 0x1C4, ZYNQ_SLCR_I2C_RST_CTRL = 0x224
};

#define ZYNQ_PS_CLK_HZ 33333333u

typedef struct {
    uint32_t arm_pll, ddr_pll, io_pll; /* the three PLL_CTRL registers */
    uint32_t ps_clk_hz;
} zynq_plls;

/* the output of one PLL (its PLL_CTRL value), Hz */
uint32_t zynq_pll_hz(uint32_t pll_ctrl, uint32_t ps_clk_hz);
/* the PLL a clock control register selects (SRCSEL), Hz */
uint32_t zynq_clk_source_hz(const zynq_plls *p, uint32_t clk_ctrl);
/* a peripheral reference clock: its source through DIVISOR0 (and DIVISOR1 when two_dividers), Hz */
uint32_t zynq_clk_ref_hz(const zynq_plls *p, uint32_t clk_ctrl, int two_dividers);

/* CPU_6x4x: the ARM_CLK_CTRL source (SRCSEL 5:4: 0 and 1 ARM PLL, 2 DDR PLL, 3 IO PLL) / DIVISOR 13:8
 * (docs/hardware.md CLK-7); CPU_1x = CPU_6x4x / (4 + 2 CLK_621_TRUE[0]): 6:2:1 or 4:2:1 (CLK-8, Linux
 * clkc.c cpu_1x_div). The clock of the I2C, CAN, UART and GPIO register interfaces. */
uint32_t zynq_cpu_6x4x_hz(const zynq_plls *p, uint32_t arm_clk_ctrl);
uint32_t zynq_cpu_1x_hz(const zynq_plls *p, uint32_t arm_clk_ctrl, uint32_t clk_621_true);

/* Cadence UART divisors (UG585 19.2.3; the search Linux drivers/tty/serial/xilinx_uartps.c,
 * cdns_uart_calc_baud_divs, makes): baud = ref / (CD (BDIV + 1)), BDIV 4..255, CD 1..65535; the
 * pair with the smallest error. Returns the baud rate they give (0: none fits). */
typedef struct {
    uint32_t cd, bdiv, baud;
} zynq_uart_div;
uint32_t zynq_uart_divisors(uint32_t ref_hz, uint32_t baud, zynq_uart_div *out);

/* The CAN reference clock the firmware sets: CAN_CLK_CTRL's two dividers on the IO PLL giving the
 * fastest clock of at most ZYNQ_CAN_REF_MAX_HZ at which 1 Mbit/s (and so 500, 250, 125 kbit/s) has an
 * exact bit timing (xcan_bit_timing). Returns the CAN_CLK_CTRL value (source IO PLL, CAN0 and CAN1
 * clocks active), 0 when no divider pair works. */
#define ZYNQ_CAN_REF_MAX_HZ 40000000u
uint32_t zynq_can_clk_ctrl(uint32_t io_pll_hz);

#endif
