/* SPDX-License-Identifier: MIT
 * cdns_i2c: driver of the Zynq-7000 I2C controller (Cadence, I2C0/I2C1) as a bt_i2c bus, master mode,
 * 7-bit addresses, polled. Register access, time and the bus-recovery pins go through the device's
 * operations, so the same code drives the hardware and, in the tests, a model of the controller
 * written from the sources of docs/hardware.md (rows I2C-1..I2C-9). Every wait is bounded: a transfer
 * that does not complete within its time (bytes at the SCL rate, times 4, plus 2 ms) is abandoned, the
 * controller reset and the bus recovered.
 * Sources: UG585 ch. 20 and appendix B.16 (iic); Linux drivers/i2c/busses/i2c-cadence.c
 * (cdns_i2c_msend, cdns_i2c_mrecv, cdns_i2c_master_reset, cdns_i2c_calc_divs, cdns_i2c_probe);
 * Linux drivers/i2c/i2c-core-base.c (i2c_generic_scl_recovery: nine clocks, then a stop). */
#ifndef BT_CDNS_I2C_H
#define BT_CDNS_I2C_H

#include <stddef.h>
#include <stdint.h>

enum {
    CDNS_I2C_CR = 0x00, CDNS_I2C_SR = 0x04, CDNS_I2C_ADDR = 0x08, CDNS_I2C_DATA = 0x0C, CDNS_I2C_ISR = 0x10,
    CDNS_I2C_XFER_SIZE = 0x14, CDNS_I2C_TIME_OUT = 0x1C, CDNS_I2C_IMR = 0x20, CDNS_I2C_IER = 0x24,
    CDNS_I2C_IDR = 0x28,
    /* CR */
    CDNS_I2C_CR_RW = 1u << 0, CDNS_I2C_CR_MS = 1u << 1, CDNS_I2C_CR_NEA = 1u << 2, CDNS_I2C_CR_ACK_EN = 1u << 3,
    CDNS_I2C_CR_HOLD = 1u << 4, CDNS_I2C_CR_CLR_FIFO = 1u << 6, CDNS_I2C_CR_DIVB_SHIFT = 8,
    CDNS_I2C_CR_DIVA_SHIFT = 14,
    /* SR */
    CDNS_I2C_SR_RXDV = 1u << 5, CDNS_I2C_SR_BA = 1u << 8,
    /* ISR, IER, IDR, IMR */
    CDNS_I2C_IXR_COMP = 1u << 0, CDNS_I2C_IXR_DATA = 1u << 1, CDNS_I2C_IXR_NACK = 1u << 2, CDNS_I2C_IXR_TO = 1u << 3,
    CDNS_I2C_IXR_RX_OVF = 1u << 5, CDNS_I2C_IXR_TX_OVF = 1u << 6, CDNS_I2C_IXR_RX_UNF = 1u << 7,
    CDNS_I2C_IXR_ARB_LOST = 1u << 9, CDNS_I2C_IXR_ALL = 0x2FF,
    CDNS_I2C_FIFO_DEPTH = 16
};

typedef struct {
    uint32_t (*rd)(void *ctx, uint32_t off);
    void (*wr)(void *ctx, uint32_t off, uint32_t v);
    uint64_t (*now_us)(void *ctx);
    /* bus recovery (NULL: none wired): release (1) or pull (0) SCL, read SDA, wait; set_sda (may be
     * NULL: no stop condition after the clocks) releases or pulls SDA; called with pin_ctx */
    void (*scl)(void *ctx, int level);
    int (*sda)(void *ctx);
    void (*set_sda)(void *ctx, int level);
    void (*delay_us)(void *ctx, uint32_t us);
    void *ctx;
    void *pin_ctx;            /* the recovery operations' context (ZedBoard: zynq_gpio_pins); NULL: ctx */
    uint32_t ref_hz;          /* the controller's clock (CPU_1x) */
    /* set by cdns_i2c_init */
    uint32_t scl_hz;          /* the SCL rate the divisors give */
    uint32_t div_a, div_b;
    /* counters */
    uint32_t transfers, nacks, arbitration_lost, timeouts, recoveries, recovery_failures;
} cdns_i2c_dev;

/* Linux cdns_i2c_calc_divs: SCL = ref / (22 (div_a + 1) (div_b + 1)), div_a 0..3, div_b 0..63, the
 * fastest rate not above scl_hz. Returns the rate, 0 when none fits. */
uint32_t cdns_i2c_divisors(uint32_t ref_hz, uint32_t scl_hz, uint32_t *div_a, uint32_t *div_b);
/* Master mode, normal addressing, acknowledge on, the divisors for scl_hz (100000 or 400000),
 * interrupts off (the driver polls), the controller's own timeout at its maximum (Linux: its timeout
 * misbehaves in receive mode). 0, or -1 when no divisor pair gives scl_hz within 10 %. */
int cdns_i2c_init(cdns_i2c_dev *d, uint32_t scl_hz);
/* bt_i2c_bus.xfer (ctx: the cdns_i2c_dev): write wlen bytes, repeated start, read rlen bytes (at most
 * 16 each way beyond which BT_I2C_ARG), stop. */
int cdns_i2c_xfer(void *dev, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen);
/* Nine SCL clocks while SDA is held low, then a stop (Linux i2c_generic_scl_recovery). 0 when SDA is
 * high afterwards, -1 when it is not or no recovery pins are wired. */
int cdns_i2c_recover(cdns_i2c_dev *d);

#endif
