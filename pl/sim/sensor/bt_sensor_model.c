/* SPDX-License-Identifier: MIT
 * bt_sensor_model: see bt_sensor_model.h. Register facts: docs/camera.md (MTV-n, MTP-n). */
#include "bt_sensor_model.h"

#include <string.h>

/* --- MT9V034 (Linux mt9v032.c; MT9V022/MT9V024/MT9V032 data sheets) --- */
enum {
    V_CHIP = 0x00, V_COL = 0x01, V_ROW = 0x02, V_HEIGHT = 0x03, V_WIDTH = 0x04, V_HBLANK = 0x05, V_VBLANK = 0x06,
    V_CHIP_CONTROL = 0x07, V_SHUTTER = 0x0B, V_RESET = 0x0C, V_READ_MODE = 0x0D, V_GAIN = 0x35, V_AEC_AGC = 0xAF,
    V_ARRAY_W = 753, V_ARRAY_H = 485, V_MIN_ROW = 690, V_MIN_HBLANK = 61
};
/* --- MT9P031 (Linux mt9p031.c; MT9P031 data sheet; PixeLink's readout timing note) --- */
enum {
    P_CHIP = 0x00, P_ROW = 0x01, P_COL = 0x02, P_HEIGHT = 0x03, P_WIDTH = 0x04, P_HBLANK = 0x05, P_VBLANK = 0x06,
    P_OUTPUT = 0x07, P_SHUTTER_HI = 0x08, P_SHUTTER_LO = 0x09, P_RST = 0x0D, P_GAIN = 0x35,
    P_PLL_CONTROL = 0x10, P_PLL_CONFIG_1 = 0x11, P_PLL_CONFIG_2 = 0x12, P_PLL_PWRON = 1, P_PLL_USE = 2,
    P_ARRAY_W = 2752, P_ARRAY_H = 2004, P_HB_MIN = 450, P_VB_MIN = 9, P_ROW_MIN_HALF = 41 + 346 + 99
};

static void reset_values(bt_sensor_model *m) {
    memset(m->pending, 0, sizeof m->pending);
    uint16_t *r = m->pending;
    if (m->kind == BT_SM_MT9V034) {
        r[V_CHIP] = 0x1324, r[V_COL] = 1, r[V_ROW] = 5, r[V_HEIGHT] = 480, r[V_WIDTH] = 752, r[V_HBLANK] = 94;
        r[V_VBLANK] = 45, r[V_CHIP_CONTROL] = 0x0388, r[V_SHUTTER] = 480, r[V_READ_MODE] = 0x0300, r[V_GAIN] = 16;
        r[V_AEC_AGC] = 0x0003; /* automatic exposure and gain on */
    } else {
        r[P_CHIP] = 0x1801, r[P_ROW] = 54, r[P_COL] = 16, r[P_HEIGHT] = 1943, r[P_WIDTH] = 2591, r[P_HBLANK] = 0;
        r[P_VBLANK] = 25, r[P_OUTPUT] = 0x1F82, r[P_SHUTTER_HI] = 0, r[P_SHUTTER_LO] = 1943, r[0x20] = 0x0040;
        r[P_GAIN] = 8, r[P_PLL_CONTROL] = 0x0050; /* the PLL off and bypassed (Linux MT9P031_PLL_CONTROL_DEF) */
    }
    memcpy(m->live, m->pending, sizeof m->live);
}

static uint32_t shutter_of(const bt_sensor_model *m, const uint16_t *r) {
    return m->kind == BT_SM_MT9V034 ? r[V_SHUTTER] : (uint32_t)(r[P_SHUTTER_HI] & 0xF) << 16 | r[P_SHUTTER_LO];
}

void bt_sm_init(bt_sensor_model *m, int kind, uint8_t addr) {
    memset(m, 0, sizeof *m);
    m->kind = kind, m->addr = addr;
    reset_values(m);
    m->shutter_next = m->shutter_live = shutter_of(m, m->live);
}

static int frame_synchronous(const bt_sensor_model *m, uint8_t reg) {
    if (m->kind == BT_SM_MT9V034)
        return (reg >= V_COL && reg <= V_VBLANK) || reg == V_READ_MODE || reg == V_GAIN || reg == V_SHUTTER;
    return (reg >= P_ROW && reg <= P_VBLANK) || reg == P_GAIN || reg == P_SHUTTER_HI || reg == P_SHUTTER_LO ||
           reg == 0x20 || reg == 0x22 || reg == 0x23;
}

static void violation(bt_sensor_model *m, uint8_t reg) { m->violations++, m->last_violation = reg; }

/* a value the data sheet does not allow for this register (given the others pending) */
static void check(bt_sensor_model *m, uint8_t reg, uint16_t v) {
    if (m->kind == BT_SM_MT9V034) {
        if ((reg == V_COL && (v < 1 || v > 752)) || (reg == V_ROW && (v < 4 || v > 482)) ||
            (reg == V_HEIGHT && (v < 1 || v > 480)) || (reg == V_WIDTH && (v < 1 || v > 752)) ||
            (reg == V_HBLANK && (v < V_MIN_HBLANK || v > 1023)) || (reg == V_VBLANK && (v < 2 || v > 32288)) ||
            (reg == V_SHUTTER && v > 32765) || (reg == V_GAIN && (v < 16 || v > 64)))
            violation(m, reg);
    } else {
        if ((reg == P_ROW && (v > 2004 || (v & 1))) || (reg == P_COL && (v > 2750 || (v & 1))) ||
            (reg == P_HEIGHT && (v < 1 || v > 2005)) || (reg == P_WIDTH && (v < 1 || v > 2751)) ||
            (reg == P_HBLANK && (v + 1u < P_HB_MIN || v > 4095)) || (reg == P_VBLANK && v > 4095) ||
            (reg == P_SHUTTER_HI && v > 0xF))
            violation(m, reg);
    }
}

/* the live window as a whole: inside the array, a row long enough (checked when it becomes live) */
static void check_live(bt_sensor_model *m) {
    const uint16_t *r = m->live;
    if (m->kind == BT_SM_MT9V034) {
        if ((uint32_t)r[V_COL] + r[V_WIDTH] > V_ARRAY_W || (uint32_t)r[V_ROW] + r[V_HEIGHT] > V_ARRAY_H)
            violation(m, V_WIDTH);
        if ((uint32_t)r[V_WIDTH] + r[V_HBLANK] < V_MIN_ROW) violation(m, V_HBLANK);
    } else {
        if ((uint32_t)r[P_COL] + r[P_WIDTH] + 1u > P_ARRAY_W || (uint32_t)r[P_ROW] + r[P_HEIGHT] + 1u > P_ARRAY_H)
            violation(m, P_WIDTH);
    }
}

/* MTP-10: the PLL's output for its registers and EXTCLK; 0 when outside the limits */
static uint32_t p031_pll_hz(const bt_sensor_model *m) {
    const uint64_t ext = m->extclk_hz, mul = m->pending[P_PLL_CONFIG_1] >> 8;
    const uint64_t n = (m->pending[P_PLL_CONFIG_1] & 0x3Fu) + 1u, p1 = (m->pending[P_PLL_CONFIG_2] & 0x7Fu) + 1u;
    if (ext < 6000000u || ext > 27000000u || mul < 16 || ext / n > 13500000u || ext < 2000000u * n) return 0;
    const uint64_t vco = ext * mul / n, pix = ext * mul / (n * p1);
    return vco < 180000000u || vco > 360000000u || pix > 96000000u ? 0 : (uint32_t)pix;
}

static void write_reg(bt_sensor_model *m, uint8_t reg, uint16_t v) {
    m->writes++;
    if (reg == 0x00) return; /* chip version: read-only */
    check(m, reg, v);
    if (m->kind == BT_SM_MT9P031 && reg == P_PLL_CONTROL && (v & P_PLL_USE) &&
        (!(m->pending[P_PLL_CONTROL] & P_PLL_PWRON) || !(v & P_PLL_PWRON) || !p031_pll_hz(m)))
        violation(m, reg); /* used before it was powered (no time to lock), or set outside its limits */
    if ((m->kind == BT_SM_MT9V034 && reg == V_RESET) || (m->kind == BT_SM_MT9P031 && reg == P_RST)) {
        if (v & 1) {
            reset_values(m);
            m->shutter_next = m->shutter_live = shutter_of(m, m->live);
        }
        m->pending[reg] = m->live[reg] = v;
        return;
    }
    m->pending[reg] = v;
    if (!frame_synchronous(m, reg)) m->live[reg] = v;
}

int bt_sm_xfer(bt_sensor_model *m, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen) {
    if (addr != m->addr) {
        m->nacks++;
        return -1;
    }
    m->transactions++;
    uint8_t ptr = 0;
    if (wlen >= 1) {
        ptr = w[0];
        for (size_t i = 1; i + 1 < wlen; i += 2, ptr++) write_reg(m, ptr, (uint16_t)(w[i] << 8 | w[i + 1]));
        /* a trailing single byte changes nothing: a register takes both of its bytes or none */
    }
    for (size_t i = 0; i < rlen; i++) {
        const uint16_t v = m->pending[ptr];
        r[i] = (i & 1) ? (uint8_t)v : (uint8_t)(v >> 8);
        if (i & 1) ptr++;
    }
    return 0;
}

void bt_sm_frame_end(bt_sensor_model *m) {
    m->frames++;
    m->shutter_live = m->shutter_next;            /* latched a frame ago: this frame integrated with it */
    for (int reg = 0; reg < 256; reg++)
        if (frame_synchronous(m, (uint8_t)reg)) m->live[reg] = m->pending[reg];
    m->shutter_next = shutter_of(m, m->live);
    check_live(m);
}

static uint32_t p031_gain_milli(uint16_t code) {
    const uint32_t analog = (code & 0x3Fu) * ((code >> 6 & 1u) ? 2u : 1u), digital = 8u + (code >> 8 & 0x7Fu);
    return analog * digital * 1000u / 64u;
}

void bt_sm_readout(const bt_sensor_model *m, bt_sm_frame *f) {
    const uint16_t *r = m->live;
    memset(f, 0, sizeof *f);
    f->shutter_rows = m->shutter_live;
    if (m->kind == BT_SM_MT9V034) {
        f->x0 = r[V_COL] >= 1 ? r[V_COL] - 1u : 0, f->y0 = r[V_ROW] >= 5 ? r[V_ROW] - 5u : 0;
        f->w = r[V_WIDTH], f->h = r[V_HEIGHT];
        const uint32_t row = (uint32_t)r[V_WIDTH] + r[V_HBLANK];
        f->row_clocks = row > V_MIN_ROW ? row : V_MIN_ROW;
        const uint32_t rows = (uint32_t)r[V_HEIGHT] + r[V_VBLANK], exposed = f->shutter_rows + 2;
        f->frame_rows = rows > exposed ? rows : exposed;
        f->frame_clocks = f->frame_rows * f->row_clocks + 4;
        f->gain_milli = r[V_GAIN] * 1000u / 16u;
        f->streaming = (r[V_CHIP_CONTROL] & (1u << 7)) && !(r[V_RESET] & 1);
        f->auto_exposure = (m->pending[V_AEC_AGC] & 3u) != 0;
        f->pixclk_hz = m->extclk_hz ? m->extclk_hz : 26660000u; /* PIXCLK follows SYSCLK (MTV-8) */
    } else {
        f->x0 = r[P_COL] >= 16 ? r[P_COL] - 16u : 0, f->y0 = r[P_ROW] >= 54 ? r[P_ROW] - 54u : 0;
        f->w = r[P_WIDTH] + 1u, f->h = r[P_HEIGHT] + 1u;
        const uint32_t hb = r[P_HBLANK] + 1u > P_HB_MIN ? r[P_HBLANK] + 1u : P_HB_MIN;
        const uint32_t half = f->w / 2 + hb;
        f->row_clocks = 2 * (half > P_ROW_MIN_HALF ? half : P_ROW_MIN_HALF);
        const uint32_t vb = r[P_VBLANK] + 1u > P_VB_MIN ? r[P_VBLANK] + 1u : P_VB_MIN, rows = f->h + vb;
        f->frame_rows = rows > f->shutter_rows ? rows : f->shutter_rows;
        f->frame_clocks = f->frame_rows * f->row_clocks;
        f->gain_milli = p031_gain_milli(r[P_GAIN]);
        f->streaming = (r[P_OUTPUT] & 2u) && !(r[P_RST] & 1);
        f->auto_exposure = 0;
        /* MTP-10: with the PLL in use its output, else EXTCLK itself (0: the typical 96 MHz) */
        if ((r[P_PLL_CONTROL] & (P_PLL_PWRON | P_PLL_USE)) == (P_PLL_PWRON | P_PLL_USE))
            f->pixclk_hz = p031_pll_hz(m);
        else
            f->pixclk_hz = m->extclk_hz ? m->extclk_hz : 96000000u;
    }
    f->hblank_clocks = f->row_clocks - f->w;
}
