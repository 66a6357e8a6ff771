/* SPDX-License-Identifier: MIT
 * bt_mt9p031: onsemi (Aptina) MT9P031, 2592 x 1944, 2.2 um pixels (the thesis' second camera).
 * Facts (docs/camera.md, rows MTP-1..MTP-9): Linux drivers/media/i2c/mt9p031.c (register map, sizes
 * written minus one, chip id 0x1801, reset and start sequence, minimum horizontal blanking 450, the
 * gain stages), the MT9P031 data sheet (addresses, the frame a write takes effect, frame rates of its
 * Table 10), PixeLink's readout-timing note for this sensor (row time, minimum vertical blanking).
 * Image coordinates: (0, 0) is column 16, row 54, the driver's default window of 2592 x 1944.
 * The pixel clock (MTP-10): EXTCLK up to 27 MHz through the PLL to 96 MHz, above that EXTCLK itself
 * (the PLL off); an unknown EXTCLK (0) leaves the PLL as the board set it, at the typical 96 MHz. */
#include "bt_sensor.h"

enum {
    R_ROW_START = 0x01, R_OUTPUT_CONTROL = 0x07, R_SHUTTER_UPPER = 0x08, R_PIXEL_CLOCK = 0x0A, R_RESTART = 0x0B,
    R_RST = 0x0D, R_READ_MODE_2 = 0x20, R_ROW_ADDRESS_MODE = 0x22, R_GLOBAL_GAIN = 0x35,
    R_PLL_CONTROL = 0x10, R_PLL_CONFIG_1 = 0x11, R_PLL_CONFIG_2 = 0x12, PLL_PWROFF = 0x0050, PLL_PWRON = 0x0051,
    PLL_USEPLL = 0x0002,
    OUTPUT_CONTROL_DEF = 0x1F82, READ_MODE_2_ROW_BLC = 1u << 6, FRAME_RESTART = 1u << 0,
    COLUMN_OFFSET = 16, ROW_OFFSET = 54, HBLANK_MIN = 450, ROW_MIN_HALF = 41 + 346 + 99
};

/* MTP-10 (Linux mt9p031.c, mt9p031_clk_setup's PLL limits, and aptina-pll.c: an even P1) */
#define EXT_MIN 6000000u
#define EXT_MAX 27000000u
#define EXTCLK_MAX 96000000u /* without the PLL: the pixel clock's own limit */
#define INT_MIN 2000000u
#define INT_MAX 13500000u
#define VCO_MIN 180000000u
#define VCO_MAX 360000000u

int bt_mt9p031_pll(uint32_t extclk_hz, uint32_t pix_hz, bt_sensor_pll *pll) {
    if (extclk_hz < EXT_MIN || extclk_hz > EXT_MAX || pix_hz == 0) return BT_SENSOR_RANGE;
    if (pix_hz > EXTCLK_MAX) pix_hz = EXTCLK_MAX;
    bt_sensor_pll best = {0, 0, 0, 0};
    for (uint32_t n = 1; n <= 64; n++) {
        if (extclk_hz / n > INT_MAX || extclk_hz < INT_MIN * n) continue; /* the PLL's input after N */
        for (uint32_t p1 = 2; p1 <= 128; p1 += 2) {
            /* the largest M whose pixel clock stays at or below pix_hz */
            uint64_t m = (uint64_t)pix_hz * n * p1 / extclk_hz;
            if (m > 255) m = 255;
            if (m < 16) continue;
            const uint64_t vco = (uint64_t)extclk_hz * m / n;
            if (vco < VCO_MIN || vco > VCO_MAX) continue;
            const uint32_t pix = (uint32_t)((uint64_t)extclk_hz * m / ((uint64_t)n * p1));
            if ((uint64_t)extclk_hz * m == (uint64_t)pix_hz * n * p1) { /* exact: the first (smallest N, P1) */
                *pll = (bt_sensor_pll){(uint32_t)m, n, p1, pix_hz};
                return BT_SENSOR_OK;
            }
            if (pix > best.pix_hz) best = (bt_sensor_pll){(uint32_t)m, n, p1, pix};
        }
    }
    if (!best.pix_hz) return BT_SENSOR_RANGE;
    *pll = best;
    return BT_SENSOR_OK;
}

/* the pixel clock from EXTCLK; the PLL is set up as Linux does (mt9p031_pll_enable): powered, its
 * dividers written, at least 1 ms to lock, then used. The portable driver has no timer: the lock time
 * is nine chip-version reads, each at least 48 bits at the sensor's 400 kHz maximum (120 us) */
/* (start() has refused an EXTCLK outside 6..96 MHz) */
static int clock(bt_sensor *s) {
    if (!s->extclk_hz) return BT_SENSOR_OK; /* unknown: as the board set it */
    if (s->extclk_hz > EXT_MAX) {
        const bt_sensor_reg off[] = {{R_PLL_CONTROL, PLL_PWROFF}};
        s->pixclk_hz = s->extclk_hz;
        return bt_sensor_write_list(s, off, 1);
    }
    bt_sensor_pll p;
    int r = bt_mt9p031_pll(s->extclk_hz, EXTCLK_MAX, &p);
    if (r != BT_SENSOR_OK) return r;
    const bt_sensor_reg on[] = {{R_PLL_CONTROL, PLL_PWRON},
                                {R_PLL_CONFIG_1, (uint16_t)(p.m << 8 | (p.n - 1))},
                                {R_PLL_CONFIG_2, (uint16_t)(p.p1 - 1)}};
    if ((r = bt_sensor_write_list(s, on, 3)) != BT_SENSOR_OK) return r;
    for (int i = 0; i < 9; i++) {
        uint16_t id = 0;
        if ((r = bt_sensor_read_reg(s, 0x00, &id)) != BT_SENSOR_OK) return r;
        if (id != s->ops->chip_id) return BT_SENSOR_ID;
    }
    const bt_sensor_reg use[] = {{R_PLL_CONTROL, PLL_PWRON | PLL_USEPLL}};
    if ((r = bt_sensor_write_list(s, use, 1)) != BT_SENSOR_OK) return r;
    s->pixclk_hz = p.pix_hz;
    return BT_SENSOR_OK;
}

static int start(bt_sensor *s) {
    if (s->extclk_hz > EXTCLK_MAX || (s->extclk_hz && s->extclk_hz < EXT_MIN)) return BT_SENSOR_RANGE;
    static const bt_sensor_reg seq[] = {
        {R_RST, 1}, {R_RST, 0},                            /* reset (Linux mt9p031_reset) */
        {R_PIXEL_CLOCK, 0},                                /* pixel clock undivided */
        {R_READ_MODE_2, READ_MODE_2_ROW_BLC},              /* no mirroring, row black-level calibration */
        {R_ROW_ADDRESS_MODE, 0}, {R_ROW_ADDRESS_MODE + 1, 0},  /* no binning, no skipping */
        {R_OUTPUT_CONTROL, OUTPUT_CONTROL_DEF},            /* chip enable */
        {R_RESTART, FRAME_RESTART},                        /* start a frame (Linux s_stream) */
    };
    const int r = bt_sensor_write_list(s, seq, sizeof seq / sizeof seq[0]);
    return r != BT_SENSOR_OK ? r : clock(s); /* Linux s_stream: the PLL last */
}

/* R0x01..R0x06: row start, column start, height - 1, width - 1, hblank - 1, vblank - 1; one register a
 * transaction, as Linux writes them (its data sheet's auto-increment is not relied on) */
static int write_window(bt_sensor *s) {
    const uint16_t v[6] = {(uint16_t)(s->window.y0 + ROW_OFFSET), (uint16_t)(s->window.x0 + COLUMN_OFFSET),
                           (uint16_t)(s->window.h - 1), (uint16_t)(s->window.w - 1), (uint16_t)(s->hblank - 1),
                           (uint16_t)(s->vblank - 1)};
    for (unsigned i = 0; i < 6; i++) {
        if (s->win_regs_valid && v[i] == s->win_regs[i]) continue; /* only what changed */
        const int r = bt_sensor_write_regs(s, (uint8_t)(R_ROW_START + i), &v[i], 1);
        if (r != BT_SENSOR_OK) {
            s->win_regs_valid = 0;
            return r;
        }
        s->win_regs[i] = v[i];
    }
    s->win_regs_valid = 1;
    return BT_SENSOR_OK;
}

/* R0x08 (bits 19:16), then R0x09 (bits 15:0), as Linux writes them */
static int write_shutter(bt_sensor *s) {
    const uint16_t hi = (uint16_t)(s->shutter_rows >> 16), lo = (uint16_t)s->shutter_rows;
    const int r = bt_sensor_write_regs(s, R_SHUTTER_UPPER, &hi, 1);
    return r != BT_SENSOR_OK ? r : bt_sensor_write_regs(s, R_SHUTTER_UPPER + 1, &lo, 1);
}

/* R0x35 in eighths (8 = 1x .. 1024 = 128x), as Linux encodes it: up to 4x the second analog stage
 * (steps of 1/8), to 8x with the first stage doubled (steps of 1/4), beyond that the digital stage
 * (steps of 1) */
static uint32_t gain_code(uint32_t milli, uint32_t *applied) {
    uint32_t val = (milli * 8 + 500) / 1000, code;
    if (val < 8) val = 8;
    if (val > 1024) val = 1024;
    if (val <= 32) {
        code = val;
    } else if (val <= 64) {
        val &= ~1u;
        code = 1u << 6 | val >> 1;
    } else {
        val &= ~7u;
        code = (val - 64) << 5 | 1u << 6 | 32u;
    }
    *applied = val * 1000 / 8;
    return code;
}

static int write_gain(bt_sensor *s, uint32_t code) {
    const uint16_t v = (uint16_t)code;
    return bt_sensor_write_regs(s, R_GLOBAL_GAIN, &v, 1);
}

/* t_ROW = 2 t_PIXCLK max(W / 2 + HB, 41 + 346 + 99) (no binning) */
static uint32_t row_clocks(const bt_sensor *s) {
    const uint32_t half = s->window.w / 2 + s->hblank;
    return 2 * (half > ROW_MIN_HALF ? half : ROW_MIN_HALF);
}

/* window rows + vertical blanking; a longer exposure stretches the blanking */
static uint32_t frame_rows(const bt_sensor *s) {
    const uint32_t rows = s->window.h + s->vblank;
    return rows > s->shutter_rows ? rows : s->shutter_rows;
}

static uint32_t min_hblank(const bt_sensor *s, uint32_t w) {
    (void)s, (void)w;
    return HBLANK_MIN;
}

const bt_sensor_ops bt_mt9p031_ops = {
    .name = "MT9P031", .chip_id = 0x1801, .addrs = {0x5D, 0x48, 0, 0}, .full_w = 2592, .full_h = 1944,
    .max_x0 = 2590, .max_y0 = 1942, /* R0x02 <= 2750, R0x01 <= 2004 (Linux): the frame limits first */
    .pixclk_hz = 96000000u, .gain_min_milli = 1000, .gain_max_milli = 128000, .shutter_max_rows = 1048575,
    .window_latency = 1, .exposure_latency = 2, .start = start, .write_window = write_window,
    .write_shutter = write_shutter, .gain_code = gain_code, .write_gain = write_gain, .row_clocks = row_clocks,
    .frame_rows = frame_rows, .min_hblank = min_hblank, .min_vblank = 9, .default_vblank = 26,
    .frame_extra_clocks = 0,
};
