/* SPDX-License-Identifier: MIT
 * bt_console: tokenise, check, then act; a reply is built in one buffer and written at once.
 */
#include "bt_console.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_TOKENS = 8, OUT_MAX = 1024 };

typedef struct {
    const char *s;
    unsigned n;
} tok;

typedef struct {
    char buf[OUT_MAX];
    size_t len;
} out_t;

static void put(out_t *o, const char *s) {
    const size_t n = strlen(s);
    if (o->len + n < OUT_MAX) {
        memcpy(o->buf + o->len, s, n);
        o->len += n;
    }
}

static void putf(out_t *o, const char *fmt, double v) {
    char b[40];
    snprintf(b, sizeof b, fmt, v);
    put(o, b);
}

/* a number that reads back to the same double, as short as it can be */
static void put_num(out_t *o, double v) {
    char b[40];
    if (v == floor(v) && fabs(v) < 1e15) {
        snprintf(b, sizeof b, "%.0f", v);
    } else {
        snprintf(b, sizeof b, "%.15g", v);
        if (strtod(b, NULL) != v) snprintf(b, sizeof b, "%.17g", v);
    }
    put(o, b);
}

static void flush(bt_console *c, out_t *o) {
    if (o->len) c->write(c->ctx, o->buf, o->len);
    o->len = 0;
}

static int err(bt_console *c, out_t *o, int code, const char *text) {
    char b[80];
    snprintf(b, sizeof b, "ERR %d %s\n", code, text);
    put(o, b);
    c->errors++;
    return code;
}

static int eq(tok t, const char *s) { return strlen(s) == t.n && memcmp(t.s, s, t.n) == 0; }

/* a decimal number: [+-]digits[.digits][(e|E)[+-]digits], nothing else (no inf, nan, hex) */
static int number(tok t, double *v) {
    unsigned i = 0, digits = 0;
    char b[48];
    if (t.n == 0 || t.n >= sizeof b) return 0;
    if (t.s[i] == '+' || t.s[i] == '-') i++;
    while (i < t.n && t.s[i] >= '0' && t.s[i] <= '9') i++, digits++;
    if (i < t.n && t.s[i] == '.') {
        i++;
        while (i < t.n && t.s[i] >= '0' && t.s[i] <= '9') i++, digits++;
    }
    if (!digits) return 0;
    if (i < t.n && (t.s[i] == 'e' || t.s[i] == 'E')) {
        unsigned e = 0;
        i++;
        if (i < t.n && (t.s[i] == '+' || t.s[i] == '-')) i++;
        while (i < t.n && t.s[i] >= '0' && t.s[i] <= '9') i++, e++;
        if (!e) return 0;
    }
    if (i != t.n) return 0;
    memcpy(b, t.s, t.n);
    b[t.n] = 0;
    *v = strtod(b, NULL);
    return isfinite(*v);
}

static void put_param(bt_console *c, out_t *o, bt_param p) {
    bt_values v;
    bt_config_get(c->cfg, p, &v);
    put(o, bt_param_name(p));
    for (int i = 0; i < v.n; i++) {
        put(o, " ");
        if (p == BT_P_WEIGHT)
            put(o, v.v[0] != 0 ? "offset" : "value");
        else
            put_num(o, v.v[i]);
    }
    put(o, "\n");
}

static const char *const kHelp =
    "help                         this list\n"
    "version                      firmware version\n"
    "get [PARAM|all]              show parameters\n"
    "set PARAM VALUE...           set a parameter (all its values at once)\n"
    "reinit                       re-initialise tracking (full frame)\n"
    "status                       counters\n"
    "stream poses|regions|frames|timing on|off, stream off   unsolicited P/R/F/T lines\n"
    "parameters: threshold 0..255 | weight value|offset | min_count N | max_count N | roi X0 Y0 X1 Y1 |\n"
    "  line_width 0..65535 | distortion_c CX CY | distortion_k K | pixel_pitch UM | can_bitrate 125000|250000|"
    "500000|1000000 |\n"
    "  can_base ID | robots 1..16 | led_spacing MIN MAX | lost_limit N | roi_half 4..4096 |\n"
    "  exposure 1..1000000 (us) | gain 1..128 (the camera sensor's)\n";

/* 0 and an OK line, or an error code and its ERR line */
static int command(bt_console *c, tok *t, int n, out_t *o) {
    if (n == 0) { /* an empty line: a prompt for the OK */
        put(o, "OK\n");
        return 0;
    }
    if (eq(t[0], "help")) {
        if (n != 1) return err(c, o, BT_ERR_ARGUMENTS, "help takes no argument");
        put(o, kHelp);
    } else if (eq(t[0], "version")) {
        if (n != 1) return err(c, o, BT_ERR_ARGUMENTS, "version takes no argument");
        put(o, "blobtrack ");
        put(o, c->version);
        put(o, "\n");
    } else if (eq(t[0], "get")) {
        if (n > 2) return err(c, o, BT_ERR_ARGUMENTS, "get takes one parameter");
        if (n == 1 || eq(t[1], "all")) {
            for (int p = 0; p < BT_P_COUNT; p++) put_param(c, o, (bt_param)p);
        } else {
            const bt_param p = bt_param_find(t[1].s, t[1].n);
            if (p == BT_P_COUNT) return err(c, o, BT_ERR_UNKNOWN_PARAMETER, "unknown parameter (see help)");
            put_param(c, o, p);
        }
    } else if (eq(t[0], "set")) {
        if (n < 3) return err(c, o, BT_ERR_ARGUMENTS, "set needs a parameter and its values");
        const bt_param p = bt_param_find(t[1].s, t[1].n);
        if (p == BT_P_COUNT) return err(c, o, BT_ERR_UNKNOWN_PARAMETER, "unknown parameter (see help)");
        bt_values v = {n - 2, {0, 0, 0, 0}};
        if (v.n > 4) return err(c, o, BT_ERR_ARGUMENTS, "too many values");
        for (int i = 0; i < v.n; i++) {
            if (p == BT_P_WEIGHT && eq(t[2 + i], "value")) {
                v.v[i] = 0;
            } else if (p == BT_P_WEIGHT && eq(t[2 + i], "offset")) {
                v.v[i] = 1;
            } else if (!number(t[2 + i], &v.v[i])) {
                return err(c, o, BT_ERR_NUMBER, "not a number");
            }
        }
        const bt_cfg_status s = bt_config_set(c->cfg, p, &v);
        if (s == BT_CFG_ARITY) return err(c, o, BT_ERR_ARGUMENTS, "wrong number of values");
        if (s == BT_CFG_FIXED) return err(c, o, BT_ERR_FIXED, "set by the platform here (Linux: ip link)");
        if (s != BT_CFG_OK) return err(c, o, BT_ERR_RANGE, "value out of range");
        c->config_changed = 1;
        put_param(c, o, p);
    } else if (eq(t[0], "reinit")) {
        if (n != 1) return err(c, o, BT_ERR_ARGUMENTS, "reinit takes no argument");
        c->reinit_request = 1;
    } else if (eq(t[0], "status")) {
        if (n != 1) return err(c, o, BT_ERR_ARGUMENTS, "status takes no argument");
        const bt_counters *k = c->cnt;
        const struct {
            const char *name;
            uint32_t v;
        } rows[] = {{"frames", k->frames}, {"regions", k->regions}, {"fifo_dropped", k->fifo_dropped},
                    {"records_lost", k->records_lost}, {"cam_lost", k->cam_lost},
                    {"frames_flagged", k->frames_flagged}, {"frames_untracked", k->frames_untracked},
                    {"poses", k->poses}, {"reinits", k->reinits},
                    {"can_tx", k->can_tx}, {"can_rx", k->can_rx}, {"can_unknown", k->can_unknown},
                    {"can_tx_dropped", k->can_tx_dropped}, {"can_errors", k->can_errors},
                    {"can_bus_off", k->can_bus_off}, {"can_tec", k->tec}, {"can_rec", k->rec},
                    {"can_state", k->can_state}, {"can_state_changes", k->can_state_changes},
                    {"can_init_failures", k->can_init_failures}, {"can_restarts", k->can_restarts},
                    {"uart_errors", k->uart_errors}, {"uart_overruns", k->uart_overruns},
                    {"camera_errors", k->camera_errors}, {"console_lines", c->lines}, {"console_errors", c->errors}};
        for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
            put(o, rows[i].name);
            put(o, " ");
            put_num(o, rows[i].v);
            put(o, "\n");
        }
    } else if (eq(t[0], "stream")) {
        if (n == 2 && eq(t[1], "off")) {
            c->cfg->stream_poses = c->cfg->stream_regions = c->cfg->stream_frames = c->cfg->stream_timing = 0;
        } else if (n == 3 && (eq(t[2], "on") || eq(t[2], "off"))) {
            uint32_t *s = eq(t[1], "poses") ? &c->cfg->stream_poses
                          : eq(t[1], "regions") ? &c->cfg->stream_regions
                          : eq(t[1], "frames")  ? &c->cfg->stream_frames
                          : eq(t[1], "timing")  ? &c->cfg->stream_timing
                                                : NULL;
            if (!s) return err(c, o, BT_ERR_UNKNOWN_PARAMETER, "stream poses, regions, frames or timing");
            *s = eq(t[2], "on");
        } else {
            return err(c, o, BT_ERR_ARGUMENTS, "stream poses|regions|frames|timing on|off, or stream off");
        }
    } else {
        return err(c, o, BT_ERR_UNKNOWN_COMMAND, "unknown command (try help)");
    }
    put(o, "OK\n");
    return 0;
}

static void line_done(bt_console *c) {
    out_t o = {.len = 0};
    c->lines++;
    if (c->overlong) {
        err(c, &o, BT_ERR_TOO_LONG, "line too long");
    } else if (c->bad_char) {
        err(c, &o, BT_ERR_CHARACTERS, "invalid characters");
    } else {
        tok t[MAX_TOKENS + 1];
        int n = 0;
        size_t i = 0;
        while (i < c->len) {
            while (i < c->len && (c->line[i] == ' ' || c->line[i] == '\t')) i++;
            if (i == c->len) break;
            const size_t s = i;
            while (i < c->len && c->line[i] != ' ' && c->line[i] != '\t') i++;
            if (n == MAX_TOKENS + 1) {
                n++;
                break;
            }
            t[n].s = c->line + s;
            t[n].n = (unsigned)(i - s);
            n++;
        }
        if (n > MAX_TOKENS)
            err(c, &o, BT_ERR_ARGUMENTS, "too many arguments");
        else
            (void)command(c, t, n, &o);
    }
    flush(c, &o);
    c->len = 0;
    c->overlong = c->bad_char = 0;
}

void bt_console_init(bt_console *c, bt_config *cfg, const bt_counters *cnt, bt_console_write_fn write, void *ctx,
                     const char *version) {
    memset(c, 0, sizeof *c);
    c->cfg = cfg, c->cnt = cnt, c->write = write, c->ctx = ctx, c->version = version;
}

void bt_console_input(bt_console *c, const uint8_t *bytes, size_t n) {
    for (size_t i = 0; i < n; i++) {
        const uint8_t b = bytes[i];
        if (b == '\n') {
            line_done(c);
        } else if (b == '\r') {
            continue;
        } else if (c->len >= BT_CONSOLE_LINE_MAX) {
            c->overlong = 1;
        } else {
            if ((b < 0x20 && b != '\t') || b > 0x7E) c->bad_char = 1;
            c->line[c->len++] = (char)b;
        }
    }
}

void bt_console_pose(bt_console *c, const bt_pose *p, double x_um, double y_um, double angle_deg) {
    if (!c->cfg->stream_poses) return;
    out_t o = {.len = 0};
    put(&o, "P ");
    put_num(&o, p->robot);
    putf(&o, " %.2f", x_um);
    putf(&o, " %.2f", y_um);
    putf(&o, " %.1f ", angle_deg);
    put_num(&o, p->counter);
    put(&o, " ");
    put_num(&o, p->status);
    put(&o, "\n");
    flush(c, &o);
}

void bt_console_region(bt_console *c, uint32_t frame, uint64_t count, double cog_x, double cog_y) {
    if (!c->cfg->stream_regions) return;
    out_t o = {.len = 0};
    put(&o, "R ");
    put_num(&o, frame);
    put(&o, " ");
    put_num(&o, (double)count);
    putf(&o, " %.3f", cog_x);
    putf(&o, " %.3f\n", cog_y);
    flush(c, &o);
}

void bt_console_frame(bt_console *c, uint32_t frame, uint32_t flags, uint32_t regions, uint32_t latency) {
    if (!c->cfg->stream_frames) return;
    out_t o = {.len = 0};
    put(&o, "F ");
    put_num(&o, frame);
    put(&o, " ");
    put_num(&o, flags);
    put(&o, " ");
    put_num(&o, regions);
    put(&o, " ");
    put_num(&o, latency);
    put(&o, "\n");
    flush(c, &o);
}

void bt_console_timing(bt_console *c, uint32_t frame, uint32_t ns, uint32_t regions, uint32_t poses) {
    if (!c->cfg->stream_timing) return;
    out_t o = {.len = 0};
    const uint32_t v[4] = {frame, ns, regions, poses};
    put(&o, "T");
    for (int i = 0; i < 4; i++) {
        put(&o, " ");
        put_num(&o, v[i]);
    }
    put(&o, "\n");
    flush(c, &o);
}
