/* SPDX-License-Identifier: MIT
 * bt_i2cdev: the camera sensor's bus through Linux i2c-dev (see bt_i2cdev.h).
 * LNX-I2C-1: I2C_RDWR (0x0707) takes a struct i2c_rdwr_ioctl_data {msgs, nmsgs}, at most 42 messages,
 *   performed as one combined transfer with a single stop; it returns the number of messages done, or
 *   -1 with errno (linux/i2c-dev.h, Documentation/i2c/dev-interface.rst).
 * LNX-I2C-2: struct i2c_msg {addr (7-bit), flags, len, buf}; I2C_M_RD (0x0001) marks a read
 *   (linux/i2c.h).
 * LNX-I2C-3: fault codes: ENXIO the address was not acknowledged, EREMOTEIO/EIO a data byte was not
 *   (adapters differ), EAGAIN arbitration lost, ETIMEDOUT, EBUSY the bus stayed busy
 *   (Documentation/i2c/fault-codes.rst).
 */
#define _DEFAULT_SOURCE
#include "bt_i2cdev.h"

#include <errno.h>
#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <sys/ioctl.h>
#include <unistd.h>

int bt_i2cdev_status(int err) {
    switch (err) {
    case 0: return BT_I2C_OK;
    case ENXIO: return BT_I2C_NACK_ADDR;
    case EREMOTEIO:
    case EIO: return BT_I2C_NACK_DATA;
    case EAGAIN: return BT_I2C_ARB_LOST;
    case ETIMEDOUT: return BT_I2C_TIMEOUT;
    case EBUSY: return BT_I2C_BUSY;
    default: return BT_I2C_ARG; /* EINVAL, EOPNOTSUPP, ...: a transfer this adapter cannot carry */
    }
}

static int xfer(void *ctx, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen) {
    bt_i2cdev *d = ctx;
    if (d->fd < 0 || addr > 0x7F || (wlen == 0 && rlen == 0) || wlen > UINT16_MAX || rlen > UINT16_MAX)
        return BT_I2C_ARG;
    struct i2c_msg m[2];
    __u32 n = 0;
    if (wlen) m[n++] = (struct i2c_msg){addr, 0, (__u16)wlen, (__u8 *)(uintptr_t)w};
    if (rlen) m[n++] = (struct i2c_msg){addr, I2C_M_RD, (__u16)rlen, r};
    struct i2c_rdwr_ioctl_data data = {m, n};
    int rc;
    do {
        rc = ioctl(d->fd, I2C_RDWR, &data);
    } while (rc < 0 && errno == EINTR);
    if (rc == (int)n) return d->last_errno = 0, BT_I2C_OK;
    d->last_errno = rc < 0 ? errno : EIO; /* fewer messages than asked for: the rest was not done */
    return bt_i2cdev_status(d->last_errno);
}

int bt_i2cdev_open(bt_i2cdev *d, const char *path) {
    d->last_errno = 0;
    d->bus.ctx = d;
    d->bus.xfer = xfer;
    d->fd = open(path, O_RDWR | O_CLOEXEC);
    return d->fd < 0 ? -1 : 0;
}

void bt_i2cdev_close(bt_i2cdev *d) {
    if (d->fd >= 0) close(d->fd);
    d->fd = -1;
}
