/* SPDX-License-Identifier: MIT
 * bt_i2cdev: the camera sensor's I2C bus on Linux, through i2c-dev (/dev/i2c-N): the bt_i2c_bus of the
 * portable library (bt_i2c.h) for blobtrackd, so that the same sensor drivers and application set the
 * sensor's window, exposure and gain under Linux as on bare metal. A transaction is one I2C_RDWR ioctl
 * (one write message, and a read message after a repeated start; one stop), the kernel's adapter
 * driver (i2c-cadence on the Zynq's I2C0) doing the bus work. Facts: docs/hardware.md, rows LNX-I2C-*.
 */
#ifndef BT_I2CDEV_H
#define BT_I2CDEV_H

#include "bt_i2c.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int fd;            /* the opened /dev/i2c-N, -1 when closed */
    int last_errno;    /* errno of the last failed ioctl (0: none) */
    bt_i2c_bus bus;    /* what bt_platform.camera_i2c points to */
} bt_i2cdev;

/* opens path (e.g. "/dev/i2c-0"); 0, or -1 with errno set */
int bt_i2cdev_open(bt_i2cdev *d, const char *path);
void bt_i2cdev_close(bt_i2cdev *d);
/* the bt_i2c_status of an I2C_RDWR errno (Documentation/i2c/fault-codes.rst) */
int bt_i2cdev_status(int err);

#ifdef __cplusplus
}
#endif
#endif
