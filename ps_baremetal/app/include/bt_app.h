/* SPDX-License-Identifier: MIT
 * bt_app: the tracker application, written once. It configures the BLOB IP, drains its result
 * stream (regions, then each frame's record) when the IP interrupts, post-processes the regions
 * (bt_region), corrects distortion (bt_optics), tracks robots (bt_track), sends poses and frame
 * status on CAN (bt_can_proto) and serves the UART console (bt_console). It knows nothing of the
 * platform beyond bt_platform.
 */
#ifndef BT_APP_H
#define BT_APP_H

#include <stdint.h>

#include "bt_config.h"
#include "bt_console.h"
#include "bt_platform.h"
#include "bt_sensor.h"
#include "bt_track.h"

#ifdef __cplusplus
extern "C" {
#endif

/* BT_APP_SENSOR_MARGIN: clocks between the sensor's end of frame (its registers latch) and the IP's
 * cycle counter at the frame's last pixel; a sensor write that completed within it of that pixel is
 * ambiguous and its frame not tracked */
enum { BT_APP_WINDOWS = 8, BT_APP_POINTS = BT_TRACK_MAX_POINTS, BT_APP_POLL_BYTES = 128, BT_APP_SENSOR_MARGIN = 256 };

typedef enum {
    BT_APP_OK = 0,
    BT_APP_NO_IP = -1,        /* the id register does not read 'BLOB' */
    BT_APP_VERSION = -2       /* an IP whose major version this firmware does not know */
} bt_app_status;

typedef struct {
    uint32_t write_cycle;     /* the IP's cycle_counter when the window was written */
    bt_window w;              /* the tracker's window (undistorted pixels) */
    uint32_t sx0, sy0;        /* where it lies on the sensor: moved by the lens distortion (same size) */
    uint32_t sensor;          /* 1: written to the image sensor (frames of its size): in effect from the
                                 frame after the one during whose readout the write completed
                                 (bt_sensor.h); 0: into the IP's ROI registers (whole frames) */
} bt_app_window;

typedef struct {
    const bt_platform *plat;
    bt_config cfg;
    bt_counters cnt;
    bt_console con;
    bt_tracker trk;
    uint32_t ip_width, ip_height;         /* the IP's maximum size */
    bt_app_window win[BT_APP_WINDOWS];    /* windows written, newest last */
    int n_win;
    bt_track_point pts[BT_APP_POINTS];    /* the current frame's region centres */
    int n_pts;
    uint32_t pts_frame;
    uint64_t frame_ns;                    /* handler time spent on the current frame so far */
    uint32_t frame_regions, frame_poses;  /* its regions and the poses its record gave */
    uint32_t pose_sent[BT_MAX_ROBOTS];    /* pose messages sent per robot: the CAN counter (never reset,
                                             so a receiver counts only lost frames, not re-initialisations) */
    uint32_t last_latency;                /* the last frame record's frame-done latency, clocks */
    uint32_t can_up;                      /* the platform's CAN controller is on the bus */
    bt_sensor sensor;                     /* the camera's image sensor, when has_sensor */
    int has_sensor;
    int have_prev;                        /* a frame record was seen: prev_frame, prev_cycle_last */
    uint32_t prev_frame, prev_cycle_last;
} bt_app;

bt_app_status bt_app_init(bt_app *a, const bt_platform *plat, uint32_t image_width, uint32_t image_height);
/* The IP's interrupt: drain the result stream (bounded by max_items; 0: no bound). Returns items. */
int bt_app_on_ip_irq(bt_app *a, int max_items);
/* The main loop's work: UART input (at most BT_APP_POLL_BYTES a call), CAN commands, configuration
 * changes. Returns 1 when console input may be waiting still (call again before sleeping). */
int bt_app_poll(bt_app *a);
/* Write the configuration to the IP (after a change). */
void bt_app_apply_config(bt_app *a);

#ifdef __cplusplus
}
#endif
#endif
