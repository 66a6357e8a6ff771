/* SPDX-License-Identifier: MIT
 * bt_sensor_model: a register-level model of the MT9V034 and MT9P031 image sensors as an I2C device,
 * written from their data sheets and the Linux drivers' register descriptions (docs/camera.md, rows
 * MTV-n and MTP-n), not from ps_baremetal's drivers. The digital twin's camera is this model (its
 * window, blanking and exposure decide what and when the twin streams); the tests of the sensor
 * drivers talk to it.
 *
 * What it models:
 * - the two-wire interface: its 7-bit address (else the address is not acknowledged), an 8-bit
 *   register address, 16-bit values MSB first; a register changes only when both of its bytes have
 *   arrived; the register address increments after each 16 bits, for writes and reads;
 * - the registers the drivers use, with their reset values; the chip version is read-only; a soft
 *   reset (MT9V034 R0x0C bit 0, MT9P031 R0x0D bit 0) restores the reset values;
 * - frame-synchronous registers: writes go to a pending copy; at the end of each frame's readout
 *   (FRAME_VALID falling, bt_sm_frame_end) the window, blanking and gain become live for the next
 *   frame; the exposure one frame later (it is already integrating);
 * - the frame the next readout produces (bt_sm_readout): window in image coordinates, row time,
 *   frame rows, exposure and gain in effect, whether output is on and automatic exposure/gain off;
 * - values a data sheet forbids (a window outside the array, a row time below the minimum) are
 *   counted in `violations` with the register, so a test can require none.
 */
#ifndef BT_SENSOR_MODEL_H
#define BT_SENSOR_MODEL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { BT_SM_MT9V034 = 0, BT_SM_MT9P031 = 1 };

typedef struct {
    uint32_t x0, y0, w, h;      /* image coordinates of the full frame */
    uint32_t row_clocks;        /* pixel clocks a row (active + horizontal blanking) */
    uint32_t frame_rows;        /* rows a frame (window + vertical blanking, stretched by a long exposure) */
    uint32_t frame_clocks;      /* pixel clocks a frame */
    uint32_t hblank_clocks;     /* pixel clocks of blanking after each row */
    uint32_t shutter_rows;      /* the exposure of this frame, rows */
    uint32_t gain_milli;        /* its analog gain, thousandths */
    int streaming;              /* output enabled (and not held in reset) */
    int auto_exposure;          /* automatic exposure or gain on (the tracker wants them off) */
    uint32_t pixclk_hz;         /* the pixel clock: the master clock, or the MT9P031's PLL output */
} bt_sm_frame;

typedef struct {
    int kind;
    uint8_t addr;
    uint32_t extclk_hz;         /* the master clock the board feeds it (0: the typical pixel clock) */
    uint16_t pending[256];      /* what the interface reads and writes */
    uint16_t live[256];         /* what the readout uses (frame-synchronous registers) */
    uint32_t shutter_next;      /* exposure latched at the last frame end, live at the next */
    uint32_t shutter_live;
    uint32_t frames;            /* frame ends seen */
    uint32_t transactions, nacks, writes;
    uint32_t violations;        /* writes of values the data sheet forbids */
    uint8_t last_violation;     /* the register of the last one */
} bt_sensor_model;

void bt_sm_init(bt_sensor_model *m, int kind, uint8_t addr);
/* One transaction addressed to addr: wlen bytes written, then (repeated start) rlen bytes read.
 * Returns 0, -1 when the address is not this device's (no acknowledge). */
int bt_sm_xfer(bt_sensor_model *m, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen);
/* The end of a frame's readout: pending frame-synchronous registers become live. */
void bt_sm_frame_end(bt_sensor_model *m);
/* The next frame as the live registers describe it. */
void bt_sm_readout(const bt_sensor_model *m, bt_sm_frame *f);

#ifdef __cplusplus
}
#endif
#endif
