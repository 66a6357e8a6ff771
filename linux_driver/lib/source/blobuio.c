/* SPDX-License-Identifier: MIT
 * libblobuio: see blobuio.h. UIO semantics (Linux Documentation/driver-api/uio-howto): read() of
 * exactly 4 bytes blocks until the event count changes and returns it, poll() reports POLLIN on a
 * new event, write() of a 4-byte 1 re-enables a uio_pdrv_genirq interrupt, mmap offset N * page
 * size selects map N. */
#define _POSIX_C_SOURCE 200809L
#include "blobuio.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "bt_regs.h"

static const char *const kMessages[] = {
    "ok",
    "no UIO device with that name (is the overlay loaded, is uio_pdrv_genirq.of_id=generic-uio set?)",
    "permission denied on the UIO device node (udev rule or group membership)",
    "map 0 of the UIO device is missing or smaller than the register map",
    "mmap of the register window failed",
    "the id register does not read 'BLOB' (no bitstream, or the overlay's address is wrong)",
    "the IP's major version is not one this library knows",
    "no interrupt within the timeout",
    "read, write or poll of the UIO device failed"};

const char *bt_uio_strerror(bt_uio_status s) {
    const int i = -(int)s;
    return i >= 0 && i < (int)(sizeof kMessages / sizeof kMessages[0]) ? kMessages[i] : "unknown error";
}

static int read_text(const char *path, char *buf, size_t n) {
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    const size_t got = fread(buf, 1, n - 1, f);
    fclose(f);
    buf[got] = 0;
    while (got && (buf[strlen(buf) - 1] == '\n' || buf[strlen(buf) - 1] == ' ')) buf[strlen(buf) - 1] = 0;
    return 0;
}

static bt_uio_status fail(bt_uio *u, bt_uio_status s) {
    u->errno_value = errno;
    bt_uio_close(u);
    return s;
}

static int connect_unix(const char *path) {
    struct sockaddr_un a;
    memset(&a, 0, sizeof a);
    a.sun_family = AF_UNIX;
    if (strlen(path) >= sizeof a.sun_path) return errno = ENAMETOOLONG, -1;
    memcpy(a.sun_path, path, strlen(path) + 1);
    const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return -1;
    if (connect(fd, (const struct sockaddr *)&a, sizeof a) != 0) {
        const int e = errno;
        close(fd);
        return errno = e, -1;
    }
    return fd;
}

static bt_uio_status check_ip(bt_uio *u) {
    if (bt_uio_read(u, BT_REGS_ID_ADDR) != (uint32_t)BT_REGS_IP_ID) return fail(u, BT_UIO_ID);
    u->version = bt_uio_read(u, BT_REGS_VERSION_ADDR);
    if ((u->version & BT_REGS_VERSION_MAJOR_MASK) >> BT_REGS_VERSION_MAJOR_SHIFT != 0) return fail(u, BT_UIO_VERSION);
    return BT_UIO_OK;
}

bt_uio_status bt_uio_open_sim(bt_uio *u, const char *socket_path) {
    memset(u, 0, sizeof *u);
    u->fd = u->ctl_fd = u->reg_fd = -1;
    u->reg_fd = connect_unix(socket_path); /* first the registers, then the events: the twin's order */
    if (u->reg_fd < 0) return fail(u, errno == EACCES ? BT_UIO_PERMISSION : BT_UIO_NO_DEVICE);
    u->fd = u->ctl_fd = connect_unix(socket_path);
    if (u->fd < 0) return fail(u, BT_UIO_NO_DEVICE);
    u->map_size = 4u * BT_REGS_NUM_REGS;
    return check_ip(u);
}

bt_uio_status bt_uio_open(bt_uio *u, const char *name, const char *root) {
    memset(u, 0, sizeof *u);
    u->fd = u->ctl_fd = u->reg_fd = -1;
    if (!root) root = getenv("BT_UIO_ROOT");
    if (!root) root = "";
    const int fake = root[0] != 0;
    char path[512], text[128];
    snprintf(path, sizeof path, "%s/sys/class/uio", root);
    DIR *dir = opendir(path);
    if (!dir) return fail(u, BT_UIO_NO_DEVICE);
    int found = -1;
    for (struct dirent *e; (e = readdir(dir));) {
        unsigned n;
        char extra;
        if (sscanf(e->d_name, "uio%u%c", &n, &extra) != 1) continue;
        snprintf(path, sizeof path, "%s/sys/class/uio/%s/name", root, e->d_name);
        if (read_text(path, text, sizeof text) == 0 && strcmp(text, name) == 0) {
            found = (int)n;
            break;
        }
    }
    closedir(dir);
    if (found < 0) return fail(u, BT_UIO_NO_DEVICE);
    u->number = (uint32_t)found;
    snprintf(path, sizeof path, "%s/sys/class/uio/uio%d/maps/map0/size", root, found);
    if (read_text(path, text, sizeof text) != 0) return fail(u, BT_UIO_MAP_SIZE);
    char *end;
    const unsigned long size = strtoul(text, &end, 0);
    if (end == text || size < 4u * BT_REGS_NUM_REGS) return fail(u, BT_UIO_MAP_SIZE);
    u->map_size = size;
    snprintf(path, sizeof path, "%s/dev/uio%d", root, found);
    u->fd = open(path, O_RDWR | O_CLOEXEC);
    if (u->fd < 0) return fail(u, errno == EACCES || errno == EPERM ? BT_UIO_PERMISSION : BT_UIO_NO_DEVICE);
    int map_fd = u->fd;
    if (fake) {
        snprintf(path, sizeof path, "%s/dev/uio%d.map0", root, found);
        map_fd = open(path, O_RDWR | O_CLOEXEC);
        if (map_fd < 0) return fail(u, BT_UIO_MMAP);
        snprintf(path, sizeof path, "%s/dev/uio%d.irqcontrol", root, found);
        u->ctl_fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600);
        if (u->ctl_fd < 0) {
            close(map_fd);
            return fail(u, BT_UIO_IO);
        }
    } else {
        u->ctl_fd = u->fd;
    }
    void *m = mmap(NULL, u->map_size, PROT_READ | PROT_WRITE, MAP_SHARED, map_fd, 0); /* map 0: offset 0 */
    if (fake) close(map_fd);
    if (m == MAP_FAILED) return fail(u, BT_UIO_MMAP);
    u->regs = m;
    return check_ip(u);
}

void bt_uio_close(bt_uio *u) {
    if (u->regs) munmap((void *)u->regs, u->map_size);
    if (u->ctl_fd >= 0 && u->ctl_fd != u->fd) close(u->ctl_fd);
    if (u->fd >= 0) close(u->fd);
    if (u->reg_fd >= 0) close(u->reg_fd);
    u->regs = NULL;
    u->fd = u->ctl_fd = u->reg_fd = -1;
}

bt_uio_status bt_uio_wait(bt_uio *u, int timeout_ms) {
    struct pollfd p = {u->fd, POLLIN, 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r == 0) return BT_UIO_TIMEOUT;
    if (r < 0 || !(p.revents & POLLIN)) {
        u->errno_value = errno;
        return BT_UIO_IO;
    }
    uint32_t count;
    if (read(u->fd, &count, sizeof count) != (ssize_t)sizeof count) {
        u->errno_value = errno;
        return BT_UIO_IO;
    }
    if (u->events && count - u->last_count > 1) u->missed += count - u->last_count - 1;
    u->last_count = count;
    u->events++;
    return BT_UIO_OK;
}

bt_uio_status bt_uio_irq_enable(bt_uio *u) {
    const uint32_t one = 1;
    if (write(u->ctl_fd, &one, sizeof one) != (ssize_t)sizeof one) {
        u->errno_value = errno;
        return BT_UIO_IO;
    }
    return BT_UIO_OK;
}

/* the simulation backend: a 9-byte request ('R' or 'W', offset, value), a 4-byte answer */
static uint32_t sim_access(bt_uio *u, char op, uint32_t offset, uint32_t value) {
    uint8_t q[9] = {(uint8_t)op};
    memcpy(q + 1, &offset, 4);
    memcpy(q + 5, &value, 4);
    uint32_t out = 0;
    size_t got = 0;
    if (write(u->reg_fd, q, sizeof q) != (ssize_t)sizeof q) {
        u->errno_value = errno;
        return 0;
    }
    while (got < sizeof out) {
        const ssize_t r = read(u->reg_fd, (uint8_t *)&out + got, sizeof out - got);
        if (r <= 0) {
            u->errno_value = r < 0 ? errno : EPIPE;
            return 0;
        }
        got += (size_t)r;
    }
    return out;
}

uint32_t bt_uio_read(bt_uio *u, uint32_t offset) {
    if (offset >= u->map_size) return 0;
    return u->reg_fd >= 0 ? sim_access(u, 'R', offset, 0) : u->regs[offset / 4];
}

void bt_uio_write(bt_uio *u, uint32_t offset, uint32_t value) {
    if (offset >= u->map_size) return;
    if (u->reg_fd >= 0)
        (void)sim_access(u, 'W', offset, value);
    else
        u->regs[offset / 4] = value;
}

static uint32_t p_read(void *ctx, uint32_t off) { return bt_uio_read(ctx, off); }
static void p_write(void *ctx, uint32_t off, uint32_t v) { bt_uio_write(ctx, off, v); }

void bt_uio_platform(bt_uio *u, bt_platform *p) {
    p->ctx = u;
    p->ip_read = p_read;
    p->ip_write = p_write;
}

int bt_uio_pop(bt_uio *u, uint32_t words[36]) {
    const uint32_t kind = (bt_uio_read(u, BT_REGS_RESULT_KIND_ADDR) & BT_REGS_RESULT_KIND_KIND_MASK) >>
                          BT_REGS_RESULT_KIND_KIND_SHIFT;
    if (kind != BT_REGS_RESULT_KIND_REGION && kind != BT_REGS_RESULT_KIND_FRAME) return 0;
    for (uint32_t i = 0; i < 36; i++) words[i] = bt_uio_read(u, BT_REGS_RESULT_WORD_ADDR(i));
    bt_uio_write(u, BT_REGS_COMMAND_ADDR, BT_REGS_COMMAND_POP_MASK);
    return (int)kind;
}
