/* SPDX-License-Identifier: MIT
 * bt_platform: the small interface between the application (bt_app) and where it runs.
 * One struct of operations per platform (ZedBoard, QEMU, Linux daemon, digital twin); the
 * application calls nothing else that depends on the platform.
 */
#ifndef BT_PLATFORM_H
#define BT_PLATFORM_H

#include <stddef.h>
#include <stdint.h>

#include "bt_can_proto.h"
#include "bt_i2c.h"

#ifdef __cplusplus
extern "C" {
#endif

/* the CAN controller's health for the status report (TRACKER_STATUS, LINK_STATUS) */
typedef struct {
    uint32_t tec, rec;          /* its error counters */
    uint32_t errors, bus_off;   /* error interrupts, bus-off events */
    uint32_t state;             /* 0 stopped, 1 error active, 2 error warning, 3 error passive, 4 bus off */
    uint32_t up;                /* 1: on the bus */
    uint32_t state_changes, init_failures, restarts;
} bt_can_health;

typedef struct {
    void *ctx;
    /* the BLOB IP's registers (byte offsets of bt_regs.h) */
    uint32_t (*ip_read)(void *ctx, uint32_t offset);
    void (*ip_write)(void *ctx, uint32_t offset, uint32_t value);
    /* CAN: 0 when queued, -1 when the transmit queue is full (the application counts it) */
    int (*can_send)(void *ctx, const bt_can_frame *f);
    /* CAN: 1 and a frame, or 0 when none is waiting */
    int (*can_recv)(void *ctx, bt_can_frame *f);
    /* the CAN controller's state for the status report (may be NULL) */
    void (*can_status)(void *ctx, bt_can_health *h);
    /* a new CAN bit rate: 0, or -1 when the platform cannot set it (the application then refuses the
     * parameter; may be NULL: the same) */
    int (*can_set_bitrate)(void *ctx, uint32_t bitrate);
    /* UART: received bytes (returns how many), and text to send (may drop when the ring is full:
     * returns the bytes taken) */
    size_t (*uart_read)(void *ctx, uint8_t *buf, size_t max);
    size_t (*uart_write)(void *ctx, const char *text, size_t len);
    /* a free-running time stamp in nanoseconds */
    uint64_t (*time_ns)(void *ctx);
    /* UART receive errors (framing, parity, overrun) since start (may be NULL) */
    uint32_t (*uart_errors)(void *ctx);
    /* the camera sensor's I2C bus (may be NULL). With a sensor found on it (bt_sensor_probe: MT9V034,
     * MT9P031) the application sets the sensor's readout window, exposure and gain through the
     * sensor driver: the IP sees frames of the window's size, and a smaller window is a shorter frame
     * (the fast-tracking update rate of thesis 5.1.2). Without one (a camera whose window cannot be
     * set) the camera reads the whole sensor and the IP's ROI filter selects. camera_extclk_hz: the
     * master clock the board feeds the sensor (MT9V034 SYSCLK, MT9P031 EXTCLK: bt_sensor_probe), 0
     * when not known (the sensor is taken to run at its typical pixel clock). */
    const bt_i2c_bus *camera_i2c;
    uint32_t camera_extclk_hz;
} bt_platform;

#ifdef __cplusplus
}
#endif
#endif
