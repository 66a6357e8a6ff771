/* SPDX-License-Identifier: MIT
 * bt_app: see bt_app.h. Register offsets and fields come only from the generated bt_regs.h.
 * Per frame: every region costs 13 register reads, one bt_region_centre and one bt_optics_undistort;
 * the record costs 11 reads, one bt_track_frame, one CAN frame per pose plus the frame status, and
 * the ROI write (docs/firmware.md states the handler's instructions per frame as a formula of
 * regions and poses, measured in QEMU).
 */
#include "bt_app.h"

#include <math.h>
#include <string.h>

#include "bt_optics.h"
#include "bt_region.h"
#include "bt_regs.h"

#define FIELD(v, reg) (((v) & BT_REGS_##reg##_MASK) >> BT_REGS_##reg##_SHIFT)

static const double kRadToDeg = 57.29577951308232;

static uint32_t rd(bt_app *a, uint32_t off) { return a->plat->ip_read(a->plat->ctx, off); }
static void wr(bt_app *a, uint32_t off, uint32_t v) { a->plat->ip_write(a->plat->ctx, off, v); }

static void console_write(void *ctx, const char *text, size_t len) {
    bt_app *a = ctx;
    if (a->plat->uart_write(a->plat->ctx, text, len) < len) a->cnt.uart_overruns++;
}

static void can_send(bt_app *a, const bt_can_frame *f) {
    if (a->plat->can_send(a->plat->ctx, f) == 0)
        a->cnt.can_tx++;
    else
        a->cnt.can_tx_dropped++;
}

static void tracker_config(bt_app *a) {
    const bt_track_config tc = {a->cfg.robots, a->cfg.led_spacing_min, a->cfg.led_spacing_max, a->cfg.lost_limit,
                                a->cfg.roi_half, a->ip_width, a->ip_height, 0};
    (void)bt_track_init(&a->trk, &tc); /* every value was range-checked by bt_config */
}

/* the window the tracker wants next: into the image sensor's readout window when there is one
 * (the IP then sees frames of the window's size and filters nothing), else into the IP's ROI
 * registers; remembered with the time it was written */
/* the sensor's start of a window of the tracker: its centre moved by the lens (bt_optics_distort),
 * the size kept, inside the image */
static uint32_t shifted(double c_d, uint32_t len, uint32_t size) {
    double a = floor(c_d - (len - 1) / 2.0 + 0.5);
    if (!(a > 0)) a = 0;
    if (a > (double)size - len) a = (double)size - len;
    return (uint32_t)a;
}

/* the user's roi bounds every window the IP or the camera is asked for: a window is cut to it (all of
 * the roi when they do not meet); the default roi, the whole image, changes nothing */
static int roi_restricts(const bt_app *a) {
    const bt_config *c = &a->cfg;
    return c->roi_x0 > 0 || c->roi_y0 > 0 || c->roi_x1 + 1 < a->ip_width || c->roi_y1 + 1 < a->ip_height;
}

static void clip_to_roi(const bt_config *c, bt_window *w) {
    uint32_t x0 = w->x0 > c->roi_x0 ? w->x0 : c->roi_x0, y0 = w->y0 > c->roi_y0 ? w->y0 : c->roi_y0;
    uint32_t x1 = w->x1 < c->roi_x1 ? w->x1 : c->roi_x1, y1 = w->y1 < c->roi_y1 ? w->y1 : c->roi_y1;
    if (x0 > x1 || y0 > y1) x0 = c->roi_x0, y0 = c->roi_y0, x1 = c->roi_x1, y1 = c->roi_y1;
    w->x0 = x0, w->y0 = y0, w->x1 = x1, w->y1 = y1;
}

static void camera_say(bt_app *a, const char *what, int status) {
    char buf[120];
    size_t n = 0;
    for (const char *p = "camera: "; *p; p++) buf[n++] = *p;
    for (const char *p = what; *p && n < 80; p++) buf[n++] = *p;
    if (status == BT_SENSOR_BUS) {
        for (const char *p = " (I2C: "; *p; p++) buf[n++] = *p;
        for (const char *p = bt_i2c_status_name(a->sensor.last_i2c); *p && n < 114; p++) buf[n++] = *p;
        buf[n++] = ')';
    }
    buf[n++] = '\n';
    console_write(a, buf, n);
}

static void write_window(bt_app *a) {
    bt_window w, seen; /* the tracker's window; what the IP or the camera is asked to look at */
    bt_track_window(&a->trk, &w);
    seen = w;
    if (roi_restricts(a)) clip_to_roi(&a->cfg, &seen);
    uint32_t sx0 = seen.x0, sy0 = seen.y0;
    uint32_t wl = seen.x1 - seen.x0 + 1, hl = seen.y1 - seen.y0 + 1;
    if (w.target >= 0 && a->cfg.dist_k != 0) {
        const bt_optics o = {a->cfg.dist_cx, a->cfg.dist_cy, a->cfg.dist_k, a->cfg.pixel_pitch_um};
        double xd, yd;
        (void)bt_optics_distort(&o, (seen.x0 + seen.x1) / 2.0, (seen.y0 + seen.y1) / 2.0, &xd, &yd);
        sx0 = shifted(xd, wl, a->ip_width);
        sy0 = shifted(yd, hl, a->ip_height);
    }
    uint32_t sensor = 0;
    if (a->has_sensor) {
        /* the sensor reads the aligned window that covers it (bt_sensor_set_window) */
        const bt_sensor_window want = {sx0, sy0, wl, hl};
        bt_sensor_window got;
        const int r = bt_sensor_set_window(&a->sensor, &want, &got);
        if (r != BT_SENSOR_OK) { /* the sensor keeps reading the window it had: no new entry */
            a->cnt.camera_errors++;
            camera_say(a, "window not written", r);
            return;
        }
        sx0 = got.x0, sy0 = got.y0, wl = got.w, hl = got.h;
        sensor = 1;
    }
    if (sensor) { /* the sensor crops; its window changes frames later than the IP's registers would: the
                   * IP filters nothing (its frames are never larger than the image) */
        wr(a, BT_REGS_ROI_START_ADDR, 0);
        wr(a, BT_REGS_ROI_END_ADDR, (a->ip_width - 1) | (a->ip_height - 1) << 16);
    } else {
        wr(a, BT_REGS_ROI_START_ADDR, sx0 | sy0 << 16);
        wr(a, BT_REGS_ROI_END_ADDR, (sx0 + wl - 1) | (sy0 + hl - 1) << 16);
    }
    if (a->n_win == BT_APP_WINDOWS) {
        memmove(&a->win[0], &a->win[1], sizeof a->win[0] * (BT_APP_WINDOWS - 1));
        a->n_win--;
    }
    a->win[a->n_win].write_cycle = rd(a, BT_REGS_CYCLE_COUNTER_ADDR); /* after the sensor's write completed */
    a->win[a->n_win].w = w;
    a->win[a->n_win].sx0 = sx0, a->win[a->n_win].sy0 = sy0;
    a->win[a->n_win].sensor = sensor;
    a->n_win++;
}

/* the sensor's window of frame `frame`: the newest written before the previous frame ended (its
 * registers latch there, bt_sensor.h); NULL when that cannot be told: the previous frame's record was
 * lost, or a write completed within BT_APP_SENSOR_MARGIN clocks of its last pixel */
static const bt_app_window *sensor_window_of(const bt_app *a, uint32_t frame) {
    if (!a->have_prev) return a->n_win ? &a->win[0] : NULL; /* the first frame: the window of the start */
    if (frame != a->prev_frame + 1) return NULL;
    for (int i = a->n_win - 1; i >= 0; i--) {
        const int32_t before = (int32_t)(a->prev_cycle_last - a->win[i].write_cycle);
        if (before <= 0) continue; /* written after the previous frame ended: a later frame's */
        return before > BT_APP_SENSOR_MARGIN ? &a->win[i] : NULL;
    }
    return NULL;
}

/* the window a frame that started at cycle_start was captured with */
static const bt_app_window *window_of(const bt_app *a, uint32_t cycle_start) {
    static const bt_app_window none = {0, {0, 0, UINT32_MAX, UINT32_MAX, -1, 0}, 0, 0, 0};
    const bt_app_window *w = &none;
    for (int i = 0; i < a->n_win; i++)
        if ((int32_t)(cycle_start - a->win[i].write_cycle) > 4) w = &a->win[i]; /* written before it started */
    return w;
}

void bt_app_apply_config(bt_app *a) {
    const bt_config *c = &a->cfg;
    if (a->has_sensor) {
        const uint32_t milli = (uint32_t)(c->gain * 1000.0 + 0.5);
        int r = bt_sensor_set_exposure(&a->sensor, c->exposure_us);
        if (r != BT_SENSOR_OK) a->cnt.camera_errors++, camera_say(a, "exposure not written", r);
        if (milli != a->sensor.gain_milli && (r = bt_sensor_set_gain(&a->sensor, milli)) != BT_SENSOR_OK)
            a->cnt.camera_errors++, camera_say(a, "gain not written", r);
    }
    wr(a, BT_REGS_THRESHOLD_ADDR, c->threshold);
    wr(a, BT_REGS_WEIGHT_MODE_ADDR, c->weight_offset);
    wr(a, BT_REGS_MAX_COUNT_ADDR, UINT32_MAX); /* min and max clamp each other: widen first */
    wr(a, BT_REGS_MIN_COUNT_ADDR, c->min_count);
    wr(a, BT_REGS_MAX_COUNT_ADDR, c->max_count);
    wr(a, BT_REGS_CAMERA_FORMAT_ADDR, c->line_width);
    if (a->plat->can_set_bitrate) (void)a->plat->can_set_bitrate(a->plat->ctx, c->can_bitrate);
    write_window(a);
}

bt_app_status bt_app_init(bt_app *a, const bt_platform *plat, uint32_t image_width, uint32_t image_height) {
    memset(a, 0, sizeof *a);
    a->plat = plat;
    bt_config_defaults(&a->cfg);
    if (!plat->can_set_bitrate) a->cfg.fixed_params |= 1u << BT_P_CAN_BITRATE; /* e.g. Linux: ip link */
    bt_console_init(&a->con, &a->cfg, &a->cnt, console_write, a, "0.2.0");
    if (rd(a, BT_REGS_ID_ADDR) != BT_REGS_IP_ID) return BT_APP_NO_IP;
    if (FIELD(rd(a, BT_REGS_VERSION_ADDR), VERSION_MAJOR) != 0) return BT_APP_VERSION;
    const uint32_t size = rd(a, BT_REGS_SIZE_ADDR);
    a->ip_width = FIELD(size, SIZE_MAX_WIDTH);
    a->ip_height = FIELD(size, SIZE_MAX_HEIGHT);
    if (image_width && image_width < a->ip_width) a->ip_width = image_width;
    if (image_height && image_height < a->ip_height) a->ip_height = image_height;
    if (plat->camera_i2c) {
        const int r = bt_sensor_probe(&a->sensor, plat->camera_i2c, plat->camera_extclk_hz, a->cfg.exposure_us,
                                      (uint32_t)(a->cfg.gain * 1000.0 + 0.5));
        a->has_sensor = r == BT_SENSOR_OK;
        if (a->has_sensor) { /* the image is the sensor's frame, as far as the IP reaches (sizes even) */
            const bt_sensor_ops *o = a->sensor.ops;
            if (o->full_w < a->ip_width) a->ip_width = o->full_w;
            if (o->full_h < a->ip_height) a->ip_height = o->full_h;
            a->ip_width &= ~1u, a->ip_height &= ~1u;
            a->cfg.gain_max = o->gain_max_milli / 1000.0;
            camera_say(a, o->name, r);
        } else {
            camera_say(a, r == BT_SENSOR_ID ? "an unknown chip on the camera bus" : "no sensor on the camera bus", r);
        }
    }
    a->cfg.dist_cx = a->ip_width / 2.0;
    a->cfg.dist_cy = a->ip_height / 2.0;
    a->cfg.roi_x1 = a->ip_width - 1;
    a->cfg.roi_y1 = a->ip_height - 1;
    tracker_config(a);
    bt_app_apply_config(a);
    wr(a, BT_REGS_CONTROL_ADDR, BT_REGS_CONTROL_ENABLE_MASK | BT_REGS_CONTROL_IRQ_REGION_ENABLE_MASK);
    static const char banner[] = "blobtrack 0.2.0 ready\n";
    console_write(a, banner, sizeof banner - 1);
    return BT_APP_OK;
}

static uint64_t rd64(bt_app *a, uint32_t word) {
    return (uint64_t)rd(a, BT_REGS_RESULT_WORD_ADDR(word)) | (uint64_t)rd(a, BT_REGS_RESULT_WORD_ADDR(word + 1)) << 32;
}

/* a region: only the words its position needs (13 of 36 reads over the bus) */
static void region(bt_app *a) {
    const uint64_t n = rd64(a, BT_REGS_REGION_COUNT_WORD), sw = rd64(a, BT_REGS_REGION_SUM_W_WORD);
    const uint64_t sx = rd64(a, BT_REGS_REGION_SUM_X_WORD), sy = rd64(a, BT_REGS_REGION_SUM_Y_WORD);
    const uint64_t swx = rd64(a, BT_REGS_REGION_SUM_WX_WORD), swy = rd64(a, BT_REGS_REGION_SUM_WY_WORD);
    const uint32_t frame = rd(a, BT_REGS_RESULT_WORD_ADDR(BT_REGS_REGION_FRAME_WORD));
    double cx, cy;
    a->cnt.regions++;
    if (bt_region_centre(n, sx, sy, sw, swx, swy, &cx, &cy) != BT_REGION_OK) return;
    if (frame != a->pts_frame) a->n_pts = 0, a->pts_frame = frame; /* a frame whose record was lost */
    bt_console_region(&a->con, frame, n, (double)sx / (double)n, (double)sy / (double)n);
    if (a->n_pts == BT_APP_POINTS) return;
    bt_track_point *p = &a->pts[a->n_pts++]; /* in the frame's coordinates until its record names its window */
    p->x = cx, p->y = cy;
    p->size = (double)n;
}

/* a frame record; returns its frame number */
static uint32_t record(bt_app *a) {
    uint32_t w[BT_REGS_RECORD_CYCLE_DONE_WORD + 1] = {0};
    for (uint32_t i = 0; i <= BT_REGS_RECORD_CYCLE_DONE_WORD; i++) w[i] = rd(a, BT_REGS_RESULT_WORD_ADDR(i));
    const uint32_t frame = w[BT_REGS_RECORD_FRAME_WORD], flags = w[BT_REGS_RECORD_FLAGS_WORD];
    a->cnt.frames++;
    a->cnt.fifo_dropped += w[BT_REGS_RECORD_FIFO_DROPPED_WORD];
    if (flags) a->cnt.frames_flagged++;
    if (frame != a->pts_frame) a->n_pts = 0; /* no region of this frame arrived */
    const uint32_t latency = w[BT_REGS_RECORD_CYCLE_DONE_WORD] - w[BT_REGS_RECORD_CYCLE_LAST_WORD];
    a->last_latency = latency;
    bt_can_frame f;
    const bt_can_frame_status s = {frame, flags, w[BT_REGS_RECORD_REGIONS_WORD], latency,
                                   w[BT_REGS_RECORD_FIFO_DROPPED_WORD]};
    bt_can_status_encode(&s, &f);
    can_send(a, &f);
    bt_console_frame(&a->con, frame, flags, w[BT_REGS_RECORD_REGIONS_WORD], latency);
    /* a flagged frame (overflow, truncated, too large, malformed, merged) or one whose regions the FIFO
     * dropped may have wrong or missing regions: it is reported, not tracked */
    const bt_app_window *used =
        a->has_sensor ? sensor_window_of(a, frame) : window_of(a, w[BT_REGS_RECORD_CYCLE_START_WORD]);
    if (flags || w[BT_REGS_RECORD_FIFO_DROPPED_WORD]) {
        a->cnt.frames_untracked++;
    } else if (!used) {
        a->cnt.frames_untracked++; /* which window the sensor read cannot be told */
    } else if (a->has_sensor && !a->have_prev) {
        /* the first frame after the sensor's start is read with the start's window but integrated with
         * the reset's shutter (the shutter takes effect a frame after the window, MTV-9/MTP-7): the
         * MT9P031's 1943 rows are 70 ms, smearing moving robots; the tracker starts on the next one */
        a->cnt.frames_untracked++;
    } else {
        const double ox = used->sensor ? used->sx0 : 0.0, oy = used->sensor ? used->sy0 : 0.0;
        const bt_optics o = {a->cfg.dist_cx, a->cfg.dist_cy, a->cfg.dist_k, a->cfg.pixel_pitch_um};
        for (int i = 0; i < a->n_pts; i++) /* sensor coordinates, then distortion corrected */
            bt_optics_undistort(&o, a->pts[i].x + ox, a->pts[i].y + oy, &a->pts[i].x, &a->pts[i].y);
        bt_window full = used->w;
        if (full.target < 0) full.x1 = a->ip_width - 1, full.y1 = a->ip_height - 1;
        bt_track_out out;
        const uint32_t reinits = a->trk.reinits;
        if (bt_track_frame(&a->trk, &full, a->pts, a->n_pts, &out) == BT_TRACK_OK) {
            a->cnt.reinits += a->trk.reinits - reinits;
            for (int i = 0; i < out.n_poses; i++) {
                const bt_pose *p = &out.pose[i];
                const double x_um = p->x * a->cfg.pixel_pitch_um, y_um = p->y * a->cfg.pixel_pitch_um;
                double deg = p->phi * kRadToDeg;
                if (deg < 0) deg += 360.0;
                const uint32_t corrected = a->cfg.dist_k != 0;
                const uint32_t counter = a->pose_sent[p->robot % BT_MAX_ROBOTS]++;
                const bt_can_pose cp = {(uint32_t)p->robot, x_um, y_um, deg, counter, (p->status & BT_POSE_LOST) != 0,
                                        (p->status & BT_POSE_INIT) != 0, corrected};
                bt_can_pose_encode(a->cfg.can_base_id, &cp, &f);
                can_send(a, &f);
                bt_pose q = *p;
                q.counter = counter;
                q.status |= corrected ? BT_POSE_CORRECTED : 0;
                bt_console_pose(&a->con, &q, x_um, y_um, deg);
                a->cnt.poses++;
                a->frame_poses++;
            }
        }
        write_window(a);
    }
    a->n_pts = 0;
    a->pts_frame = frame + 1;
    a->have_prev = 1, a->prev_frame = frame, a->prev_cycle_last = w[BT_REGS_RECORD_CYCLE_LAST_WORD];
    return frame;
}

int bt_app_on_ip_irq(bt_app *a, int max_items) {
    int n = 0;
    uint64_t t0 = a->plat->time_ns(a->plat->ctx);
    while (max_items <= 0 || n < max_items) {
        const uint32_t kind = FIELD(rd(a, BT_REGS_RESULT_KIND_ADDR), RESULT_KIND_KIND);
        if (kind == BT_REGS_RESULT_KIND_REGION) {
            region(a);
            a->frame_regions++;
        } else if (kind == BT_REGS_RESULT_KIND_FRAME) {
            const uint32_t frame = record(a);
            wr(a, BT_REGS_COMMAND_ADDR, BT_REGS_COMMAND_POP_MASK);
            n++;
            const uint64_t t1 = a->plat->time_ns(a->plat->ctx);
            a->frame_ns += t1 - t0;
            bt_console_timing(&a->con, frame, (uint32_t)(a->frame_ns > UINT32_MAX ? UINT32_MAX : a->frame_ns),
                              a->frame_regions, a->frame_poses);
            a->frame_ns = 0, a->frame_regions = a->frame_poses = 0;
            t0 = a->plat->time_ns(a->plat->ctx); /* the report itself is not counted */
            continue;
        } else {
            break;
        }
        wr(a, BT_REGS_COMMAND_ADDR, BT_REGS_COMMAND_POP_MASK);
        n++;
    }
    a->frame_ns += a->plat->time_ns(a->plat->ctx) - t0;
    a->cnt.records_lost = rd(a, BT_REGS_RECORDS_LOST_ADDR);
    a->cnt.cam_lost = rd(a, BT_REGS_CAM_FIFO_LOST_ADDR);
    return n;
}

int bt_app_poll(bt_app *a) {
    uint8_t buf[64];
    size_t n, taken = 0;
    int more = 0;
    /* at most BT_APP_POLL_BYTES of console input a call: a platform that masks the IP's interrupt while
     * polling keeps that time short; the rest waits in the platform's ring for the next call */
    while ((n = a->plat->uart_read(a->plat->ctx, buf, sizeof buf)) > 0) {
        bt_console_input(&a->con, buf, n);
        taken += n;
        if (taken >= BT_APP_POLL_BYTES) {
            more = 1;
            break;
        }
    }
    bt_can_frame rx, reply;
    while (a->plat->can_recv(a->plat->ctx, &rx) == 1) {
        bt_can_actions act;
        a->cnt.can_rx++;
        if (!bt_can_command(&a->cfg, &rx, &reply, &act)) {
            a->cnt.can_unknown++;
            continue;
        }
        can_send(a, &reply);
        if (act.config_changed) a->con.config_changed = 1;
        if (act.reinit) a->con.reinit_request = 1;
        if (act.status) {
            /* the frames done so far, the last frame's regions and frame-done latency (as in its record) */
            const bt_can_frame_status s = {rd(a, BT_REGS_FRAME_COUNTER_ADDR), 0, rd(a, BT_REGS_LAST_FRAME_REGIONS_ADDR),
                                           a->last_latency, rd(a, BT_REGS_FIFO_DROPPED_ADDR)};
            bt_can_status_encode(&s, &reply);
            can_send(a, &reply);
            const bt_can_tracker_status ts = {a->cnt.tec, a->cnt.rec, a->cnt.can_errors, a->cnt.can_state,
                                              a->can_up, a->cnt.can_state_changes, a->cnt.can_bus_off,
                                              a->cnt.can_tx_dropped};
            bt_can_tracker_encode(&ts, &reply);
            can_send(a, &reply);
            const bt_can_link_status ls = {a->cnt.can_unknown, a->cnt.uart_errors, a->cnt.uart_overruns,
                                           a->cnt.can_init_failures, a->cnt.can_restarts};
            bt_can_link_encode(&ls, &reply);
            can_send(a, &reply);
        }
    }
    if (a->plat->can_status) {
        bt_can_health h = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        a->plat->can_status(a->plat->ctx, &h);
        a->cnt.tec = h.tec, a->cnt.rec = h.rec, a->cnt.can_errors = h.errors, a->cnt.can_bus_off = h.bus_off;
        a->cnt.can_state = h.state, a->cnt.can_state_changes = h.state_changes;
        a->cnt.can_init_failures = h.init_failures, a->cnt.can_restarts = h.restarts;
        a->can_up = h.up;
    }
    if (a->plat->uart_errors) a->cnt.uart_errors = a->plat->uart_errors(a->plat->ctx);
    if (a->con.config_changed) {
        a->con.config_changed = 0;
        const uint32_t robots = a->trk.cfg.robots;
        if (robots != a->cfg.robots || a->trk.cfg.spacing_min != a->cfg.led_spacing_min ||
            a->trk.cfg.spacing_max != a->cfg.led_spacing_max || a->trk.cfg.lost_limit != a->cfg.lost_limit ||
            a->trk.cfg.roi_half != a->cfg.roi_half)
            tracker_config(a); /* tracking parameters changed: start again from a full frame */
        bt_app_apply_config(a);
    }
    if (a->con.reinit_request) {
        a->con.reinit_request = 0;
        bt_track_reinit(&a->trk);
        write_window(a);
    }
    return more;
}
