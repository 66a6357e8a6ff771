/* SPDX-License-Identifier: MIT
 * bt_optics: barrel-distortion correction of a position (thesis eq. 5.6-5.8) and the scale
 * from pixels to micrometres. Portable C11.
 */
#ifndef BT_OPTICS_H
#define BT_OPTICS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double cx, cy;     /* centre of distortion c, pixels */
    double k;          /* distortion parameter, 1/pixel^2 (0: no correction) */
    double pitch_um;   /* micrometres per pixel */
} bt_optics;

/* p_u = (p_d - c)(1 + k r_d^2) + c with r_d = |p_d - c| (eq. 5.8): undistorted pixel coordinates */
void bt_optics_undistort(const bt_optics *o, double xd, double yd, double *xu, double *yu);
/* The inverse: the sensor pixel that shows undistorted position (xu, yu), r_d solved from
 * r_u = r_d (1 + k r_d^2) by Newton's method (at most 20 steps, to 1e-9 px). Returns 0, or -1 when
 * there is no solution (pincushion k < 0 beyond r_u = 2 / (3 sqrt(-3k))): the point is returned as it is. */
int bt_optics_distort(const bt_optics *o, double xu, double yu, double *xd, double *yd);
/* pixels to micrometres, with the origin kept at pixel (0, 0) */
double bt_optics_um(const bt_optics *o, double px);

#ifdef __cplusplus
}
#endif
#endif
