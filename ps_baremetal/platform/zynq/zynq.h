/* SPDX-License-Identifier: MIT
 * zynq: the Zynq-7000 addresses and interrupt IDs the firmware uses (TRM UG585, and
 * ../shared/FACTS.md as checked on QEMU 7.2), and the thin drivers of this platform. */
#ifndef BT_ZYNQ_H
#define BT_ZYNQ_H

#include <stddef.h>
#include <stdint.h>

#define REG32(a) (*(volatile uint32_t *)(uintptr_t)(a))

#define ZYNQ_GIC_CPU 0xF8F00100u
#define ZYNQ_GIC_DIST 0xF8F01000u
#define ZYNQ_GTIMER 0xF8F00200u
#define ZYNQ_PTIMER 0xF8F00600u
#define ZYNQ_L2C 0xF8F02000u
#define ZYNQ_SLCR 0xF8000000u
#define ZYNQ_UART1 0xE0001000u
#define ZYNQ_CAN0 0xE0008000u
#define ZYNQ_PL_BLOB 0x43C00000u /* M_AXI_GP0, bt_zed_top's BASE_ADDR_G */
enum { IRQ_PTIMER = 29, IRQ_CAN0 = 60, IRQ_BLOB_RESULT = 61, IRQ_BLOB_FRAME = 62, IRQ_UART1 = 82 };

void bt_mmu_init(void);
void bt_fault(int kind);

/* GIC */
typedef void (*bt_irq_fn)(void *ctx);
void gic_init(void);
void gic_attach(unsigned id, bt_irq_fn fn, void *ctx);
void gic_enable(unsigned id, int on);
void gic_pend(unsigned id);
void irq_on(void);
uint32_t irq_save(void);
void irq_restore(uint32_t s);

/* global timer: 100 MHz in QEMU (CPU/2 on hardware: 333 MHz on the ZedBoard) */
void gtimer_init(void);
uint64_t gtimer_now(void);
extern uint32_t gtimer_hz;
/* private timer: a periodic interrupt */
void ptimer_start(uint32_t period_us, bt_irq_fn fn, void *ctx);

/* UART1: interrupt-driven receive and transmit rings */
void uart_init(uint32_t baud);
size_t uart_read(uint8_t *buf, size_t max);
size_t uart_write(const char *text, size_t len);
uint32_t uart_errors(void);
void uart_flush(void);

#endif
