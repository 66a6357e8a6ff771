/* SPDX-License-Identifier: MIT
 * cdns_i2c: see cdns_i2c.h. The sequences are Linux i2c-cadence.c's (docs/hardware.md I2C-1..I2C-9):
 * a write fills the FIFO, then the address register starts it; a write followed by a read keeps the
 * bus (CR.HOLD) so the read starts with a repeated start; the read sets CR.RW, the transfer size,
 * releases the hold and writes the address; the FIFO is drained while SR.RXDV is set; ISR.COMP ends
 * a transfer, ISR.NACK and ISR.ARB_LOST abort it, and an abort resets the controller as
 * cdns_i2c_master_reset does. */
#include "cdns_i2c.h"

#include "bt_i2c.h"

static uint32_t rd(cdns_i2c_dev *d, uint32_t off) { return d->rd(d->ctx, off); }
static void wr(cdns_i2c_dev *d, uint32_t off, uint32_t v) { d->wr(d->ctx, off, v); }

uint32_t cdns_i2c_divisors(uint32_t ref_hz, uint32_t scl_hz, uint32_t *div_a, uint32_t *div_b) {
    if (scl_hz == 0) return 0;
    const uint64_t prod = ref_hz / (22ull * scl_hz); /* (div_a + 1)(div_b + 1) */
    if (prod == 0 || prod > 4 * 64) return 0;
    uint32_t best = 0, best_err = UINT32_MAX;
    for (uint32_t a = 0; a < 4; a++) {
        uint64_t b = (ref_hz + 22ull * scl_hz * (a + 1) - 1) / (22ull * scl_hz * (a + 1)); /* round up */
        if (b < 1 || b > 64) continue;
        b--;
        const uint32_t actual = (uint32_t)(ref_hz / (22ull * (a + 1) * (b + 1)));
        if (actual > scl_hz) continue;
        const uint32_t err = scl_hz - actual;
        if (err < best_err) best_err = err, best = actual, *div_a = a, *div_b = (uint32_t)b;
    }
    return best;
}

static uint32_t base_cr(const cdns_i2c_dev *d) {
    return d->div_a << CDNS_I2C_CR_DIVA_SHIFT | d->div_b << CDNS_I2C_CR_DIVB_SHIFT | CDNS_I2C_CR_ACK_EN |
           CDNS_I2C_CR_NEA | CDNS_I2C_CR_MS;
}

int cdns_i2c_init(cdns_i2c_dev *d, uint32_t scl_hz) {
    uint32_t a = 0, b = 0;
    const uint32_t got = cdns_i2c_divisors(d->ref_hz, scl_hz, &a, &b);
    if (got == 0 || (uint64_t)got * 10 < (uint64_t)scl_hz * 9) return -1;
    d->div_a = a, d->div_b = b, d->scl_hz = got;
    wr(d, CDNS_I2C_IDR, CDNS_I2C_IXR_ALL);
    wr(d, CDNS_I2C_CR, base_cr(d) | CDNS_I2C_CR_CLR_FIFO);
    wr(d, CDNS_I2C_TIME_OUT, 0xFF);
    wr(d, CDNS_I2C_ISR, rd(d, CDNS_I2C_ISR));
    return 0;
}

/* cdns_i2c_master_reset: interrupts off, hold released, FIFO cleared, transfer size 0, status cleared */
static void master_reset(cdns_i2c_dev *d) {
    wr(d, CDNS_I2C_IDR, CDNS_I2C_IXR_ALL);
    wr(d, CDNS_I2C_CR, (rd(d, CDNS_I2C_CR) & ~CDNS_I2C_CR_HOLD) | CDNS_I2C_CR_CLR_FIFO);
    wr(d, CDNS_I2C_XFER_SIZE, 0);
    wr(d, CDNS_I2C_ISR, rd(d, CDNS_I2C_ISR));
}

static int abort_with(cdns_i2c_dev *d, int status) {
    master_reset(d);
    if (status == BT_I2C_NACK_ADDR || status == BT_I2C_NACK_DATA) d->nacks++;
    if (status == BT_I2C_ARB_LOST) d->arbitration_lost++;
    if (status == BT_I2C_TIMEOUT) {
        d->timeouts++;
        (void)cdns_i2c_recover(d);
        master_reset(d);
    }
    return status;
}

int cdns_i2c_recover(cdns_i2c_dev *d) {
    if (!d->scl || !d->sda || !d->delay_us) {
        d->recovery_failures++;
        return -1;
    }
    void *pc = d->pin_ctx ? d->pin_ctx : d->ctx;
    d->recoveries++;
    const uint32_t half_us = d->scl_hz ? 500000u / d->scl_hz + 1 : 5;
    for (int i = 0; i < 9 && !d->sda(pc); i++) { /* a device holding SDA finishes its byte */
        d->scl(pc, 0), d->delay_us(pc, half_us);
        d->scl(pc, 1), d->delay_us(pc, half_us);
    }
    if (d->set_sda && d->sda(pc)) { /* a stop: SDA rises while SCL is high */
        d->scl(pc, 0), d->delay_us(pc, half_us);
        d->set_sda(pc, 0), d->delay_us(pc, half_us);
        d->scl(pc, 1), d->delay_us(pc, half_us);
        d->set_sda(pc, 1), d->delay_us(pc, half_us);
    }
    if (d->sda(pc)) return 0;
    d->recovery_failures++;
    return -1;
}

/* SR.BA clear within 20 SCL periods and 100 us (a stop after an abort, the end of another master's
 * transfer); 0 when it stays set */
static int bus_free(cdns_i2c_dev *d) {
    const uint64_t deadline = d->now_us(d->ctx) + 20u * 1000000u / d->scl_hz + 100u;
    while (rd(d, CDNS_I2C_SR) & CDNS_I2C_SR_BA)
        if (d->now_us(d->ctx) > deadline) return 0;
    return 1;
}

/* ISR until one of mask (or an abort) is set, or the deadline; 0 on timeout */
static uint32_t wait_isr(cdns_i2c_dev *d, uint32_t mask, uint64_t deadline) {
    for (;;) {
        const uint32_t isr = rd(d, CDNS_I2C_ISR);
        if (isr & (mask | CDNS_I2C_IXR_NACK | CDNS_I2C_IXR_ARB_LOST)) return isr;
        if (d->now_us(d->ctx) > deadline) return 0;
    }
}

int cdns_i2c_xfer(void *dev, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen) {
    cdns_i2c_dev *d = dev;
    if ((wlen == 0 && rlen == 0) || wlen > CDNS_I2C_FIFO_DEPTH || rlen > CDNS_I2C_FIFO_DEPTH || addr > 0x7F ||
        d->scl_hz == 0)
        return BT_I2C_ARG;
    d->transfers++;
    if (!bus_free(d)) { /* someone holds the bus: recover it first */
        if (cdns_i2c_recover(d) != 0) return BT_I2C_BUSY;
        master_reset(d);
        if (!bus_free(d)) return BT_I2C_BUSY;
    }
    /* bytes (with both address bytes) at 9 bits each, four times over, and 2 ms */
    const uint64_t budget_us = (uint64_t)(wlen + rlen + 2) * 9u * 1000000u / d->scl_hz * 4u + 2000u;
    const uint64_t deadline = d->now_us(d->ctx) + budget_us;
    if (wlen) {
        wr(d, CDNS_I2C_CR, base_cr(d) | CDNS_I2C_CR_CLR_FIFO | (rlen ? CDNS_I2C_CR_HOLD : 0));
        wr(d, CDNS_I2C_ISR, rd(d, CDNS_I2C_ISR));
        for (size_t i = 0; i < wlen; i++) wr(d, CDNS_I2C_DATA, w[i]);
        wr(d, CDNS_I2C_ADDR, addr);
        const uint32_t isr = wait_isr(d, CDNS_I2C_IXR_COMP, deadline);
        if (isr == 0) return abort_with(d, BT_I2C_TIMEOUT);
        if (isr & CDNS_I2C_IXR_ARB_LOST) return abort_with(d, BT_I2C_ARB_LOST);
        if (isr & CDNS_I2C_IXR_NACK) /* nothing left the FIFO: the address was refused */
            return abort_with(d, rd(d, CDNS_I2C_XFER_SIZE) >= wlen ? BT_I2C_NACK_ADDR : BT_I2C_NACK_DATA);
    }
    if (rlen) {
        const uint32_t hold = wlen ? CDNS_I2C_CR_HOLD : 0;
        wr(d, CDNS_I2C_CR, base_cr(d) | CDNS_I2C_CR_RW | CDNS_I2C_CR_CLR_FIFO | hold);
        wr(d, CDNS_I2C_ISR, rd(d, CDNS_I2C_ISR));
        wr(d, CDNS_I2C_XFER_SIZE, (uint32_t)rlen);
        if (hold) wr(d, CDNS_I2C_CR, rd(d, CDNS_I2C_CR) & ~CDNS_I2C_CR_HOLD); /* the last message: stop after it */
        wr(d, CDNS_I2C_ADDR, addr); /* a repeated start when the write kept the bus */
        size_t got = 0;
        for (;;) {
            while (got < rlen && (rd(d, CDNS_I2C_SR) & CDNS_I2C_SR_RXDV)) r[got++] = (uint8_t)rd(d, CDNS_I2C_DATA);
            const uint32_t isr = rd(d, CDNS_I2C_ISR);
            if (isr & CDNS_I2C_IXR_ARB_LOST) return abort_with(d, BT_I2C_ARB_LOST);
            if (isr & CDNS_I2C_IXR_NACK) return abort_with(d, BT_I2C_NACK_ADDR);
            if ((isr & CDNS_I2C_IXR_COMP) && !(rd(d, CDNS_I2C_SR) & CDNS_I2C_SR_RXDV)) break;
            if (d->now_us(d->ctx) > deadline) return abort_with(d, BT_I2C_TIMEOUT);
        }
        if (got != rlen) return abort_with(d, BT_I2C_TIMEOUT);
    }
    return BT_I2C_OK;
}
