/* SPDX-License-Identifier: MIT
 * bt_can_proto: bit packing of proto/blobtrack.dbc. Signals are little-endian bit fields
 * (start bit = LSB position in the 64-bit little-endian payload).
 */
#include "bt_can_proto.h"

#include <math.h>
#include <string.h>

static uint64_t get_u64(const uint8_t d[8]) {
    uint64_t v = 0;
    for (int i = 7; i >= 0; i--) v = v << 8 | d[i];
    return v;
}

static void put_u64(uint8_t d[8], uint64_t v) {
    for (int i = 0; i < 8; i++) d[i] = (uint8_t)(v >> (8 * i));
}

static uint64_t field(uint64_t v, int start, int len) { return (v >> start) & ((len == 64 ? 0 : (1ull << len)) - 1); }

static int64_t sfield(uint64_t v, int start, int len) {
    const uint64_t u = field(v, start, len);
    return (u >> (len - 1)) ? (int64_t)(u | ~((1ull << len) - 1)) : (int64_t)u;
}

static uint64_t place(uint64_t raw, int start, int len) { return (raw & ((1ull << len) - 1)) << start; }

static int64_t sat(double v, int64_t lo, int64_t hi) {
    if (!(v == v)) return 0; /* NaN */
    const double r = floor(v + 0.5);
    if (r < (double)lo) return lo;
    if (r > (double)hi) return hi;
    return (int64_t)r;
}

void bt_can_pose_encode(uint32_t base_id, const bt_can_pose *p, bt_can_frame *f) {
    const int64_t lim = (int64_t)1 << 21;
    const int64_t x = sat(p->x_um / 0.25, -lim, lim - 1), y = sat(p->y_um / 0.25, -lim, lim - 1);
    double a = fmod(p->angle_deg, 360.0);
    if (a < 0) a += 360.0;
    if (!(a == a)) a = 0;
    const uint64_t ang = (uint64_t)sat(a / 0.1, 0, 3600) % 3600u;
    const uint64_t v = place((uint64_t)x, 0, 22) | place((uint64_t)y, 22, 22) | place(ang, 44, 12) |
                       place(p->counter, 56, 5) | place(p->lost != 0, 61, 1) | place(p->initialising != 0, 62, 1) |
                       place(p->corrected != 0, 63, 1);
    f->id = base_id + p->robot;
    f->dlc = 8;
    put_u64(f->data, v);
}

int bt_can_pose_decode(uint32_t base_id, const bt_can_frame *f, bt_can_pose *p) {
    if (f->id < base_id || f->id >= base_id + BT_MAX_ROBOTS || f->dlc != 8) return -1;
    const uint64_t v = get_u64(f->data);
    p->robot = f->id - base_id;
    p->x_um = (double)sfield(v, 0, 22) * 0.25;
    p->y_um = (double)sfield(v, 22, 22) * 0.25;
    p->angle_deg = (double)field(v, 44, 12) * 0.1;
    p->counter = (uint32_t)field(v, 56, 5);
    p->lost = (uint32_t)field(v, 61, 1);
    p->initialising = (uint32_t)field(v, 62, 1);
    p->corrected = (uint32_t)field(v, 63, 1);
    return 0;
}

static uint64_t satu(uint32_t v, uint32_t max) { return v > max ? max : v; }

void bt_can_status_encode(const bt_can_frame_status *s, bt_can_frame *f) {
    const uint64_t v = place(s->frame, 0, 16) | place(s->flags & 0x7Fu, 16, 8) | place(satu(s->regions, 255), 24, 8) |
                       place(satu(s->latency, 0xFFFFFFu), 32, 24) | place(satu(s->fifo_dropped, 255), 56, 8);
    f->id = BT_CAN_ID_FRAME;
    f->dlc = 8;
    put_u64(f->data, v);
}

void bt_can_tracker_encode(const bt_can_tracker_status *s, bt_can_frame *f) {
    const uint64_t v = place(satu(s->tec, 255), 0, 8) | place(satu(s->rec, 255), 8, 8) |
                       place(satu(s->errors, 65535), 16, 16) | place(satu(s->state, 7), 32, 3) |
                       place(s->up ? 1u : 0u, 35, 1) | place(s->state_changes & 0xFFFu, 36, 12) |
                       place(satu(s->bus_off, 255), 48, 8) | place(satu(s->tx_dropped, 255), 56, 8);
    f->id = BT_CAN_ID_TRACKER;
    f->dlc = 8;
    put_u64(f->data, v);
}

void bt_can_link_encode(const bt_can_link_status *s, bt_can_frame *f) {
    const uint64_t v = place(satu(s->unknown, 65535), 0, 16) | place(satu(s->uart_errors, 65535), 16, 16) |
                       place(satu(s->console_dropped, 65535), 32, 16) | place(satu(s->init_failures, 255), 48, 8) |
                       place(satu(s->restarts, 255), 56, 8);
    f->id = BT_CAN_ID_LINK;
    f->dlc = 8;
    put_u64(f->data, v);
}

static uint32_t f32_bits(double v) {
    const float f = (float)v;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static double f32_value(uint32_t u) {
    float f;
    memcpy(&f, &u, sizeof f);
    return (double)f;
}

/* the parameters whose values are integers (PARAM_GET answers them as uint32, exactly) */
static int param_is_int(uint32_t p) {
    return !(p == BT_P_DIST_C || p == BT_P_DIST_K || p == BT_P_PIXEL_PITCH || p == BT_P_LED_SPACING || p == BT_P_GAIN);
}

/* PARAM_SET, PARAM_SET_INT, PARAM_GET: one value of any parameter, answered with PARAM_REPLY (the
 * value now in effect) */
static void param_command(bt_config *cfg, uint32_t cmd, uint64_t v, bt_can_frame *out, bt_can_actions *act) {
    const uint32_t p = (uint32_t)field(v, 8, 8), index = (uint32_t)field(v, 16, 8);
    uint32_t result = BT_REPLY_OK;
    double now = 0;
    bt_values x = {0, {0, 0, 0, 0}};
    if (p < BT_P_COUNT) bt_config_get(cfg, (bt_param)p, &x);
    const uint32_t count = (uint32_t)x.n, is_int = p < BT_P_COUNT && param_is_int(p);
    if (p >= BT_P_COUNT || index >= count) {
        result = BT_REPLY_NO_PARAM;
    } else if (cmd != BT_CMD_PARAM_GET) {
        const uint32_t raw = (uint32_t)field(v, 24, 32);
        x.v[index] = cmd == BT_CMD_PARAM_SET_INT ? (double)raw : f32_value(raw);
        const bt_cfg_status s = bt_config_set(cfg, (bt_param)p, &x);
        if (s == BT_CFG_OK) {
            act->config_changed = 1;
            act->reinit = p == BT_P_ROBOTS;
        } else {
            result = s == BT_CFG_FIXED ? BT_REPLY_FIXED : BT_REPLY_RANGE;
        }
    }
    if (p < BT_P_COUNT && index < count) {
        bt_config_get(cfg, (bt_param)p, &x);
        now = x.v[index];
    }
    const uint32_t value = is_int ? (uint32_t)now : f32_bits(now);
    out->id = BT_CAN_ID_PARAM_REPLY;
    out->dlc = 8;
    put_u64(out->data, place(cmd, 0, 8) | place(result, 8, 8) | place(p, 16, 8) | place(index, 24, 3) |
                           place(count, 27, 3) | place(is_int, 30, 1) | place(value, 32, 32));
}

static void reply(bt_can_frame *f, uint32_t cmd, uint32_t result, uint32_t value) {
    f->id = BT_CAN_ID_REPLY;
    f->dlc = 8;
    put_u64(f->data, place(cmd, 0, 8) | place(result, 8, 8) | place(value, 16, 32));
}

int bt_can_command(bt_config *cfg, const bt_can_frame *rx, bt_can_frame *out, bt_can_actions *act) {
    memset(act, 0, sizeof *act);
    if (rx->id != BT_CAN_ID_COMMAND) return 0;
    if (rx->dlc < 1 || rx->dlc > 8) {
        reply(out, 0, BT_REPLY_LENGTH, 0);
        return 1;
    }
    uint8_t d[8] = {0};
    memcpy(d, rx->data, rx->dlc);
    const uint64_t v = get_u64(d);
    const uint32_t cmd = (uint32_t)field(v, 0, 8);
    /* the data bytes each command needs after its command byte */
    static const uint8_t need[13] = {0, 1, 4, 4, 4, 4, 1, 0, 0, 1, 6, 2, 6};
    if (cmd == 0 || cmd > BT_CMD_PARAM_SET_INT) {
        reply(out, cmd, BT_REPLY_UNKNOWN, 0);
        return 1;
    }
    if (rx->dlc < 1 + need[cmd]) {
        reply(out, cmd, BT_REPLY_LENGTH, 0);
        return 1;
    }
    if (cmd >= BT_CMD_PARAM_SET) {
        param_command(cfg, cmd, v, out, act);
        return 1;
    }
    bt_values x = {1, {0, 0, 0, 0}};
    bt_param p = BT_P_COUNT;
    uint32_t value = 0;
    switch (cmd) {
    case BT_CMD_SET_THRESHOLD: p = BT_P_THRESHOLD, x.v[0] = (double)field(v, 8, 8); break;
    case BT_CMD_SET_MIN_COUNT: p = BT_P_MIN_COUNT, x.v[0] = (double)field(v, 8, 32); break;
    case BT_CMD_SET_MAX_COUNT: p = BT_P_MAX_COUNT, x.v[0] = (double)field(v, 8, 32); break;
    case BT_CMD_SET_ROI_START:
        p = BT_P_ROI, x.n = 4;
        x.v[0] = (double)field(v, 8, 16), x.v[1] = (double)field(v, 24, 16), x.v[2] = cfg->roi_x1, x.v[3] = cfg->roi_y1;
        break;
    case BT_CMD_SET_ROI_END:
        p = BT_P_ROI, x.n = 4;
        x.v[0] = cfg->roi_x0, x.v[1] = cfg->roi_y0, x.v[2] = (double)field(v, 8, 16), x.v[3] = (double)field(v, 24, 16);
        break;
    case BT_CMD_SET_ROBOTS: p = BT_P_ROBOTS, x.v[0] = (double)field(v, 8, 8); break;
    case BT_CMD_SET_WEIGHT: p = BT_P_WEIGHT, x.v[0] = (double)field(v, 8, 8); break;
    case BT_CMD_REINIT: act->reinit = 1; break;
    case BT_CMD_STATUS: act->status = 1; break;
    default: break; /* unreachable: cmd was checked above */
    }
    uint32_t result = BT_REPLY_OK;
    if (p != BT_P_COUNT) {
        result = bt_config_set(cfg, p, &x) == BT_CFG_OK ? BT_REPLY_OK : BT_REPLY_RANGE;
        act->config_changed = result == BT_REPLY_OK;
        act->reinit = result == BT_REPLY_OK && p == BT_P_ROBOTS;
    }
    switch (cmd) { /* the value now in effect */
    case BT_CMD_SET_THRESHOLD: value = cfg->threshold; break;
    case BT_CMD_SET_MIN_COUNT: value = cfg->min_count; break;
    case BT_CMD_SET_MAX_COUNT: value = cfg->max_count; break;
    case BT_CMD_SET_ROI_START: value = cfg->roi_x0 | cfg->roi_y0 << 16; break;
    case BT_CMD_SET_ROI_END: value = cfg->roi_x1 | cfg->roi_y1 << 16; break;
    case BT_CMD_SET_ROBOTS: value = cfg->robots; break;
    case BT_CMD_SET_WEIGHT: value = cfg->weight_offset; break;
    default: value = 0; break;
    }
    reply(out, cmd, result, value);
    return 1;
}
