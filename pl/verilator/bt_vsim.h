/* SPDX-License-Identifier: MIT
 * bt_vsim: C API of the Verilator model of bt_core (the GHDL-synthesized netlist).
 * A virtual camera streams frames with the same timing options as the VHDL
 * testbench; regions and frame status are collected per frame.
 */
#ifndef BT_VSIM_H
#define BT_VSIM_H
#include <stdint.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct bt_vsim bt_vsim;

typedef struct {
    uint8_t threshold;
    uint8_t weight_offset; /* 1: w = I - threshold */
    uint32_t min_count, max_count;
    uint16_t roi_x0, roi_y0, roi_x1, roi_y1;
} bt_vsim_config;

typedef struct {
    uint32_t hblank, vblank, dv_delay, fv_pad;
    uint32_t dv_skip;         /* data valid low every second clock */
    uint32_t stall_permille;  /* random data-valid stalls */
    uint64_t seed;
} bt_vsim_timing;

enum { BT_FRAME = 0, BT_TRUNC = 1, BT_RAGGED = 2, BT_EMPTY = 3 };

typedef struct {
    int32_t frame;      /* index of the frame it belongs to */
    int32_t passed;     /* 1: passed the filter, 0: suppressed */
    int64_t latency;    /* clocks from the end of the row below its last row (or frame end) */
    int64_t f[17];      /* raw features in the order of docs/semantics.md */
} bt_vsim_region;

typedef struct {
    int32_t frame;
    uint32_t regions, dropped, flags, max_join, max_fin, max_rr, max_labels;
    int64_t done_latency;  /* clocks from the frame's last data beat to its frame-done strobe */
    int64_t frame_clocks;
    uint32_t width, height;          /* what the core saw of the frame */
    uint32_t cyc_start, cyc_last;    /* the core's time stamps (In_Cycle = the model's clock count) */
    uint32_t cyc_done;               /* the clock count at the frame-done strobe */
} bt_vsim_done;

bt_vsim *bt_vsim_new(void);
void bt_vsim_free(bt_vsim *s);
void bt_vsim_set_config(bt_vsim *s, const bt_vsim_config *c);
void bt_vsim_set_timing(bt_vsim *s, const bt_vsim_timing *t);
/* Stream one frame (pixels row-major, w x h); for BT_TRUNC, frame valid drops after
 * rows_lim full rows and beats_lim beats of the next one. Returns 0, or -1 on bad arguments. */
int bt_vsim_frame(bt_vsim *s, const uint8_t *px, int w, int h, int mode, int rows_lim, int beats_lim);
/* Run until every streamed frame has its frame-done strobe; returns 0, or -1 after max_clocks. */
int bt_vsim_finish(bt_vsim *s, uint64_t max_clocks);
uint64_t bt_vsim_clocks(const bt_vsim *s);
int bt_vsim_region_count(const bt_vsim *s);
const bt_vsim_region *bt_vsim_region_at(const bt_vsim *s, int i);
int bt_vsim_done_count(const bt_vsim *s);
const bt_vsim_done *bt_vsim_done_at(const bt_vsim *s, int i);

#ifdef __cplusplus
}
#endif
#endif
