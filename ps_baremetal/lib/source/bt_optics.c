/* SPDX-License-Identifier: MIT
 * bt_optics: eq. 5.8 costs six multiplications and five additions per position (the thesis
 * quotes 12.5 us for it on its embedded processor; the Cortex-A9 needs well under 1 us).
 * Eq. 5.9 is eq. 5.8 without the final + c, i.e. coordinates relative to the centre; we keep
 * image coordinates so that poses, ROIs and the camera window share one frame of reference.
 */
#include "bt_optics.h"

#include <math.h>

void bt_optics_undistort(const bt_optics *o, double xd, double yd, double *xu, double *yu) {
    const double dx = xd - o->cx, dy = yd - o->cy;
    const double s = 1.0 + o->k * (dx * dx + dy * dy);
    *xu = dx * s + o->cx;
    *yu = dy * s + o->cy;
}

int bt_optics_distort(const bt_optics *o, double xu, double yu, double *xd, double *yd) {
    const double dx = xu - o->cx, dy = yu - o->cy;
    const double ru = sqrt(dx * dx + dy * dy);
    *xd = xu, *yd = yu;
    if (o->k == 0 || ru == 0) return 0;
    if (o->k < 0 && ru * ru * o->k * -27.0 >= 4.0) return -1; /* beyond the maximum of r (1 + k r^2) */
    double r = ru;
    for (int i = 0; i < 20; i++) {
        const double d = 1.0 + 3.0 * o->k * r * r;
        if (!(d > 0)) return -1;
        const double step = (r * (1.0 + o->k * r * r) - ru) / d;
        r -= step;
        if (fabs(step) < 1e-9) break;
    }
    *xd = o->cx + dx * r / ru;
    *yd = o->cy + dy * r / ru;
    return 0;
}

double bt_optics_um(const bt_optics *o, double px) { return px * o->pitch_um; }
