/* SPDX-License-Identifier: MIT
 * xcan: driver of the Zynq-7000 CAN controller (CAN0/CAN1, UG585 chapter 18). Register access
 * goes through the device's operations, so the same code drives the hardware and, in the tests,
 * a model of the controller's documented behaviour. Every call returns; waits have time limits. */
#ifndef BT_XCAN_H
#define BT_XCAN_H

#include <stdint.h>

#include "bt_can_proto.h"

typedef struct {
    uint32_t (*rd)(void *ctx, uint32_t off);
    void (*wr)(void *ctx, uint32_t off, uint32_t v);
    uint64_t (*now_us)(void *ctx);
    void *ctx;
    uint32_t ref_hz;                 /* the controller's reference clock */
    /* state and counters */
    uint32_t bitrate, tx_ok, rx_ok, errors, bus_off, rx_overflow, arbitration_lost, recoveries;
} xcan_dev;

typedef enum {
    XCAN_OK = 0, XCAN_TIMEOUT = -1, XCAN_BAD_BITRATE = -2, XCAN_TX_FULL = -3, XCAN_EMPTY = -4, XCAN_BUS_OFF = -5
} xcan_status;

enum {
    XCAN_SRR = 0x00, XCAN_MSR = 0x04, XCAN_BRPR = 0x08, XCAN_BTR = 0x0C, XCAN_ECR = 0x10, XCAN_ESR = 0x14,
    XCAN_SR = 0x18, XCAN_ISR = 0x1C, XCAN_IER = 0x20, XCAN_ICR = 0x24, XCAN_TXID = 0x30, XCAN_TXDLC = 0x34,
    XCAN_TXDW1 = 0x38, XCAN_TXDW2 = 0x3C, XCAN_RXID = 0x50, XCAN_RXDLC = 0x54, XCAN_RXDW1 = 0x58,
    XCAN_RXDW2 = 0x5C, XCAN_AFR = 0x60, XCAN_AFMR1 = 0x64, XCAN_AFIR1 = 0x68
};
enum {
    XCAN_SRR_SRST = 1u << 0, XCAN_SRR_CEN = 1u << 1,
    XCAN_SR_CONFIG = 1u << 0, XCAN_SR_NORMAL = 1u << 3, XCAN_SR_ESTAT_SHIFT = 7, XCAN_SR_TXFLL = 1u << 10,
    XCAN_IXR_ARBLST = 1u << 0, XCAN_IXR_TXOK = 1u << 1, XCAN_IXR_RXOK = 1u << 4, XCAN_IXR_RXOFLW = 1u << 6,
    XCAN_IXR_RXNEMP = 1u << 7, XCAN_IXR_ERROR = 1u << 8, XCAN_IXR_BSOFF = 1u << 9
};

/* reset, bit timing for 125k/250k/500k/1M (12 time quanta, sample point 75 %), normal mode */
xcan_status xcan_init(xcan_dev *d, uint32_t bitrate);
/* queue a frame; XCAN_TX_FULL when the transmit FIFO is full (back-pressure to the caller) */
xcan_status xcan_send(xcan_dev *d, const bt_can_frame *f);
/* one received frame, or XCAN_EMPTY */
xcan_status xcan_recv(xcan_dev *d, bt_can_frame *f);
/* the interrupt status: counts errors, overflows, bus-off (and recovers from it) */
void xcan_service(xcan_dev *d);
void xcan_counters(xcan_dev *d, uint32_t *tec, uint32_t *rec);
/* accept only standard identifier `id` (mask 0x7FF) in filter 1, or everything when id < 0 */
xcan_status xcan_filter(xcan_dev *d, int32_t id);

#endif
