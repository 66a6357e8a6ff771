/* SPDX-License-Identifier: MIT
 * bt_config: parameter store with range checks (every setter checks all values before it
 * changes any).
 */
#include "bt_config.h"

#include <math.h>
#include <string.h>

static const char *const kNames[BT_P_COUNT] = {
    "threshold", "weight", "min_count", "max_count", "roi", "line_width", "distortion_c", "distortion_k",
    "pixel_pitch", "can_bitrate", "can_base", "robots", "led_spacing", "lost_limit", "roi_half", "exposure", "gain"};
static const int kArity[BT_P_COUNT] = {1, 1, 1, 1, 4, 1, 2, 1, 1, 1, 1, 1, 2, 1, 1, 1, 1};

void bt_config_defaults(bt_config *c) {
    memset(c, 0, sizeof *c);
    c->threshold = 128;
    c->min_count = 1;
    c->max_count = UINT32_MAX;
    c->roi_x1 = 65535;
    c->roi_y1 = 65535;
    c->dist_cx = 376;  /* the centre of the thesis' 752 x 480 camera */
    c->dist_cy = 240;
    c->pixel_pitch_um = 6.0;
    c->can_bitrate = 1000000;
    c->can_base_id = BT_CAN_DEFAULT_BASE;
    c->robots = 3;
    c->led_spacing_min = 8;
    c->led_spacing_max = 40;
    c->lost_limit = 3;
    c->roi_half = 48;
    c->exposure_us = 1000;
    c->gain = 1.0;
    c->stream_poses = 0;
}

const char *bt_param_name(bt_param p) { return (unsigned)p < BT_P_COUNT ? kNames[p] : "?"; }

bt_param bt_param_find(const char *name, unsigned len) {
    for (int p = 0; p < BT_P_COUNT; p++)
        if (strlen(kNames[p]) == len && memcmp(kNames[p], name, len) == 0) return (bt_param)p;
    return BT_P_COUNT;
}

/* an integer value in [lo, hi] */
static int is_int(double v, double lo, double hi) { return isfinite(v) && v == floor(v) && v >= lo && v <= hi; }

bt_cfg_status bt_config_set(bt_config *c, bt_param p, const bt_values *x) {
    if ((unsigned)p >= BT_P_COUNT) return BT_CFG_UNKNOWN;
    if (x->n != kArity[p]) return BT_CFG_ARITY;
    for (int i = 0; i < x->n; i++)
        if (!isfinite(x->v[i])) return BT_CFG_RANGE;
    if (c->fixed_params >> p & 1u) { /* the platform's own value, or nothing */
        bt_values now;
        bt_config_get(c, p, &now);
        for (int i = 0; i < x->n; i++)
            if (x->v[i] != now.v[i]) return BT_CFG_FIXED;
        return BT_CFG_OK;
    }
    const double *v = x->v;
    switch (p) {
    case BT_P_THRESHOLD:
        if (!is_int(v[0], 0, 255)) return BT_CFG_RANGE;
        c->threshold = (uint32_t)v[0];
        break;
    case BT_P_WEIGHT:
        if (!is_int(v[0], 0, 1)) return BT_CFG_RANGE;
        c->weight_offset = (uint32_t)v[0];
        break;
    case BT_P_MIN_COUNT:
        if (!is_int(v[0], 1, c->max_count)) return BT_CFG_RANGE;
        c->min_count = (uint32_t)v[0];
        break;
    case BT_P_MAX_COUNT:
        if (!is_int(v[0], c->min_count, 4294967295.0)) return BT_CFG_RANGE;
        c->max_count = (uint32_t)v[0];
        break;
    case BT_P_ROI:
        for (int i = 0; i < 4; i++)
            if (!is_int(v[i], 0, 65535)) return BT_CFG_RANGE;
        if (v[0] > v[2] || v[1] > v[3]) return BT_CFG_RANGE;
        c->roi_x0 = (uint32_t)v[0], c->roi_y0 = (uint32_t)v[1], c->roi_x1 = (uint32_t)v[2], c->roi_y1 = (uint32_t)v[3];
        break;
    case BT_P_LINE_WIDTH:
        if (!is_int(v[0], 0, 65535)) return BT_CFG_RANGE;
        c->line_width = (uint32_t)v[0];
        break;
    case BT_P_DIST_C:
        if (fabs(v[0]) > 65535 || fabs(v[1]) > 65535) return BT_CFG_RANGE;
        c->dist_cx = v[0], c->dist_cy = v[1];
        break;
    case BT_P_DIST_K:
        if (fabs(v[0]) > 1e-3) return BT_CFG_RANGE;
        c->dist_k = v[0];
        break;
    case BT_P_PIXEL_PITCH:
        if (!(v[0] > 0 && v[0] <= 1000)) return BT_CFG_RANGE;
        c->pixel_pitch_um = v[0];
        break;
    case BT_P_CAN_BITRATE:
        if (v[0] != 125000 && v[0] != 250000 && v[0] != 500000 && v[0] != 1000000) return BT_CFG_RANGE;
        c->can_bitrate = (uint32_t)v[0];
        break;
    case BT_P_CAN_BASE:
        /* pose ids base..base+15 must not meet the command, the two replies and the two status ids */
        if (!is_int(v[0], 0x083, 0x7FF - BT_MAX_ROBOTS + 1) ||
            (v[0] <= BT_CAN_ID_FRAME + 1 && v[0] + BT_MAX_ROBOTS > BT_CAN_ID_FRAME))
            return BT_CFG_RANGE;
        c->can_base_id = (uint32_t)v[0];
        break;
    case BT_P_ROBOTS:
        if (!is_int(v[0], 1, BT_MAX_ROBOTS)) return BT_CFG_RANGE;
        c->robots = (uint32_t)v[0];
        break;
    case BT_P_LED_SPACING:
        if (!(v[0] > 0 && v[0] <= v[1] && v[1] <= 1000)) return BT_CFG_RANGE;
        c->led_spacing_min = v[0], c->led_spacing_max = v[1];
        break;
    case BT_P_LOST_LIMIT:
        if (!is_int(v[0], 1, 1000)) return BT_CFG_RANGE;
        c->lost_limit = (uint32_t)v[0];
        break;
    case BT_P_ROI_HALF:
        if (!is_int(v[0], 4, 4096)) return BT_CFG_RANGE;
        c->roi_half = (uint32_t)v[0];
        break;
    case BT_P_EXPOSURE:
        if (!is_int(v[0], 1, 1000000)) return BT_CFG_RANGE;
        c->exposure_us = (uint32_t)v[0];
        break;
    case BT_P_GAIN:
        if (!(v[0] >= 1.0 && v[0] <= (c->gain_max > 0 ? c->gain_max : 128.0))) return BT_CFG_RANGE;
        c->gain = v[0];
        break;
    default: /* unreachable: p < BT_P_COUNT */
        return BT_CFG_UNKNOWN;
    }
    return BT_CFG_OK;
}

void bt_config_get(const bt_config *c, bt_param p, bt_values *o) {
    o->n = (unsigned)p < BT_P_COUNT ? kArity[p] : 0;
    switch (p) {
    case BT_P_THRESHOLD: o->v[0] = c->threshold; break;
    case BT_P_WEIGHT: o->v[0] = c->weight_offset; break;
    case BT_P_MIN_COUNT: o->v[0] = c->min_count; break;
    case BT_P_MAX_COUNT: o->v[0] = c->max_count; break;
    case BT_P_ROI: o->v[0] = c->roi_x0, o->v[1] = c->roi_y0, o->v[2] = c->roi_x1, o->v[3] = c->roi_y1; break;
    case BT_P_LINE_WIDTH: o->v[0] = c->line_width; break;
    case BT_P_DIST_C: o->v[0] = c->dist_cx, o->v[1] = c->dist_cy; break;
    case BT_P_DIST_K: o->v[0] = c->dist_k; break;
    case BT_P_PIXEL_PITCH: o->v[0] = c->pixel_pitch_um; break;
    case BT_P_CAN_BITRATE: o->v[0] = c->can_bitrate; break;
    case BT_P_CAN_BASE: o->v[0] = c->can_base_id; break;
    case BT_P_ROBOTS: o->v[0] = c->robots; break;
    case BT_P_LED_SPACING: o->v[0] = c->led_spacing_min, o->v[1] = c->led_spacing_max; break;
    case BT_P_LOST_LIMIT: o->v[0] = c->lost_limit; break;
    case BT_P_ROI_HALF: o->v[0] = c->roi_half; break;
    case BT_P_EXPOSURE: o->v[0] = c->exposure_us; break;
    case BT_P_GAIN: o->v[0] = c->gain; break;
    default: o->n = 0; break;
    }
}
