/* SPDX-License-Identifier: MIT
 * The kernel side of i2c-dev for tests of linux_driver/lib/source/bt_i2cdev.c, written from the kernel's
 * user ABI and documentation, not from the driver: ioctl(fd, I2C_RDWR, struct i2c_rdwr_ioctl_data *)
 * (linux/i2c-dev.h: at most I2C_RDWR_IOCTL_MAX_MSGS messages, one combined transfer with a single stop,
 * returns the number of messages), struct i2c_msg with I2C_M_RD for reads (linux/i2c.h), and the fault
 * codes of Documentation/i2c/fault-codes.rst (ENXIO: the address was not acknowledged). Behind it the
 * register-level sensor model of pl/sim/sensor answers its address. Linked into the test's shared
 * library with -Bsymbolic, so that bt_i2cdev.c's ioctl() is this one. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <stdarg.h>
#include <string.h>
#include <sys/ioctl.h>

#include "bt_sensor_model.h"

/* what the tests look at and set */
bt_sensor_model *fake_sensor;     /* the device on the bus (NULL: none) */
int fake_fd = -1;                 /* the fd that is the adapter (others: ENOTTY) */
int fake_fail_errno;              /* the next ioctl fails with this errno (0: none) */
int fake_eintr;                   /* the next n ioctls are interrupted (EINTR) */
unsigned fake_calls, fake_nmsgs, fake_flags[2], fake_lens[2], fake_addrs[2];

int ioctl(int fd, unsigned long req, ...) {
    va_list ap;
    va_start(ap, req);
    struct i2c_rdwr_ioctl_data *d = va_arg(ap, struct i2c_rdwr_ioctl_data *);
    va_end(ap);
    fake_calls++;
    if (fd != fake_fd) return errno = EBADF, -1;
    if (req != I2C_RDWR) return errno = ENOTTY, -1;
    if (fake_eintr > 0) return fake_eintr--, errno = EINTR, -1;
    if (!d || d->nmsgs == 0 || d->nmsgs > I2C_RDWR_IOCTL_MAX_MSGS) return errno = EINVAL, -1;
    fake_nmsgs = d->nmsgs;
    for (unsigned i = 0; i < d->nmsgs && i < 2; i++)
        fake_flags[i] = d->msgs[i].flags, fake_lens[i] = d->msgs[i].len, fake_addrs[i] = d->msgs[i].addr;
    if (fake_fail_errno) {
        const int e = fake_fail_errno;
        fake_fail_errno = 0;
        return errno = e, -1;
    }
    /* this model carries what the sensors need: a write, a read, or a write then (repeated start) a read */
    const struct i2c_msg *w = NULL, *r = NULL;
    for (unsigned i = 0; i < d->nmsgs; i++) {
        const struct i2c_msg *m = &d->msgs[i];
        if (m->flags & ~I2C_M_RD) return errno = EOPNOTSUPP, -1;
        if (m->flags & I2C_M_RD) {
            if (r) return errno = EOPNOTSUPP, -1;
            r = m;
        } else {
            if (w || r) return errno = EOPNOTSUPP, -1;
            w = m;
        }
        if (m->addr != d->msgs[0].addr) return errno = EOPNOTSUPP, -1;
    }
    const __u16 addr = d->msgs[0].addr;
    if (!fake_sensor || addr != fake_sensor->addr) return errno = ENXIO, -1;
    if (bt_sm_xfer(fake_sensor, (uint8_t)addr, w ? w->buf : NULL, w ? w->len : 0, r ? r->buf : NULL,
                   r ? r->len : 0) != 0)
        return errno = ENXIO, -1;
    return (int)d->nmsgs;
}
