/* SPDX-License-Identifier: MIT
 * bt_track: pairing, identities, fast-tracking windows (see bt_track.h and docs/tracking.md).
 * Cost: initialisation is O(n^2) in the regions of the full frame (pairs within the spacing
 * window, sorted by insertion); a fast-tracking frame is O(m^2) in the few regions of one ROI.
 */
#include "bt_track.h"

#include <math.h>
#include <string.h>

static const double kPi = 3.14159265358979323846;
enum { BT_TRACK_MAX_PAIRS = 256 }; /* candidate pairs kept at initialisation (the shortest) */

typedef struct {
    int a, b;
    double d;
} pair_t;

/* the distance of two points: pixel coordinates never overflow, so plain sqrt (one VSQRT on the
 * Cortex-A9) serves where hypot's scaling would cost hundreds of instructions */
static double dist(double dx, double dy) { return sqrt(dx * dx + dy * dy); }

static double wrap(double a) { /* to (-pi, pi] */
    while (a > kPi) a -= 2 * kPi;
    while (a <= -kPi) a += 2 * kPi;
    return a;
}

bt_track_status bt_track_init(bt_tracker *t, const bt_track_config *cfg) {
    memset(t, 0, sizeof *t);
    if (cfg->robots < 1 || cfg->robots > BT_MAX_ROBOTS || !(cfg->spacing_min > 0) ||
        !(cfg->spacing_max >= cfg->spacing_min) || cfg->lost_limit < 1 || cfg->roi_half < 1 || cfg->width < 1 ||
        cfg->height < 1 || cfg->width > 65536 || cfg->height > 65536)
        return BT_TRACK_BAD_CONFIG;
    t->cfg = *cfg;
    t->state = BT_TRACK_INIT;
    return BT_TRACK_OK;
}

void bt_track_reinit(bt_tracker *t) { t->force_init = 1; }

/* [x0, x0 + 2 half] around centre c, shifted inside [0, size - 1] (all of it when the image is smaller):
 * every fast-tracking window has the same size, so every fast frame takes the same time */
static void span(double c, uint32_t half, uint32_t size, uint32_t *lo, uint32_t *hi) {
    const double len = 2.0 * half + 1.0;
    if (len >= (double)size) {
        *lo = 0, *hi = size - 1;
        return;
    }
    double a = floor(c) - half;
    if (!(a > 0)) a = 0; /* NaN too */
    if (a > size - len) a = size - len;
    *lo = (uint32_t)a, *hi = (uint32_t)a + 2 * half;
}

void bt_track_window(const bt_tracker *t, bt_window *w) {
    const bt_robot *r = &t->robot[t->next];
    if (t->state == BT_TRACK_INIT || t->force_init || !r->valid) {
        w->x0 = w->y0 = 0;
        w->x1 = t->cfg.width - 1;
        w->y1 = t->cfg.height - 1;
        w->target = -1;
        w->epoch = t->epoch;
        return;
    }
    span(r->x, t->cfg.roi_half, t->cfg.width, &w->x0, &w->x1);
    span(r->y, t->cfg.roi_half, t->cfg.height, &w->y0, &w->y1);
    w->target = t->next;
    w->epoch = t->epoch;
}

uint32_t bt_track_roi_half(double spacing_max, double v_max, double f_roi, uint32_t robots, double margin) {
    const double h = spacing_max / 2 + (f_roi > 0 ? v_max * robots / f_roi : 0) + margin;
    return h < 1 ? 1u : (uint32_t)ceil(h);
}

/* the pose of a pair; first = which point is LED 1 (chosen by the conventions) */
static void pose_of(const bt_tracker *t, const bt_track_point *p, int a, int b, const bt_robot *prev, double out[4]) {
    int first = a, second = b;
    const double ratio = t->cfg.size_ratio;
    const double sa = p[a].size, sb = p[b].size;
    if (ratio > 1 && sa > 0 && sb > 0 && (sa >= ratio * sb || sb >= ratio * sa)) {
        if (sb > sa) first = b, second = a; /* the larger LED first: the full 360 degrees */
    } else if (prev && prev->valid) {
        const double phi = atan2(p[b].y - p[a].y, p[b].x - p[a].x);
        if (fabs(wrap(phi - prev->phi)) > kPi / 2) first = b, second = a; /* continuous angle */
    } else if (p[b].x < p[a].x || (p[b].x == p[a].x && p[b].y < p[a].y)) {
        first = b, second = a; /* no history: the left LED first, angle in (-pi/2, pi/2] */
    }
    out[0] = (p[first].x + p[second].x) / 2; /* eq. 5.1 */
    out[1] = (p[first].y + p[second].y) / 2; /* eq. 5.2 */
    out[2] = atan2(p[second].y - p[first].y, p[second].x - p[first].x); /* eq. 5.3 */
    out[3] = dist(p[second].x - p[first].x, p[second].y - p[first].y);
}

static void emit(bt_track_out *o, int i, bt_robot *r, uint32_t status) {
    bt_pose *q = &o->pose[o->n_poses++];
    q->robot = i;
    q->x = r->x, q->y = r->y, q->phi = r->phi;
    q->counter = r->counter++;
    q->status = status;
}

static void unpaired(bt_track_out *o, const bt_track_point *p, const int *used, int n) {
    for (int i = 0; i < n; i++)
        if (!used[i]) o->unpaired_at[o->unpaired++] = p[i];
}

/* pairs within the spacing window, shortest first */
static int pairs_of(const bt_tracker *t, const bt_track_point *p, int n, pair_t *pairs, int max) {
    int np = 0;
    double longest = INFINITY; /* the longest pair kept, once the list is full */
    for (int a = 0; a < n; a++)
        for (int b = a + 1; b < n; b++) {
            const double dx = p[b].x - p[a].x, dy = p[b].y - p[a].y, d2 = dx * dx + dy * dy;
            if (d2 < t->cfg.spacing_min * t->cfg.spacing_min || d2 > t->cfg.spacing_max * t->cfg.spacing_max) continue;
            const double d = sqrt(d2);
            if (np == max && !(d < longest)) continue; /* full: keep the shortest */
            int k = np < max ? np++ : max - 1;
            while (k > 0 && pairs[k - 1].d > d) {
                pairs[k] = pairs[k - 1];
                k--;
            }
            pairs[k].a = a, pairs[k].b = b, pairs[k].d = d;
            if (np == max) longest = pairs[max - 1].d;
        }
    return np;
}

static void initialise(bt_tracker *t, const bt_track_point *p, int n, bt_track_out *o) {
    pair_t pairs[BT_TRACK_MAX_PAIRS];
    int used[BT_TRACK_MAX_POINTS] = {0};
    const int np = pairs_of(t, p, n, pairs, (int)(sizeof pairs / sizeof pairs[0]));
    /* greedy: the shortest pairs first, each region once */
    int chosen[BT_MAX_ROBOTS][2], nc = 0;
    for (int k = 0; k < np && nc < (int)t->cfg.robots; k++) {
        if (used[pairs[k].a] || used[pairs[k].b]) continue;
        used[pairs[k].a] = used[pairs[k].b] = 1;
        chosen[nc][0] = pairs[k].a, chosen[nc][1] = pairs[k].b;
        nc++;
    }
    /* identities: each robot known before takes the nearest new pair (closest first); new ones get free slots */
    int slot_of[BT_MAX_ROBOTS], taken[BT_MAX_ROBOTS] = {0};
    for (int c = 0; c < nc; c++) slot_of[c] = -1;
    for (;;) {
        double best = INFINITY;
        int bc = -1, br = -1;
        for (int c = 0; c < nc; c++) {
            if (slot_of[c] >= 0) continue;
            const double mx = (p[chosen[c][0]].x + p[chosen[c][1]].x) / 2, my = (p[chosen[c][0]].y + p[chosen[c][1]].y) / 2;
            for (int r = 0; r < (int)t->cfg.robots; r++) {
                if (!t->robot[r].valid || taken[r]) continue;
                const double d = dist(mx - t->robot[r].x, my - t->robot[r].y);
                if (d < best) best = d, bc = c, br = r;
            }
        }
        if (bc < 0) break;
        slot_of[bc] = br, taken[br] = 1;
    }
    for (int c = 0; c < nc; c++)
        if (slot_of[c] < 0)
            for (int r = 0; r < (int)t->cfg.robots; r++)
                if (!taken[r] && !t->robot[r].valid) {
                    slot_of[c] = r, taken[r] = 1;
                    break;
                }
    for (int c = 0; c < nc; c++) {
        if (slot_of[c] < 0) { /* no slot left: its regions are reported, not guessed */
            used[chosen[c][0]] = used[chosen[c][1]] = 0;
            continue;
        }
        bt_robot *r = &t->robot[slot_of[c]];
        double ps[4];
        pose_of(t, p, chosen[c][0], chosen[c][1], r, ps);
        r->x = ps[0], r->y = ps[1], r->phi = ps[2], r->spacing = ps[3];
        r->vx = r->vy = 0; /* a new start: no velocity across an initialisation */
        r->valid = 1, r->lost = 0, r->misses = 0;
        r->last_frame = t->frame;
    }
    for (int r = 0; r < (int)t->cfg.robots; r++) {
        bt_robot *rb = &t->robot[r];
        if (taken[r]) {
            emit(o, r, rb, BT_POSE_INIT);
        } else if (rb->valid) { /* known before, not found now */
            rb->lost = 1;
            emit(o, r, rb, BT_POSE_INIT | BT_POSE_LOST);
        }
    }
    unpaired(o, p, used, n);
    t->force_init = 0;
    t->next = 0;
    t->epoch++;
    t->state = BT_TRACK_INIT;
    for (int r = 0; r < (int)t->cfg.robots; r++)
        if (t->robot[r].valid && !t->robot[r].lost) {
            t->state = BT_TRACK_FAST;
            t->next = r;
            break;
        }
}

static void fast(bt_tracker *t, int target, const bt_window *w, const bt_track_point *p, int n, bt_track_out *o) {
    bt_robot *r = &t->robot[target];
    int used[BT_TRACK_MAX_POINTS] = {0}, inside[BT_TRACK_MAX_POINTS] = {0};
    for (int i = 0; i < n; i++)
        inside[i] = p[i].x >= w->x0 && p[i].x <= w->x1 && p[i].y >= w->y0 && p[i].y <= w->y1;
    /* the pair within the spacing window that best continues the robot: midpoint nearest its
     * predicted position (last position plus velocity), similar spacing, and an axis turned least
     * (modulo pi: which LED is first does not matter here), so that a crossing robot's LEDs are
     * not taken */
    const double dt = (double)(t->frame - r->last_frame);
    const double px = r->x + r->vx * dt, py = r->y + r->vy * dt;
    double best = INFINITY;
    int ba = -1, bb = -1;
    for (int a = 0; a < n; a++) {
        if (!inside[a]) continue;
        for (int b = a + 1; b < n; b++) {
            if (!inside[b]) continue;
            const double dx = p[b].x - p[a].x, dy = p[b].y - p[a].y, d2 = dx * dx + dy * dy;
            if (d2 < t->cfg.spacing_min * t->cfg.spacing_min || d2 > t->cfg.spacing_max * t->cfg.spacing_max) continue;
            const double d = sqrt(d2);
            const double turn = fabs(wrap(2 * (atan2(dy, dx) - r->phi))) / 2;
            const double cost = dist((p[a].x + p[b].x) / 2 - px, (p[a].y + p[b].y) / 2 - py) + fabs(d - r->spacing) +
                                r->spacing * turn;
            if (cost < best) best = cost, ba = a, bb = b;
        }
    }
    if (ba >= 0) {
        double ps[4];
        pose_of(t, p, ba, bb, r, ps);
        if (dt > 0) r->vx = (ps[0] - r->x) / dt, r->vy = (ps[1] - r->y) / dt;
        r->x = ps[0], r->y = ps[1], r->phi = ps[2], r->spacing = ps[3];
        r->misses = 0;
        r->last_frame = t->frame;
        used[ba] = used[bb] = 1;
        emit(o, target, r, 0);
    } else {
        r->misses++;
        if (r->misses >= t->cfg.lost_limit) {
            r->lost = 1;
            t->force_init = 1; /* a robot that is gone: look at the whole frame again */
        }
        emit(o, target, r, BT_POSE_LOST);
    }
    for (int i = 0; i < n; i++)
        if (!inside[i]) used[i] = 1; /* outside the window: not this frame's business */
    unpaired(o, p, used, n);
    /* round robin to the next robot that is not lost, after the one the window asked for last: with a
     * camera that reads a window frames after it was asked for (an image sensor latches it at a frame's
     * end, bt_sensor.h), `target` is an older robot, and counting from it would give a robot two frames
     * in a row and then none for four (seen in the twin: 2.6 and 13.2 ms between updates instead of
     * 7.9); without that delay the two are the same */
    for (int k = 1; k <= (int)t->cfg.robots; k++) {
        const int c = (t->next + k) % (int)t->cfg.robots;
        if (t->robot[c].valid && !t->robot[c].lost) {
            t->next = c;
            return;
        }
    }
    t->force_init = 1;
}

bt_track_status bt_track_frame(bt_tracker *t, const bt_window *used, const bt_track_point *pts, int n,
                               bt_track_out *out) {
    memset(out, 0, sizeof *out);
    if (n < 0) n = 0;
    if (n > BT_TRACK_MAX_POINTS) {
        out->ignored = n - BT_TRACK_MAX_POINTS;
        n = BT_TRACK_MAX_POINTS;
    }
    bt_track_status rc = BT_TRACK_OK;
    if (t->initialised && used->epoch != t->epoch) {
        rc = BT_TRACK_STALE;
        t->stale++;
    } else if (used->target < 0) {
        if (t->initialised) t->reinits++;
        t->initialised = 1;
        initialise(t, pts, n, out);
    } else if (used->target >= (int)t->cfg.robots || !t->robot[used->target].valid) {
        rc = BT_TRACK_BAD_WINDOW; /* a window for no robot (a stale window after re-initialisation) */
    } else {
        fast(t, used->target, used, pts, n, out);
    }
    if (t->force_init) t->state = BT_TRACK_INIT;
    t->frame++;
    out->state = t->state;
    bt_track_window(t, &out->next_window);
    return rc;
}
