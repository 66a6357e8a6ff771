/* SPDX-License-Identifier: MIT
 * bt_console: the line-based UART protocol of docs/protocol.md, parser and formatter.
 * Every command's reply ends with a line "OK" or "ERR <code> <text>"; an invalid line changes
 * nothing. Stream lines ("P ...", "R ...", "F ...") come between replies, never inside one.
 * Portable C11: bytes in, text out through a callback; no hardware, no OS, no allocation.
 */
#ifndef BT_CONSOLE_H
#define BT_CONSOLE_H

#include <stddef.h>
#include <stdint.h>

#include "bt_config.h"
#include "bt_track.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { BT_CONSOLE_LINE_MAX = 120 };

enum {
    BT_ERR_UNKNOWN_COMMAND = 1, BT_ERR_RANGE = 2, BT_ERR_ARGUMENTS = 3, BT_ERR_UNKNOWN_PARAMETER = 4,
    BT_ERR_TOO_LONG = 5, BT_ERR_CHARACTERS = 6, BT_ERR_NUMBER = 7,
    BT_ERR_FIXED = 8
};

/* Status and error counters the application keeps and the console reports. */
typedef struct {
    uint32_t frames, regions, fifo_dropped, records_lost, cam_lost, frames_flagged;
    uint32_t frames_untracked; /* flagged or with dropped regions: reported, not tracked */
    uint32_t poses, reinits;
    uint32_t can_tx, can_rx, can_unknown, can_tx_dropped, can_errors, can_bus_off;
    uint32_t uart_errors, uart_overruns;
    uint32_t tec, rec;         /* the CAN controller's error counters */
    uint32_t can_state;        /* 0 stopped, 1 error active, 2 error warning, 3 error passive, 4 bus off */
    uint32_t can_state_changes, can_init_failures, can_restarts;
    uint32_t camera_errors;    /* sensor writes that failed (I2C) or values it refused */
} bt_counters;

typedef void (*bt_console_write_fn)(void *ctx, const char *text, size_t len);

typedef struct {
    bt_config *cfg;
    const bt_counters *cnt;
    bt_console_write_fn write;
    void *ctx;
    const char *version;
    int reinit_request;        /* set by "reinit": the application re-initialises tracking */
    int config_changed;        /* set by a successful "set": the application writes the IP */
    char line[BT_CONSOLE_LINE_MAX + 1];
    size_t len;
    int overlong, bad_char;    /* the line being received */
    uint32_t lines, errors;    /* lines handled, error replies */
} bt_console;

void bt_console_init(bt_console *c, bt_config *cfg, const bt_counters *cnt, bt_console_write_fn write, void *ctx,
                     const char *version);
/* bytes from the UART, any split; a line ends with LF (CR is ignored) */
void bt_console_input(bt_console *c, const uint8_t *bytes, size_t n);
/* stream lines (only when the stream is on) */
void bt_console_pose(bt_console *c, const bt_pose *p, double x_um, double y_um, double angle_deg);
void bt_console_region(bt_console *c, uint32_t frame, uint64_t count, double cog_x, double cog_y);
void bt_console_frame(bt_console *c, uint32_t frame, uint32_t flags, uint32_t regions, uint32_t latency);
/* the time the interrupt handler spent on a frame (its regions and its record) */
void bt_console_timing(bt_console *c, uint32_t frame, uint32_t ns, uint32_t regions, uint32_t poses);

#ifdef __cplusplus
}
#endif
#endif
