/* SPDX-License-Identifier: MIT
 * bt_config: every parameter a user can set (over UART or CAN), with its range, in one place.
 * The console (bt_console) and the CAN protocol (bt_can_proto) change parameters only through
 * bt_config_set(), so a value is checked once and an invalid one changes nothing.
 * Portable C11: no hardware, no OS.
 */
#ifndef BT_CONFIG_H
#define BT_CONFIG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { BT_MAX_ROBOTS = 16 };

typedef struct {
    /* the IP (registers of docs/registers.md) */
    uint32_t threshold;        /* 0..255 */
    uint32_t weight_offset;    /* 0: w = I, 1: w = I - threshold */
    uint32_t min_count;        /* 1..max_count */
    uint32_t max_count;        /* min_count..2^32-1 */
    uint32_t roi_x0, roi_y0, roi_x1, roi_y1; /* inclusive, x0 <= x1, y0 <= y1, below 65536 */
    uint32_t line_width;       /* camera pixels per line, 0..65535 (0: as the camera marks) */
    /* optics: barrel distortion (thesis eq. 5.8) and scale */
    double dist_cx, dist_cy;   /* centre of distortion, pixels */
    double dist_k;             /* distortion parameter, 1/pixel^2, |k| <= 1e-3 */
    double pixel_pitch_um;     /* micrometres per pixel, (0, 1000] */
    /* CAN */
    uint32_t can_bitrate;      /* 125000, 250000, 500000 or 1000000 */
    uint32_t can_base_id;      /* first pose identifier; base + BT_MAX_ROBOTS - 1 must stay below the frame-status id */
    /* tracking */
    uint32_t robots;           /* robots expected, 1..BT_MAX_ROBOTS */
    double led_spacing_min;    /* pixels between a robot's two LEDs, 0 < min <= max <= 1000 */
    double led_spacing_max;
    uint32_t lost_limit;       /* updates without the robot before re-initialisation, 1..1000 */
    uint32_t roi_half;         /* half size of the fast-tracking ROI, pixels, 4..4096 */
    /* the camera sensor (when the platform has one: bt_sensor.h) */
    uint32_t exposure_us;      /* exposure, microseconds, 1..1000000 (the sensor applies whole rows) */
    double gain;               /* analog gain, 1..gain_max (the sensor's steps apply) */
    double gain_max;           /* the sensor's largest gain (set by the application; 0: 128) */
    /* console streams */
    uint32_t stream_poses, stream_regions, stream_frames, stream_timing;  /* 0 or 1 */
    uint32_t fixed_params;     /* bit p: parameter p is set by the platform (Linux: can_bitrate by `ip link`);
                                  setting it to a value other than its own is refused (BT_CFG_FIXED) */
} bt_config;

typedef enum {
    BT_P_THRESHOLD, BT_P_WEIGHT, BT_P_MIN_COUNT, BT_P_MAX_COUNT, BT_P_ROI, BT_P_LINE_WIDTH,
    BT_P_DIST_C, BT_P_DIST_K, BT_P_PIXEL_PITCH, BT_P_CAN_BITRATE, BT_P_CAN_BASE, BT_P_ROBOTS,
    BT_P_LED_SPACING, BT_P_LOST_LIMIT, BT_P_ROI_HALF, BT_P_EXPOSURE, BT_P_GAIN, BT_P_COUNT
} bt_param;

typedef enum {
    BT_CFG_OK = 0,
    BT_CFG_RANGE = 1,      /* a value outside its range: nothing changed */
    BT_CFG_ARITY = 2,      /* the wrong number of values */
    BT_CFG_UNKNOWN = 3,    /* no such parameter */
    BT_CFG_FIXED = 4       /* a parameter this platform sets itself: only its own value is accepted */
} bt_cfg_status;

/* The parameter's values: up to 4 numbers (ROI has 4, distortion centre and LED spacing 2). */
typedef struct {
    int n;
    double v[4];
} bt_values;

void bt_config_defaults(bt_config *c);
/* Check every value; set them all or none. */
bt_cfg_status bt_config_set(bt_config *c, bt_param p, const bt_values *vals);
void bt_config_get(const bt_config *c, bt_param p, bt_values *out);
const char *bt_param_name(bt_param p);
/* BT_P_COUNT when the name is unknown */
bt_param bt_param_find(const char *name, unsigned len);
/* the CAN identifier of the frame-status message and of the command/reply pair (fixed) */
enum { BT_CAN_ID_COMMAND = 0x080, BT_CAN_ID_REPLY = 0x081, BT_CAN_ID_FRAME = 0x120, BT_CAN_DEFAULT_BASE = 0x100 };

#ifdef __cplusplus
}
#endif
#endif
