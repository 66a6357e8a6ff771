/* SPDX-License-Identifier: MIT
 * bt_region: a region of the BLOB IP's result stream and its derived values.
 * Portable C11: no hardware, no OS, no allocation; the same code runs in the
 * bare-metal firmware, the Linux daemon and the digital twin.
 * Formulas: docs/semantics.md ("Derived features") and docs/postprocessing.md.
 */
#ifndef BT_REGION_H
#define BT_REGION_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The 17 raw features, exact integers, in the order of docs/semantics.md. */
typedef struct {
    uint64_t count;
    uint64_t min_x, max_x, min_y, max_y;
    uint64_t sum_x, sum_y;
    uint64_t sum_xx, sum_yy, sum_xy;
    uint64_t sum_w, sum_wx, sum_wy;
    int64_t min_xpy, max_xpy, min_xmy, max_xmy;
} bt_region_raw;

enum { BT_REGION_WORDS = 34, BT_OCTAGON_MAX = 8 };

/* Derived values (double). */
typedef struct {
    double cog_x, cog_y;          /* centre of gravity */
    int has_wcog;                 /* 0 when sum_w = 0 */
    double wcog_x, wcog_y;        /* weighted centre of gravity */
    double cxx, cyy, cxy;         /* covariance, n - 1 denominator (0 for n = 1) */
    double angle;                 /* principal axis, radians, 0.5 atan2(2 cxy, cxx - cyy) */
    double l1, l2;                /* eigenvalues, l1 >= l2 >= 0 */
    double aspect;                /* sqrt(l1 / l2): the thesis' PC_e; INFINITY for a line, 1 for a point */
    double elongation;            /* 1 - l2 / l1 (0 for a disc or a point, 1 for a line) */
    int n_vertices;               /* of the bounding octagon */
    double octagon[BT_OCTAGON_MAX][2];
    double octagon_area;          /* shoelace area of the octagon (pixel centres) */
    double bbox_area;             /* (max_x - min_x + 1)(max_y - min_y + 1), pixels */
    double octagon_pixels;        /* pixel centres inside the bounding octagon (its convex-hull estimate) */
    double density;               /* count / bbox_area, in (0, 1] */
    double solidity;              /* count / octagon_pixels, in (0, 1] */
    double roundness;             /* count / (4 pi l1): 1 for a disc, b/a for an ellipse, 1 for one pixel */
} bt_region_derived;

typedef enum {
    BT_REGION_OK = 0,
    BT_REGION_EMPTY = -1,         /* count = 0: not a region */
    BT_REGION_INCONSISTENT = -2   /* raw features that no set of pixels can have */
} bt_region_status;

/* Raw features from the result window's words 0..33 (64-bit little-endian word pairs). */
bt_region_status bt_region_from_words(const uint32_t words[BT_REGION_WORDS], bt_region_raw *out);
/* The position a tracker uses: the weighted centre of gravity, or the centre of gravity when the
 * weights sum to 0 (six raw features suffice, so a driver reads only their words). */
bt_region_status bt_region_centre(uint64_t count, uint64_t sum_x, uint64_t sum_y, uint64_t sum_w, uint64_t sum_wx,
                                  uint64_t sum_wy, double *x, double *y);
/* Every derived value; returns an error, and leaves *out zeroed, for an empty or inconsistent region. */
bt_region_status bt_region_derive(const bt_region_raw *r, bt_region_derived *out);

#ifdef __cplusplus
}
#endif
#endif
