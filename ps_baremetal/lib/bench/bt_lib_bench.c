/* SPDX-License-Identifier: MIT
 * bt_lib_bench: drives the portable library as the firmware does per frame (derive every region,
 * correct its centre, track), for an instruction count under callgrind (`blobtrack bench`).
 * Usage: bt_lib_bench ROBOTS FRAMES. Prints the calls it made.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bt_optics.h"
#include "bt_region.h"
#include "bt_track.h"

/* the raw features of a 5 x 5 LED spot centred at (cx, cy), weight 200 */
static void spot(int cx, int cy, bt_region_raw *r) {
    *r = (bt_region_raw){0};
    r->min_x = (uint64_t)(cx - 2), r->max_x = (uint64_t)(cx + 2), r->min_y = (uint64_t)(cy - 2), r->max_y = (uint64_t)(cy + 2);
    r->min_xpy = INT64_MAX, r->max_xpy = INT64_MIN, r->min_xmy = INT64_MAX, r->max_xmy = INT64_MIN;
    for (int y = cy - 2; y <= cy + 2; y++)
        for (int x = cx - 2; x <= cx + 2; x++) {
            r->count++;
            r->sum_x += (uint64_t)x, r->sum_y += (uint64_t)y;
            r->sum_xx += (uint64_t)x * (uint64_t)x, r->sum_yy += (uint64_t)y * (uint64_t)y;
            r->sum_xy += (uint64_t)x * (uint64_t)y;
            r->sum_w += 200, r->sum_wx += 200u * (uint64_t)x, r->sum_wy += 200u * (uint64_t)y;
            const int64_t p = x + y, m = x - y;
            if (p < r->min_xpy) r->min_xpy = p;
            if (p > r->max_xpy) r->max_xpy = p;
            if (m < r->min_xmy) r->min_xmy = m;
            if (m > r->max_xmy) r->max_xmy = m;
        }
}

int main(int argc, char **argv) {
    const int robots = argc > 1 ? atoi(argv[1]) : 3, frames = argc > 2 ? atoi(argv[2]) : 1000;
    if (robots < 1 || robots > BT_MAX_ROBOTS || frames < 1) return 2;
    bt_track_config cfg = {(uint32_t)robots, 15, 25, 3, 40, 752, 480, 0};
    bt_tracker t;
    if (bt_track_init(&t, &cfg) != BT_TRACK_OK) return 2;
    const bt_optics o = {376, 240, 2e-7, 6.0};
    static bt_track_out out;
    long regions = 0, poses = 0, tracked = 0;
    for (int f = 0; f < frames; f++) {
        bt_window w;
        bt_track_window(&t, &w);
        bt_track_point pts[2 * BT_MAX_ROBOTS];
        int n = 0;
        for (int i = 0; i < robots; i++) {
            const double a = 0.01 * f + i, cx = 100 + 40 * i + 30 * cos(a), cy = 240 + 30 * sin(a);
            for (int k = -1; k <= 1; k += 2) {
                const int x = (int)lround(cx + k * 10 * cos(a)), y = (int)lround(cy + k * 10 * sin(a));
                if (x < (int)w.x0 || x > (int)w.x1 || y < (int)w.y0 || y > (int)w.y1) continue;
                bt_region_raw raw;
                bt_region_derived d;
                spot(x, y, &raw);
                if (bt_region_derive(&raw, &d) != BT_REGION_OK) return 1;
                bt_optics_undistort(&o, d.cog_x, d.cog_y, &pts[n].x, &pts[n].y);
                pts[n].size = (double)raw.count;
                n++;
                regions++;
            }
        }
        bt_track_frame(&t, &w, pts, n, &out);
        poses += out.n_poses;
        tracked++;
    }
    printf("regions %ld poses %ld frames %ld\n", regions, poses, tracked);
    return 0;
}
