/* SPDX-License-Identifier: MIT
 * xcan: see xcan.h. Register layout and bits: ../shared/FACTS.md (from Xilinx's headers, Linux
 * and U-Boot, which agree). Bit timing, baud-rate prescaler and the filters are writable only in
 * configuration mode; writing the second data word starts a transmission; a received frame is
 * popped once all four of its words have been read. */
#include "xcan.h"

static uint32_t rd(xcan_dev *d, uint32_t off) { return d->rd(d->ctx, off); }
static void wr(xcan_dev *d, uint32_t off, uint32_t v) { d->wr(d->ctx, off, v); }

static xcan_status wait_sr(xcan_dev *d, uint32_t mask, uint32_t want, uint32_t limit_us) {
    const uint64_t t0 = d->now_us(d->ctx);
    while ((rd(d, XCAN_SR) & mask) != want)
        if (d->now_us(d->ctx) - t0 > limit_us) return XCAN_TIMEOUT;
    return XCAN_OK;
}

static xcan_status configure(xcan_dev *d, uint32_t bitrate) {
    /* 12 quanta: sync 1 + TS1 8 + TS2 3 (sample point 75 %), SJW 1; at most 2 % off the asked rate */
    const uint32_t tq_hz = bitrate * 12u;
    const uint32_t prescaler = (d->ref_hz + tq_hz / 2) / tq_hz;
    if (prescaler < 1 || prescaler > 256) return XCAN_BAD_BITRATE;
    const uint32_t actual = d->ref_hz / (prescaler * 12u);
    if ((actual > bitrate ? actual - bitrate : bitrate - actual) > bitrate / 50u) return XCAN_BAD_BITRATE;
    wr(d, XCAN_SRR, XCAN_SRR_SRST); /* reset: the controller is in configuration mode after it */
    if (wait_sr(d, XCAN_SR_CONFIG, XCAN_SR_CONFIG, 1000) != XCAN_OK) return XCAN_TIMEOUT;
    wr(d, XCAN_BRPR, prescaler - 1u);
    wr(d, XCAN_BTR, (0u << 7) | ((3u - 1u) << 4) | (8u - 1u));
    wr(d, XCAN_MSR, 0);                  /* normal mode (no loop-back, no sleep, no snoop) */
    wr(d, XCAN_ICR, 0xFFFFFFFFu);
    wr(d, XCAN_IER, XCAN_IXR_RXNEMP | XCAN_IXR_ERROR | XCAN_IXR_BSOFF | XCAN_IXR_RXOFLW);
    wr(d, XCAN_SRR, XCAN_SRR_CEN);
    /* normal mode after 11 recessive bits on the bus */
    if (wait_sr(d, XCAN_SR_NORMAL, XCAN_SR_NORMAL, 20000) != XCAN_OK) return XCAN_TIMEOUT;
    d->bitrate = bitrate;
    return XCAN_OK;
}

xcan_status xcan_init(xcan_dev *d, uint32_t bitrate) {
    if (bitrate != 125000u && bitrate != 250000u && bitrate != 500000u && bitrate != 1000000u) return XCAN_BAD_BITRATE;
    return configure(d, bitrate);
}

xcan_status xcan_filter(xcan_dev *d, int32_t id) {
    const uint32_t cen = rd(d, XCAN_SRR) & XCAN_SRR_CEN;
    wr(d, XCAN_SRR, 0); /* configuration mode: the filters are writable only there */
    if (wait_sr(d, XCAN_SR_CONFIG, XCAN_SR_CONFIG, 1000) != XCAN_OK) return XCAN_TIMEOUT;
    wr(d, XCAN_AFR, 0);
    if (id >= 0) {
        wr(d, XCAN_AFMR1, 0x7FFu << 21);                 /* compare the standard identifier, IDE and RTR */
        wr(d, XCAN_AFIR1, ((uint32_t)id & 0x7FFu) << 21);
        wr(d, XCAN_AFR, 1);
    }
    if (cen) {
        wr(d, XCAN_SRR, XCAN_SRR_CEN);
        return wait_sr(d, XCAN_SR_NORMAL, XCAN_SR_NORMAL, 20000);
    }
    return XCAN_OK;
}

xcan_status xcan_send(xcan_dev *d, const bt_can_frame *f) {
    if (rd(d, XCAN_SR) & XCAN_SR_TXFLL) return XCAN_TX_FULL;
    if ((rd(d, XCAN_SR) >> XCAN_SR_ESTAT_SHIFT & 3u) == 3u) return XCAN_BUS_OFF;
    const uint8_t *b = f->data;
    wr(d, XCAN_TXID, (f->id & 0x7FFu) << 21);
    wr(d, XCAN_TXDLC, (uint32_t)(f->dlc > 8 ? 8 : f->dlc) << 28);
    wr(d, XCAN_TXDW1, (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3]);
    wr(d, XCAN_TXDW2, (uint32_t)b[4] << 24 | (uint32_t)b[5] << 16 | (uint32_t)b[6] << 8 | b[7]); /* sends */
    return XCAN_OK;
}

xcan_status xcan_recv(xcan_dev *d, bt_can_frame *f) {
    if (!(rd(d, XCAN_ISR) & XCAN_IXR_RXNEMP)) return XCAN_EMPTY;
    const uint32_t id = rd(d, XCAN_RXID), dlc = rd(d, XCAN_RXDLC), w1 = rd(d, XCAN_RXDW1), w2 = rd(d, XCAN_RXDW2);
    wr(d, XCAN_ICR, XCAN_IXR_RXNEMP | XCAN_IXR_RXOK);
    f->id = (id & (1u << 19)) ? 0xFFFFFFFFu : id >> 21; /* extended frames: not ours, marked unknown */
    f->dlc = (uint8_t)(dlc >> 28 > 8 ? 8 : dlc >> 28);
    for (int i = 0; i < 4; i++) f->data[i] = (uint8_t)(w1 >> (24 - 8 * i)), f->data[4 + i] = (uint8_t)(w2 >> (24 - 8 * i));
    d->rx_ok++;
    return XCAN_OK;
}

void xcan_service(xcan_dev *d) {
    const uint32_t isr = rd(d, XCAN_ISR);
    uint32_t clear = 0;
    if (isr & XCAN_IXR_ERROR) {
        d->errors++;
        wr(d, XCAN_ESR, rd(d, XCAN_ESR)); /* write 1 to clear */
        clear |= XCAN_IXR_ERROR;
    }
    if (isr & XCAN_IXR_RXOFLW) d->rx_overflow++, clear |= XCAN_IXR_RXOFLW;
    if (isr & XCAN_IXR_ARBLST) d->arbitration_lost++, clear |= XCAN_IXR_ARBLST;
    if (isr & XCAN_IXR_TXOK) d->tx_ok++, clear |= XCAN_IXR_TXOK;
    if (clear) wr(d, XCAN_ICR, clear);
    if (isr & XCAN_IXR_BSOFF) { /* bus off: count it, then start again from a reset */
        d->bus_off++;
        wr(d, XCAN_ICR, XCAN_IXR_BSOFF);
        if (configure(d, d->bitrate) == XCAN_OK) d->recoveries++;
    }
}

void xcan_counters(xcan_dev *d, uint32_t *tec, uint32_t *rec) {
    const uint32_t ecr = rd(d, XCAN_ECR);
    *tec = ecr & 0xFFu;
    *rec = ecr >> 8 & 0xFFu;
}
