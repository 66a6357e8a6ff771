/* SPDX-License-Identifier: MIT
 * bt_sensor: the model-independent part of the sensor drivers (bt_sensor.h): register access,
 * window alignment, exposure in rows, probing. */
#include "bt_sensor.h"

#include <string.h>

const char *bt_i2c_status_name(int status) {
    switch (status) {
    case BT_I2C_OK: return "ok";
    case BT_I2C_NACK_ADDR: return "address not acknowledged";
    case BT_I2C_NACK_DATA: return "data not acknowledged";
    case BT_I2C_ARB_LOST: return "arbitration lost";
    case BT_I2C_TIMEOUT: return "timeout";
    case BT_I2C_BUSY: return "bus busy";
    case BT_I2C_ARG: return "bad transfer";
    default: return "unknown";
    }
}

static int bus_result(bt_sensor *s, int r) {
    if (r == BT_I2C_OK) return BT_SENSOR_OK;
    s->last_i2c = r;
    s->i2c_errors++;
    return BT_SENSOR_BUS;
}

int bt_sensor_write_regs(bt_sensor *s, uint8_t reg, const uint16_t *v, unsigned n) {
    uint8_t buf[1 + 2 * 7]; /* at most 15 bytes: one FIFO of the Zynq's I2C controller */
    if (n == 0 || n > 7) return BT_SENSOR_RANGE;
    buf[0] = reg;
    for (unsigned i = 0; i < n; i++) buf[1 + 2 * i] = (uint8_t)(v[i] >> 8), buf[2 + 2 * i] = (uint8_t)v[i];
    return bus_result(s, s->bus->xfer(s->bus->ctx, s->addr, buf, 1 + 2 * n, NULL, 0));
}

int bt_sensor_write_list(bt_sensor *s, const bt_sensor_reg *list, unsigned n) {
    for (unsigned i = 0; i < n; i++) {
        const int r = bt_sensor_write_regs(s, list[i].reg, &list[i].v, 1);
        if (r != BT_SENSOR_OK) return r;
    }
    return BT_SENSOR_OK;
}

int bt_sensor_read_reg(bt_sensor *s, uint8_t reg, uint16_t *v) {
    uint8_t r[2] = {0, 0};
    const int st = bus_result(s, s->bus->xfer(s->bus->ctx, s->addr, &reg, 1, r, 2));
    if (st == BT_SENSOR_OK) *v = (uint16_t)(r[0] << 8 | r[1]);
    return st;
}

double bt_sensor_row_time(const bt_sensor *s) { return (double)s->ops->row_clocks(s) / (double)s->pixclk_hz; }

double bt_sensor_frame_time(const bt_sensor *s) {
    const double clocks = (double)s->ops->frame_rows(s) * s->ops->row_clocks(s) + s->ops->frame_extra_clocks;
    return clocks / (double)s->pixclk_hz;
}

/* the shutter rows nearest to exposure_us at the current row time */
static uint32_t shutter_for(const bt_sensor *s, uint32_t exposure_us) {
    const uint64_t clocks = (uint64_t)exposure_us * s->pixclk_hz, row = s->ops->row_clocks(s);
    uint64_t rows = (clocks + row * 500000u) / (row * 1000000u);
    if (rows < 1) rows = 1;
    if (rows > s->ops->shutter_max_rows) rows = s->ops->shutter_max_rows;
    return (uint32_t)rows;
}

static int write_shutter_if_changed(bt_sensor *s) {
    const uint32_t rows = shutter_for(s, s->exposure_us);
    if (rows == s->shutter_rows) return BT_SENSOR_OK;
    const uint32_t old = s->shutter_rows;
    s->shutter_rows = rows;
    const int r = s->ops->write_shutter(s);
    if (r != BT_SENSOR_OK) s->shutter_rows = old;
    return r;
}

static uint32_t align_down(uint32_t v) { return v & ~1u; }

int bt_sensor_set_window(bt_sensor *s, const bt_sensor_window *want, bt_sensor_window *got) {
    if (!s->started) return BT_SENSOR_STOPPED;
    const bt_sensor_ops *o = s->ops;
    if (want->w == 0 || want->h == 0 || want->x0 >= o->full_w || want->y0 >= o->full_h) return BT_SENSOR_RANGE;
    bt_sensor_window w;
    /* origin down to even, the far edge up to odd (sizes even), at least 2 x 2, inside the frame */
    uint32_t x1 = want->x0 + want->w - 1, y1 = want->y0 + want->h - 1;
    if (x1 >= o->full_w || x1 < want->x0) x1 = o->full_w - 1;
    if (y1 >= o->full_h || y1 < want->y0) y1 = o->full_h - 1;
    w.x0 = align_down(want->x0), w.y0 = align_down(want->y0);
    if (w.x0 > o->max_x0) w.x0 = o->max_x0; /* a start register's limit: the window grows to cover */
    if (w.y0 > o->max_y0) w.y0 = o->max_y0;
    w.w = ((x1 - w.x0) | 1u) + 1, w.h = ((y1 - w.y0) | 1u) + 1;
    if (w.x0 + w.w > o->full_w) w.x0 = o->full_w - w.w;
    if (w.y0 + w.h > o->full_h) w.y0 = o->full_h - w.h;
    const bt_sensor_window old = s->window;
    const uint32_t old_hb = s->hblank, old_vb = s->vblank;
    s->window = w;
    const uint32_t hmin = o->min_hblank(s, w.w);
    s->hblank = s->hblank_want > hmin ? s->hblank_want : hmin;
    const uint32_t vb = s->vblank_want ? s->vblank_want : o->default_vblank;
    s->vblank = vb > o->min_vblank ? vb : o->min_vblank;
    int r = o->write_window(s);
    if (r != BT_SENSOR_OK) {
        s->window = old, s->hblank = old_hb, s->vblank = old_vb;
        return r;
    }
    if (got) *got = w;
    return write_shutter_if_changed(s); /* the row time may have changed: keep the exposure in time */
}

int bt_sensor_set_exposure(bt_sensor *s, uint32_t exposure_us) {
    if (!s->started) return BT_SENSOR_STOPPED;
    if (exposure_us == 0) return BT_SENSOR_RANGE;
    const uint32_t old = s->exposure_us;
    s->exposure_us = exposure_us;
    const int r = write_shutter_if_changed(s);
    if (r != BT_SENSOR_OK) s->exposure_us = old;
    return r;
}

int bt_sensor_set_gain(bt_sensor *s, uint32_t gain_milli) {
    if (!s->started) return BT_SENSOR_STOPPED;
    if (gain_milli < s->ops->gain_min_milli || gain_milli > s->ops->gain_max_milli) return BT_SENSOR_RANGE;
    uint32_t applied = 0;
    const uint32_t code = s->ops->gain_code(gain_milli, &applied);
    const int r = s->ops->write_gain(s, code);
    if (r == BT_SENSOR_OK) s->gain_milli = applied;
    return r;
}

int bt_sensor_set_blanking(bt_sensor *s, uint32_t hblank, uint32_t vblank) {
    if (!s->started) return BT_SENSOR_STOPPED;
    const uint32_t oh = s->hblank_want, ov = s->vblank_want;
    s->hblank_want = hblank, s->vblank_want = vblank;
    const bt_sensor_window w = s->window;
    const int r = bt_sensor_set_window(s, &w, NULL);
    if (r != BT_SENSOR_OK) s->hblank_want = oh, s->vblank_want = ov;
    return r;
}

int bt_sensor_open(bt_sensor *s, const bt_sensor_ops *ops, const bt_i2c_bus *bus, uint8_t addr,
                   uint32_t extclk_hz, uint32_t exposure_us, uint32_t gain_milli) {
    memset(s, 0, sizeof *s);
    s->ops = ops, s->bus = bus, s->addr = addr;
    s->extclk_hz = extclk_hz;
    s->pixclk_hz = extclk_hz ? extclk_hz : ops->pixclk_hz; /* a sensor with a PLL sets it in start() */
    uint16_t id = 0;
    int r = bt_sensor_read_reg(s, 0x00, &id);
    if (r != BT_SENSOR_OK) return r;
    if (id != ops->chip_id) return BT_SENSOR_ID;
    if ((r = ops->start(s)) != BT_SENSOR_OK) return r;
    s->started = 1;
    s->exposure_us = exposure_us ? exposure_us : 1000;
    const bt_sensor_window full = {0, 0, ops->full_w, ops->full_h};
    s->shutter_rows = 0; /* written with the window */
    if ((r = bt_sensor_set_window(s, &full, NULL)) != BT_SENSOR_OK) return r;
    return bt_sensor_set_gain(s, gain_milli ? gain_milli : 1000);
}

int bt_sensor_probe(bt_sensor *s, const bt_i2c_bus *bus, uint32_t extclk_hz, uint32_t exposure_us,
                    uint32_t gain_milli) {
    static const bt_sensor_ops *const models[] = {&bt_mt9v034_ops, &bt_mt9p031_ops};
    int result = BT_SENSOR_BUS;
    for (unsigned m = 0; m < sizeof models / sizeof models[0]; m++)
        for (unsigned a = 0; a < 4 && models[m]->addrs[a]; a++) {
            const int r = bt_sensor_open(s, models[m], bus, models[m]->addrs[a], extclk_hz, exposure_us, gain_milli);
            if (r == BT_SENSOR_OK || r == BT_SENSOR_RANGE) return r; /* RANGE: found, but not at this clock */
            if (r == BT_SENSOR_ID) result = BT_SENSOR_ID; /* something answered, not this model */
        }
    memset(s, 0, sizeof *s);
    return result;
}
