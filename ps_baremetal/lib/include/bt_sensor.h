/* SPDX-License-Identifier: MIT
 * bt_sensor: the image sensor behind the camera input, controlled over I2C (bt_i2c.h). One struct of
 * operations per sensor model (bt_mt9v034.c, bt_mt9p031.c); the application sees only this interface:
 * the readout window, exposure and gain, the row and frame times, and when a change takes effect.
 * Register facts: docs/camera.md ("Sensor facts", rows MTV-n and MTP-n, with their sources).
 *
 * Coordinates are image pixels of the sensor's full frame: (0, 0) is its first active pixel as the
 * camera input sees it at full size. Windows are aligned as both data sheets and the Linux drivers
 * require (origin and size even) and kept inside the full frame.
 *
 * When a change takes effect (docs/camera.md, MTV-9, MTP-7): the sensor copies its registers at the
 * end of a frame's readout (FRAME_VALID falling). A window, blanking or gain written while frame k is
 * read out applies from frame k + 1 (window_latency 1); a write that completes between two frames
 * applies one frame later. The exposure applies one frame later still (exposure_latency 2).
 * Portable C11: no hardware, no OS.
 */
#ifndef BT_SENSOR_H
#define BT_SENSOR_H

#include <stdint.h>

#include "bt_i2c.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    BT_SENSOR_OK = 0,
    BT_SENSOR_BUS = -1,     /* an I2C transfer failed (bt_sensor.last_i2c says how) */
    BT_SENSOR_ID = -2,      /* the chip-version register does not name this sensor */
    BT_SENSOR_RANGE = -3,   /* a value outside what the sensor can do: nothing written */
    BT_SENSOR_STOPPED = -4  /* not started */
} bt_sensor_status;

typedef struct {
    uint32_t x0, y0, w, h;
} bt_sensor_window;

typedef struct bt_sensor bt_sensor;

typedef struct {
    const char *name;
    uint16_t chip_id;                /* chip-version register 0x00 */
    uint8_t addrs[4];                /* 7-bit I2C addresses it can have (0 ends the list) */
    uint32_t full_w, full_h;         /* the full frame */
    uint32_t max_x0, max_y0;         /* the largest window origin the start registers take (even) */
    uint32_t pixclk_hz;              /* the data sheets' typical pixel clock (master clock 0: this one) */
    uint32_t gain_min_milli, gain_max_milli;
    uint32_t shutter_max_rows;
    uint32_t window_latency, exposure_latency;  /* frames, see above */
    /* reset, disable automatic exposure and gain, master mode, output on */
    int (*start)(bt_sensor *s);
    /* write s->window with s->hblank and s->vblank (already aligned and in range) */
    int (*write_window)(bt_sensor *s);
    /* write s->shutter_rows */
    int (*write_shutter)(bt_sensor *s);
    /* the gain step nearest to milli (in range) and its register value */
    uint32_t (*gain_code)(uint32_t milli, uint32_t *applied_milli);
    int (*write_gain)(bt_sensor *s, uint32_t code);
    /* pixel clocks a row and rows a frame for the current settings (data-sheet formulas) */
    uint32_t (*row_clocks)(const bt_sensor *s);
    uint32_t (*frame_rows)(const bt_sensor *s);
    /* the smallest horizontal blanking for a window width (pixel clocks) */
    uint32_t (*min_hblank)(const bt_sensor *s, uint32_t w);
    uint32_t min_vblank, default_vblank;   /* rows */
    uint32_t frame_extra_clocks;           /* pixel clocks a frame beyond its rows */
} bt_sensor_ops;

struct bt_sensor {
    const bt_sensor_ops *ops;
    const bt_i2c_bus *bus;
    uint8_t addr;
    uint32_t extclk_hz;        /* the master clock the board gives the sensor (0: not known) */
    uint32_t pixclk_hz;        /* the pixel clock it runs at (from extclk_hz and its PLL, if any) */
    int started;
    bt_sensor_window window;   /* the window written last (aligned) */
    uint32_t hblank, vblank;   /* pixel clocks, rows: as the data sheets count them */
    uint32_t hblank_want, vblank_want;
    uint32_t exposure_us;      /* asked for */
    uint32_t shutter_rows;     /* written */
    uint32_t gain_milli;       /* applied */
    uint16_t win_regs[6];      /* the window registers as last written (only changed ones are written:
                                  a moving window is its origin, two registers, one short transfer) */
    int win_regs_valid;
    int last_i2c;              /* the last bus error (bt_i2c_status) */
    uint32_t i2c_errors;
};

extern const bt_sensor_ops bt_mt9v034_ops;
extern const bt_sensor_ops bt_mt9p031_ops;

/* Find a known sensor on the bus: every model's addresses, its chip-version register read. Starts it
 * (full window, the given exposure and gain). extclk_hz: the master clock the board feeds the sensor
 * (MT9V034: SYSCLK, its pixel clock; MT9P031: EXTCLK, from which its PLL makes a 96 MHz pixel clock,
 * bt_mt9p031_pll); 0: not known, the sensor is taken to run at the model's typical pixel clock.
 * Returns BT_SENSOR_OK, BT_SENSOR_ID when something answered with an unknown id, BT_SENSOR_RANGE for a
 * master clock the sensor cannot take, else BT_SENSOR_BUS. */
int bt_sensor_probe(bt_sensor *s, const bt_i2c_bus *bus, uint32_t extclk_hz, uint32_t exposure_us,
                    uint32_t gain_milli);
/* Bind to one model at one address and start it. */
int bt_sensor_open(bt_sensor *s, const bt_sensor_ops *ops, const bt_i2c_bus *bus, uint8_t addr,
                   uint32_t extclk_hz, uint32_t exposure_us, uint32_t gain_milli);

/* The MT9P031's PLL (MTP-10): pixel clock = extclk x m / (n x p1) with 6 <= extclk <= 27 MHz,
 * 2 <= extclk / n <= 13.5 MHz, 180 <= extclk x m / n <= 360 MHz, 16 <= m <= 255, 1 <= n <= 64,
 * p1 even and <= 128, pixel clock <= 96 MHz. The fastest pixel clock up to pix_hz (exact when the
 * ratio allows); BT_SENSOR_RANGE when extclk_hz is outside the PLL's input range. */
typedef struct {
    uint32_t m, n, p1;
    uint32_t pix_hz;
} bt_sensor_pll;
int bt_mt9p031_pll(uint32_t extclk_hz, uint32_t pix_hz, bt_sensor_pll *pll);
/* The window nearest to want that the sensor can read (aligned, at least 2 x 2, inside the frame),
 * written with the blanking it needs; *got is what was written. */
int bt_sensor_set_window(bt_sensor *s, const bt_sensor_window *want, bt_sensor_window *got);
/* Exposure in microseconds: rows of the current row time (at least 1, at most the sensor's maximum). */
int bt_sensor_set_exposure(bt_sensor *s, uint32_t exposure_us);
/* Analog gain in thousandths (1000 = 1x), BT_SENSOR_RANGE outside the sensor's range. */
int bt_sensor_set_gain(bt_sensor *s, uint32_t gain_milli);
/* Blanking beyond the minimum the window needs (hblank pixel clocks, vblank rows); 0: the minimum. */
int bt_sensor_set_blanking(bt_sensor *s, uint32_t hblank, uint32_t vblank);
/* The current row and frame times in seconds (frame time = 1 / f_ROI). */
double bt_sensor_row_time(const bt_sensor *s);
double bt_sensor_frame_time(const bt_sensor *s);

/* 16-bit registers, MSB first, the register address auto-incrementing after each value (both
 * sensors' two-wire interface): n values from reg on, one transaction. */
int bt_sensor_write_regs(bt_sensor *s, uint8_t reg, const uint16_t *v, unsigned n);
/* a list of single-register writes in order (a start sequence); stops at the first error */
typedef struct {
    uint8_t reg;
    uint16_t v;
} bt_sensor_reg;
int bt_sensor_write_list(bt_sensor *s, const bt_sensor_reg *list, unsigned n);
int bt_sensor_read_reg(bt_sensor *s, uint8_t reg, uint16_t *v);

#ifdef __cplusplus
}
#endif
#endif
