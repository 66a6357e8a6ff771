/* SPDX-License-Identifier: MIT
 * zynq: the Zynq-7000 addresses and interrupt IDs the firmware uses (TRM UG585, and
 * ../shared/FACTS.md as checked on QEMU 7.2), and the thin drivers of this platform. */
#ifndef BT_ZYNQ_H
#define BT_ZYNQ_H

#include <stddef.h>
#include <stdint.h>

#ifndef REG32 /* a host test of a driver maps it onto a model of the registers */
#define REG32(a) (*(volatile uint32_t *)(uintptr_t)(a))
#endif

#define ZYNQ_GIC_CPU 0xF8F00100u
#define ZYNQ_GIC_DIST 0xF8F01000u
#define ZYNQ_GTIMER 0xF8F00200u
#define ZYNQ_PTIMER 0xF8F00600u
#define ZYNQ_L2C 0xF8F02000u
#define ZYNQ_SLCR 0xF8000000u
#define ZYNQ_UART1 0xE0001000u
#define ZYNQ_CAN0 0xE0008000u
#define ZYNQ_I2C0 0xE0004000u
#define ZYNQ_GPIO 0xE000A000u
#define ZYNQ_PL_BLOB 0x43C00000u /* M_AXI_GP0, bt_zed_top's BASE_ADDR_G */
#define ZYNQ_DEVCFG 0xF8007000u
/* docs/hardware.md PL-1..PL-3: devcfg INT_STS (0x0C) bit 2 PCFG_DONE (Linux drivers/fpga/zynq-fpga.c,
 * zynq_fpga_ops_state); SLCR LVL_SHFTR_EN (0x900) = 0xF and FPGA_RST_CTRL (0x240) = 0 after a load
 * (U-Boot arch/arm/mach-zynq/slcr.c zynq_slcr_devcfg_enable, zynq-fpga.c write_complete) */
enum { ZYNQ_DEVCFG_INT_STS = 0x0C, ZYNQ_DEVCFG_PCFG_DONE = 1u << 2, ZYNQ_SLCR_LVL_SHFTR_EN = 0x900,
       ZYNQ_SLCR_FPGA_RST_CTRL = 0x240 };
/* GIC IDs (UG585 table 7-4): PPI 27 global timer, 29 private timer; SPI 60 CAN0, 61/62 IRQ_F2P[0]/[1], 82 UART1 */
enum { IRQ_GTIMER = 27, IRQ_PTIMER = 29, IRQ_CAN0 = 60, IRQ_BLOB_RESULT = 61, IRQ_BLOB_FRAME = 62, IRQ_UART1 = 82 };

void bt_mmu_init(void);
void bt_l2c_enable(void);
void bt_fault(int kind);

/* GIC */
typedef void (*bt_irq_fn)(void *ctx);
void gic_init(void);
void gic_attach(unsigned id, bt_irq_fn fn, void *ctx);
void gic_enable(unsigned id, int on);
void gic_pend(unsigned id);
/* ICDICFR trigger type of an SPI (docs/hardware.md GIC-2): level high (0b01) or rising edge (0b11) */
void gic_set_level_triggered(unsigned id);
/* ICDIPR priority of one interrupt (lower is served first; gic_init gives every one 0xA0) */
void gic_set_priority(unsigned id, uint8_t prio);
void irq_on(void);
uint32_t irq_save(void);
void irq_restore(uint32_t s);

/* global timer: 100 MHz in QEMU (CPU/2 on hardware: 333 MHz on the ZedBoard) */
void gtimer_init(void);
uint64_t gtimer_now(void);
extern uint32_t gtimer_hz;
/* private timer: a periodic interrupt (the QEMU build's replay of the IP uses it) */
void ptimer_start(uint32_t period_us, bt_irq_fn fn, void *ctx);
/* the global timer's comparator (auto-increment): the platform's periodic tick, IRQ 27 */
void gtimer_tick_start(uint32_t period_us, bt_irq_fn fn, void *ctx);

/* UART1: interrupt-driven receive and transmit rings. uart_init computes the divisors from the
 * SLCR's UART clock (zynq_clk.h) and returns the baud rate they give (0: none fits, left unchanged).
 * uart_write never waits: what does not fit into the ring is dropped and counted. */
typedef struct {
    uint32_t ref_hz, cd, bdiv, baud;
} uart_setting;
uint32_t uart_init(uint32_t baud);
const uart_setting *uart_setting_used(void);
size_t uart_read(uint8_t *buf, size_t max);
size_t uart_write(const char *text, size_t len);
uint32_t uart_errors(void);
uint32_t uart_dropped(void);
void uart_flush(void); /* the fault handler's last words: polls the FIFO for at most 100 ms */

/* small text helpers for the platform's own console lines */
size_t bt_fmt_str(char *out, const char *s); /* copies s without its NUL */
size_t bt_fmt_u32(char *out, uint32_t v);
size_t bt_fmt_mhz(char *out, uint32_t hz); /* "50.000" */

#endif
