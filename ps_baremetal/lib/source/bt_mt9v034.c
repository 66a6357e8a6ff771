/* SPDX-License-Identifier: MIT
 * bt_mt9v034: onsemi (Aptina) MT9V034, 752 x 480, 6 um pixels (the thesis' first camera).
 * Facts (docs/camera.md, rows MTV-1..MTV-10): Linux drivers/media/i2c/mt9v032.c (register map,
 * ranges, chip id 0x1324, reset and start sequence, minimum row time 690 and horizontal blanking 61),
 * the MT9V022/MT9V024/MT9V032 data sheets of the same family (addresses, 16-bit registers with
 * auto-increment, row and frame time, the frame a write takes effect).
 * Image coordinates: (0, 0) is column 1, row 5, the driver's default window of 752 x 480. */
#include "bt_sensor.h"

enum {
    R_CHIP_VERSION = 0x00, R_COLUMN_START = 0x01, R_CHIP_CONTROL = 0x07, R_TOTAL_SHUTTER = 0x0B,
    R_RESET = 0x0C, R_READ_MODE = 0x0D, R_ANALOG_GAIN = 0x35, R_ROW_NOISE_CORR = 0x70, R_AEC_AGC = 0xAF,
    CHIP_CONTROL_MASTER = 1u << 3, CHIP_CONTROL_DOUT = 1u << 7, CHIP_CONTROL_SEQUENTIAL = 1u << 8,
    READ_MODE_RESERVED = 0x0300, COLUMN_OFFSET = 1, ROW_OFFSET = 5, MIN_ROW_TIME = 690, MIN_HBLANK = 61
};

static int start(bt_sensor *s) {
    static const bt_sensor_reg seq[] = {
        {R_RESET, 1}, {R_RESET, 0},                      /* reset the chip, stop readout (Linux power_on) */
        {R_AEC_AGC, 0},                                  /* exposure and gain as written, not automatic */
        {R_ROW_NOISE_CORR, 0},                           /* as Linux: noise correction off */
        {R_READ_MODE, READ_MODE_RESERVED},               /* no binning, no flips */
        {R_CHIP_CONTROL, CHIP_CONTROL_MASTER | CHIP_CONTROL_DOUT | CHIP_CONTROL_SEQUENTIAL},
    };
    return bt_sensor_write_list(s, seq, sizeof seq / sizeof seq[0]);
}

/* R0x01..R0x06: column start, row start, window height, width, blankings; the run of registers from
 * the first changed one to the last in one transaction (auto-increment, MTV-3) */
static int write_window(bt_sensor *s) {
    const uint16_t v[6] = {(uint16_t)(s->window.x0 + COLUMN_OFFSET), (uint16_t)(s->window.y0 + ROW_OFFSET),
                           (uint16_t)s->window.h, (uint16_t)s->window.w, (uint16_t)s->hblank, (uint16_t)s->vblank};
    int first = 0, last = 5;
    if (s->win_regs_valid) {
        while (first < 6 && v[first] == s->win_regs[first]) first++;
        if (first == 6) return BT_SENSOR_OK;
        while (v[last] == s->win_regs[last]) last--;
    }
    const int r = bt_sensor_write_regs(s, (uint8_t)(R_COLUMN_START + first), &v[first], (unsigned)(last - first + 1));
    s->win_regs_valid = r == BT_SENSOR_OK;
    for (int i = 0; i < 6; i++) s->win_regs[i] = v[i];
    return r;
}

static int write_shutter(bt_sensor *s) {
    const uint16_t v = (uint16_t)s->shutter_rows;
    return bt_sensor_write_regs(s, R_TOTAL_SHUTTER, &v, 1);
}

/* R0x35: 16 = 1x ... 64 = 4x */
static uint32_t gain_code(uint32_t milli, uint32_t *applied) {
    uint32_t code = (milli * 16 + 500) / 1000;
    if (code < 16) code = 16;
    if (code > 64) code = 64;
    *applied = code * 1000 / 16;
    return code;
}

static int write_gain(bt_sensor *s, uint32_t code) {
    const uint16_t v = (uint16_t)code;
    return bt_sensor_write_regs(s, R_ANALOG_GAIN, &v, 1);
}

/* row time = window width + horizontal blanking, master (pixel) clocks */
static uint32_t row_clocks(const bt_sensor *s) { return s->window.w + s->hblank; }

/* the frame: window rows + vertical blanking; a longer exposure stretches it to shutter + 2 rows */
static uint32_t frame_rows(const bt_sensor *s) {
    const uint32_t rows = s->window.h + s->vblank, exposed = s->shutter_rows + 2;
    return rows > exposed ? rows : exposed;
}

static uint32_t min_hblank(const bt_sensor *s, uint32_t w) {
    (void)s;
    return w + MIN_HBLANK >= MIN_ROW_TIME ? MIN_HBLANK : MIN_ROW_TIME - w;
}

const bt_sensor_ops bt_mt9v034_ops = {
    .name = "MT9V034", .chip_id = 0x1324, .addrs = {0x48, 0x4C, 0x58, 0x5C}, .full_w = 752, .full_h = 480,
    .max_x0 = 750, .max_y0 = 476, /* R0x01 <= 752, R0x02 <= 482 (Linux), even */
    .pixclk_hz = 26660000u, .gain_min_milli = 1000, .gain_max_milli = 4000, .shutter_max_rows = 32765,
    .window_latency = 1, .exposure_latency = 2, .start = start, .write_window = write_window,
    .write_shutter = write_shutter, .gain_code = gain_code, .write_gain = write_gain, .row_clocks = row_clocks,
    .frame_rows = frame_rows, .min_hblank = min_hblank, .min_vblank = 2, .default_vblank = 4,
    .frame_extra_clocks = 4,
};
