/* SPDX-License-Identifier: MIT
 * can_xcan (ZedBoard build): CAN0 through EMIO (docs/pl/top.md): SLCR clock and reset, then the
 * xcan driver on the controller's registers. */
#include "xcan.h"
#include "zynq.h"

static uint32_t mmio_rd(void *ctx, uint32_t off) { return REG32((uintptr_t)ctx + off); }
static void mmio_wr(void *ctx, uint32_t off, uint32_t v) { REG32((uintptr_t)ctx + off) = v; }
static uint64_t now_us(void *ctx) { return (void)ctx, gtimer_now() / (gtimer_hz / 1000000u); }

/* IO PLL 1000 MHz / 14 / 3 = 23.8 MHz (the ZC702's CAN_CLK_CTRL value) */
static xcan_dev can0 = {mmio_rd, mmio_wr, now_us, (void *)ZYNQ_CAN0, 1000000000u / 42u, 0, 0, 0, 0, 0, 0, 0, 0};

int bt_can_init(uint32_t bitrate);
int bt_can_init(uint32_t bitrate) {
    REG32(ZYNQ_SLCR + 0x008) = 0xDF0Du;           /* unlock */
    REG32(ZYNQ_SLCR + 0x12C) |= 1u << 16;         /* APER_CLK_CTRL: CAN0 */
    REG32(ZYNQ_SLCR + 0x15C) = 0x00300E01u;       /* CAN_CLK_CTRL: IO PLL / 14 / 3, CAN0 clock on */
    REG32(ZYNQ_SLCR + 0x220) = 0x5u;              /* CAN_RST_CTRL: CAN0 CPU1x and reference in reset */
    REG32(ZYNQ_SLCR + 0x220) = 0x0u;
    REG32(ZYNQ_SLCR + 0x004) = 0x767Bu;           /* lock */
    return xcan_init(&can0, bitrate) == XCAN_OK ? 0 : -1;
}

int bt_can_send(const bt_can_frame *f);
int bt_can_send(const bt_can_frame *f) { return xcan_send(&can0, f) == XCAN_OK ? 0 : -1; }

int bt_can_recv(bt_can_frame *f);
int bt_can_recv(bt_can_frame *f) {
    xcan_service(&can0);
    return xcan_recv(&can0, f) == XCAN_OK ? 1 : 0;
}

void bt_can_state(uint32_t *tec, uint32_t *rec, uint32_t *errors, uint32_t *bus_off);
void bt_can_state(uint32_t *tec, uint32_t *rec, uint32_t *errors, uint32_t *bus_off) {
    xcan_counters(&can0, tec, rec);
    *errors = can0.errors;
    *bus_off = can0.bus_off;
}
