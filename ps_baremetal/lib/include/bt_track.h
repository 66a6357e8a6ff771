/* SPDX-License-Identifier: MIT
 * bt_track: robot poses from LED regions and the multi-robot tracker of thesis 5.1.2.
 * A robot carries two LEDs; its pose is the midpoint of the two region centres (eq. 5.1, 5.2)
 * and the direction from the first LED to the second (eq. 5.3). Two states: initialisation
 * (a full frame; regions are paired by nearest distance within the LED-spacing window) and fast
 * tracking (one region of interest per frame, moved round-robin to the next robot, so each robot
 * is updated at f_ROI / c_r, eq. 5.4). Portable C11, no allocation.
 * Conventions (docs/tracking.md): which LED is first keeps the angle continuous (successive
 * angles of a robot never jump by pi); with size_ratio > 1 and LEDs of different sizes, the
 * larger LED is first, which fixes the full 360 degrees.
 */
#ifndef BT_TRACK_H
#define BT_TRACK_H

#include <stdint.h>

#include "bt_config.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { BT_TRACK_MAX_POINTS = 64 };

typedef struct {
    double x, y;    /* region centre, pixels (distortion already corrected) */
    double size;    /* pixel count (for the optional LED-size convention) */
} bt_track_point;

/* A camera window / region of interest, inclusive; target = the robot it is for, -1 = full frame;
 * epoch = the tracker's initialisations when it asked for the window (bt_track_window). */
typedef struct {
    uint32_t x0, y0, x1, y1;
    int32_t target;
    uint32_t epoch;
} bt_window;

typedef enum { BT_TRACK_INIT = 0, BT_TRACK_FAST = 1 } bt_track_state;

typedef struct {
    uint32_t robots;          /* robots expected, 1..BT_MAX_ROBOTS */
    double spacing_min, spacing_max;  /* LED spacing window, pixels */
    uint32_t lost_limit;      /* missed updates before re-initialisation */
    uint32_t roi_half;        /* half size of the fast-tracking window, pixels */
    uint32_t width, height;   /* the image */
    double size_ratio;        /* > 1: the larger LED is first when their sizes differ by this ratio; 0: off */
} bt_track_config;

typedef struct {
    int valid;                /* a known robot */
    int lost;                 /* not found in its last lost_limit updates (until re-initialisation finds it) */
    double x, y, phi;         /* pose: pixels, radians in (-pi, pi] */
    double spacing;           /* its LED distance, pixels */
    double vx, vy;            /* velocity, pixels per frame (from its last two updates) */
    uint32_t last_frame;      /* the tracker's frame count at its last update */
    uint32_t counter;         /* pose messages sent for it */
    uint32_t misses;          /* updates in a row without it */
} bt_robot;

typedef struct {
    bt_track_config cfg;
    bt_track_state state;
    bt_robot robot[BT_MAX_ROBOTS];
    int next;                 /* the robot of the next fast-tracking window */
    uint32_t frame;           /* frames seen */
    uint32_t reinits;         /* initialisation frames after the first */
    int initialised;          /* the first initialisation frame has been seen */
    int force_init;           /* a re-initialisation is due (a command, or a lost robot) */
    uint32_t epoch;           /* initialisations so far: a window asked for before the last one is stale */
    uint32_t stale;           /* frames with a stale window (left untracked) */
} bt_tracker;

enum { BT_POSE_LOST = 1, BT_POSE_INIT = 2, BT_POSE_CORRECTED = 4 };

typedef struct {
    int robot;
    double x, y, phi;
    uint32_t counter;         /* the robot's message counter for this pose */
    uint32_t status;          /* BT_POSE_* */
} bt_pose;

typedef struct {
    int n_poses;
    bt_pose pose[BT_MAX_ROBOTS];
    int unpaired;                               /* regions in the window that belong to no robot */
    bt_track_point unpaired_at[BT_TRACK_MAX_POINTS];
    int ignored;                                /* points beyond BT_TRACK_MAX_POINTS (not used) */
    bt_track_state state;                       /* after this frame */
    bt_window next_window;                      /* the window the tracker wants next */
} bt_track_out;

/* BT_TRACK_STALE: the frame was captured with a window asked for before the last initialisation (a camera
 * whose window takes effect frames later: a sensor, docs/camera.md); its robots may have other indices
 * now, so it is not used (nothing emitted) */
typedef enum { BT_TRACK_OK = 0, BT_TRACK_BAD_CONFIG = -1, BT_TRACK_BAD_WINDOW = -2, BT_TRACK_STALE = -3 } bt_track_status;

bt_track_status bt_track_init(bt_tracker *t, const bt_track_config *cfg);
/* a re-initialisation at the next frame (a command, or a robot powered on) */
void bt_track_reinit(bt_tracker *t);
/* the window the next frame should cover: the whole frame (initialisation), or 2 roi_half + 1 pixels
 * square around the next robot, shifted inside the image: every fast frame has the same size */
void bt_track_window(const bt_tracker *t, bt_window *w);
/* One frame's region centres, captured with `used` (a window from bt_track_window, as it was asked for:
 * it may be older than the last one when the camera takes windows with a latency). */
bt_track_status bt_track_frame(bt_tracker *t, const bt_window *used, const bt_track_point *pts, int n,
                               bt_track_out *out);
/* The ROI half size that keeps a robot moving at v_max (pixels/s) inside its window between two of
 * its updates (c_r robots at f_roi windows/s): spacing_max/2 + v_max c_r / f_roi + margin. */
uint32_t bt_track_roi_half(double spacing_max, double v_max, double f_roi, uint32_t robots, double margin);

#ifdef __cplusplus
}
#endif
#endif
