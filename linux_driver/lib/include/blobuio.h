/* SPDX-License-Identifier: MIT
 * libblobuio: the blobtrack IP from Linux user space through UIO (uio_pdrv_genirq), no kernel
 * driver of our own. Finds the device by its UIO name (never a fixed /dev/uioN), checks its
 * register map's size, maps it, waits for interrupts with a timeout and counts missed ones, and
 * gives register access in the form of the firmware's bt_platform operations, so the application
 * (bt_app), the register mocks and the Verilator model are driven the same way.
 * Every failure is a distinct bt_uio_status with a message (bt_uio_strerror). */
#ifndef BLOBUIO_H
#define BLOBUIO_H

#include <stddef.h>
#include <stdint.h>

#include "bt_platform.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    BT_UIO_OK = 0,
    BT_UIO_NO_DEVICE = -1,    /* no /sys/class/uio/uioN/name with that name */
    BT_UIO_PERMISSION = -2,   /* the device node exists but may not be opened (udev rule, group) */
    BT_UIO_MAP_SIZE = -3,     /* maps/map0/size missing or smaller than the register map */
    BT_UIO_MMAP = -4,         /* mmap of map 0 failed */
    BT_UIO_ID = -5,           /* the id register does not read 'BLOB' (no bitstream, wrong address) */
    BT_UIO_VERSION = -6,      /* an IP major version this library does not know */
    BT_UIO_TIMEOUT = -7,      /* no interrupt within the time */
    BT_UIO_IO = -8            /* read/write/poll of the device failed */
} bt_uio_status;

typedef struct {
    int fd;                   /* the device: events (read, poll) and, on a real system, the map */
    int ctl_fd;               /* where interrupt re-enables are written (fd itself on a real system) */
    int reg_fd;               /* the simulation backend's register connection (-1: the mapped window) */
    volatile uint32_t *regs;
    size_t map_size;
    uint32_t number;          /* N of /dev/uioN */
    uint32_t last_count;      /* the event count of the last interrupt */
    uint32_t events, missed;  /* interrupts seen, and those that a jump in the count shows were missed */
    uint32_t version;
    int errno_value;          /* errno of the last failure */
} bt_uio;

const char *bt_uio_strerror(bt_uio_status s);
/* root: "" or NULL for the real system; otherwise a folder holding a fake sys/class/uio and dev/
 * (tests; the environment variable BT_UIO_ROOT is used when root is NULL). In a fake root the map
 * is dev/uioN.map0 (a regular file) and re-enables are appended to dev/uioN.irqcontrol, because one
 * file cannot be both a mappable window and an event source outside the kernel. */
bt_uio_status bt_uio_open(bt_uio *u, const char *name, const char *root);
/* The simulation backend: the digital twin as the device (pl/verilator/bt_twin.cpp --serve PATH),
 * on the Unix socket PATH. Register accesses are AXI4-Lite transactions on the Verilator model of
 * the synthesized IP, the event connection behaves as /dev/uioN (poll, 4-byte read of the count,
 * 4-byte 1 to re-enable), so the application and blobtrackd run on it unchanged. */
bt_uio_status bt_uio_open_sim(bt_uio *u, const char *socket_path);
void bt_uio_close(bt_uio *u);
/* wait for an interrupt; BT_UIO_OK after one (u->events, u->missed updated), BT_UIO_TIMEOUT */
bt_uio_status bt_uio_wait(bt_uio *u, int timeout_ms);
/* re-enable the interrupt (a 4-byte 1 written to the device) */
bt_uio_status bt_uio_irq_enable(bt_uio *u);
uint32_t bt_uio_read(bt_uio *u, uint32_t offset);
void bt_uio_write(bt_uio *u, uint32_t offset, uint32_t value);
/* ip_read / ip_write of a bt_platform through this device (the other operations are left as they are) */
void bt_uio_platform(bt_uio *u, bt_platform *p);

/* the head of the result stream: 0 nothing, 1 region, 2 frame record, with its words; then popped */
int bt_uio_pop(bt_uio *u, uint32_t words[36]);

#ifdef __cplusplus
}
#endif
#endif
