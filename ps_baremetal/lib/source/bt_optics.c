/* SPDX-License-Identifier: MIT
 * bt_optics: eq. 5.8 costs six multiplications and five additions per position (the thesis
 * quotes 12.5 us for it on its embedded processor; the Cortex-A9 needs well under 1 us).
 * Eq. 5.9 is eq. 5.8 without the final + c, i.e. coordinates relative to the centre; we keep
 * image coordinates so that poses, ROIs and the camera window share one frame of reference.
 */
#include "bt_optics.h"

void bt_optics_undistort(const bt_optics *o, double xd, double yd, double *xu, double *yu) {
    const double dx = xd - o->cx, dy = yd - o->cy;
    const double s = 1.0 + o->k * (dx * dx + dy * dy);
    *xu = dx * s + o->cx;
    *yu = dy * s + o->cy;
}

double bt_optics_um(const bt_optics *o, double px) { return px * o->pitch_um; }
