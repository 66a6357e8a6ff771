/* SPDX-License-Identifier: MIT
 * blobtrackd: the firmware's application (bt_app: library, tracker, protocols) on Linux, on the
 * blobtrack IP through UIO (libblobuio). Poses and frame status go to SocketCAN (raw PF_CAN socket,
 * the DBC's messages) and/or UDP (13-byte datagrams: identifier u32 little-endian, DLC, 8 data
 * bytes); commands come from CAN and from a local console socket speaking the UART protocol
 * (docs/protocol.md). Clean shutdown on SIGTERM/SIGINT; logs to stderr (the journal under systemd).
 * This file is the Linux platform of the application: thin, like platform/zynq/main.c. */
#define _DEFAULT_SOURCE
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <linux/can.h>
#include <linux/can/raw.h>
#endif

#include "blobuio.h"
#include "bt_app.h"
#include "bt_i2cdev.h"

enum { MAX_ITEMS_PER_IRQ = 256 };

typedef struct {
    bt_uio uio;
    int can_fd, udp_fd, listen_fd, client_fd;
    struct sockaddr_in udp_to;
    const char *console_path;
} daemon_t;

static volatile sig_atomic_t stop;
static daemon_t *D; /* the one daemon: the platform operations below serve it (their ctx is its uio) */
static void on_signal(int s) { (void)s, stop = 1; }

static void logf_(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fputs("blobtrackd: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static int p_can_send(void *ctx, const bt_can_frame *f) {
    (void)ctx;
    daemon_t *d = D;
    int ok = 0;
#ifdef __linux__
    if (d->can_fd >= 0) {
        struct can_frame cf = {0};
        cf.can_id = f->id & CAN_SFF_MASK;
        cf.can_dlc = f->dlc > 8 ? 8 : f->dlc;
        memcpy(cf.data, f->data, cf.can_dlc);
        if (write(d->can_fd, &cf, sizeof cf) != (ssize_t)sizeof cf) ok = -1;
    }
#endif
    if (d->udp_fd >= 0) {
        uint8_t b[13] = {(uint8_t)f->id, (uint8_t)(f->id >> 8), (uint8_t)(f->id >> 16), (uint8_t)(f->id >> 24), f->dlc};
        memcpy(b + 5, f->data, 8);
        if (sendto(d->udp_fd, b, sizeof b, 0, (const struct sockaddr *)&d->udp_to, sizeof d->udp_to) != sizeof b)
            ok = -1;
    }
    return ok;
}

static int p_can_recv(void *ctx, bt_can_frame *f) {
    (void)ctx;
    daemon_t *d = D;
#ifdef __linux__
    if (d->can_fd >= 0) {
        struct can_frame cf;
        if (read(d->can_fd, &cf, sizeof cf) == (ssize_t)sizeof cf) {
            f->id = (cf.can_id & CAN_EFF_FLAG) ? 0xFFFFFFFFu : cf.can_id & CAN_SFF_MASK;
            f->dlc = cf.can_dlc > 8 ? 8 : cf.can_dlc;
            memset(f->data, 0, 8);
            memcpy(f->data, cf.data, f->dlc);
            return 1;
        }
    }
#else
    (void)d, (void)f;
#endif
    return 0;
}

static size_t p_uart_read(void *ctx, uint8_t *buf, size_t max) {
    (void)ctx;
    daemon_t *d = D;
    if (d->client_fd < 0) return 0;
    const ssize_t n = read(d->client_fd, buf, max);
    if (n > 0) return (size_t)n;
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) {
        close(d->client_fd);
        d->client_fd = -1;
    }
    return 0;
}

static size_t p_uart_write(void *ctx, const char *text, size_t len) {
    (void)ctx;
    daemon_t *d = D;
    if (d->client_fd < 0) return len; /* nobody listening: the text goes nowhere, as on an idle UART */
    size_t done = 0;
    while (done < len) {
        const ssize_t n = write(d->client_fd, text + done, len - done);
        if (n <= 0) break;
        done += (size_t)n;
    }
    return done;
}

static uint64_t p_time_ns(void *ctx) {
    (void)ctx;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

static int open_can(const char *iface) {
#ifdef __linux__
    const int s = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
    if (s < 0) return -1;
    struct ifreq ifr = {0};
    snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", iface);
    struct sockaddr_can addr = {0};
    if (ioctl(s, SIOCGIFINDEX, &ifr) < 0) {
        close(s);
        return -1;
    }
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(s, (struct sockaddr *)&addr, sizeof addr) < 0) {
        close(s);
        return -1;
    }
    return s;
#else
    (void)iface;
    errno = ENOSYS;
    return -1;
#endif
}

static int open_console(const char *path) {
    const int s = socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0);
    struct sockaddr_un a = {0};
    a.sun_family = AF_UNIX;
    if (s < 0 || strlen(path) >= sizeof a.sun_path) return -1;
    memcpy(a.sun_path, path, strlen(path) + 1);
    unlink(path);
    if (bind(s, (struct sockaddr *)&a, sizeof a) < 0 || listen(s, 1) < 0) {
        close(s);
        return -1;
    }
    return s;
}

/* the configuration file: console commands, one a line ('#' comments); every one must answer OK */
typedef struct {
    char reply[4096];
    size_t len;
} capture_t;
static void capture(void *ctx, const char *text, size_t len) {
    capture_t *c = ctx;
    if (c->len + len < sizeof c->reply) memcpy(c->reply + c->len, text, len), c->len += len;
    c->reply[c->len] = 0;
}

static int apply_config_file(bt_app *app, const char *path) {
    FILE *f = fopen(path, "r");
    if (!f) {
        logf_("cannot read the configuration %s: %s", path, strerror(errno));
        return -1;
    }
    char line[256];
    int n = 0, rc = 0;
    while (fgets(line, sizeof line, f)) {
        n++;
        const char *p = line;
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '#' || *p == '\n' || *p == 0) continue;
        capture_t cap = {.len = 0};
        bt_console con;
        bt_console_init(&con, &app->cfg, &app->cnt, capture, &cap, "0.2.0");
        bt_console_input(&con, (const uint8_t *)p, strlen(p));
        if (p[strlen(p) - 1] != '\n') bt_console_input(&con, (const uint8_t *)"\n", 1);
        if (strstr(cap.reply, "\nOK\n") == NULL && strncmp(cap.reply, "OK\n", 3) != 0) {
            logf_("%s:%d: %s", path, n, cap.reply);
            rc = -1;
        }
    }
    fclose(f);
    return rc;
}

static void usage(void) {
    puts("usage: blobtrackd [--device NAME] [--uio-root DIR | --sim SOCKET] [--can IFACE] [--udp HOST:PORT]\n"
         "                  [--console PATH] [--config FILE] [--camera-i2c DEV [--camera-extclk HZ]]\n"
         "  --device NAME    UIO name of the IP (default blobtrack: the overlay's node name)\n"
         "  --uio-root DIR   a fake sysfs/dev tree (tests)\n"
         "  --sim SOCKET     the digital twin as the device (bt_twin --serve SOCKET: the IP's netlist)\n"
         "  --can IFACE      publish poses and take commands on this SocketCAN interface (e.g. can0)\n"
         "  --udp HOST:PORT  also publish every CAN frame as a 13-byte UDP datagram\n"
         "  --console PATH   Unix socket for the console protocol (default /run/blobtrackd.sock)\n"
         "  --config FILE    console commands applied at start (e.g. set threshold 100)\n"
         "  --camera-i2c DEV the image sensor's I2C bus (i2c-dev, e.g. /dev/i2c-0): the sensor (MT9V034,\n"
         "                   MT9P031) is found there and takes the readout window, exposure and gain;\n"
         "                   without it the IP's ROI filter selects (docs/camera.md)\n"
         "  --camera-extclk HZ the sensor's master clock on this board (MT9P031: its PLL makes 96 MHz from\n"
         "                   it; default: not known, the sensor's typical pixel clock)\n"
         "exit codes: 0 stopped by SIGTERM/SIGINT, 1 device error, 2 usage, 3 CAN/UDP/socket error, 4 bad config");
}

int main(int argc, char **argv) {
    const char *device = "blobtrack", *root = NULL, *can = NULL, *udp = NULL, *config = NULL, *sim = NULL;
    const char *camera = NULL;
    unsigned long extclk = 0;
    static daemon_t d = {.can_fd = -1, .udp_fd = -1, .listen_fd = -1, .client_fd = -1,
                         .console_path = "/run/blobtrackd.sock"};
    D = &d;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage();
            return 0;
        }
        if (!v) {
            logf_("%s needs a value (see --help)", a);
            return 2;
        }
        if (!strcmp(a, "--device")) device = v;
        else if (!strcmp(a, "--uio-root")) root = v;
        else if (!strcmp(a, "--sim")) sim = v;
        else if (!strcmp(a, "--can")) can = v;
        else if (!strcmp(a, "--udp")) udp = v;
        else if (!strcmp(a, "--console")) d.console_path = v;
        else if (!strcmp(a, "--config")) config = v;
        else if (!strcmp(a, "--camera-i2c")) camera = v;
        else if (!strcmp(a, "--camera-extclk")) {
            char *end;
            errno = 0;
            extclk = strtoul(v, &end, 10);
            if (errno || *end || extclk < 1000000 || extclk > 200000000) {
                logf_("--camera-extclk %s: not a clock in Hz (1 MHz .. 200 MHz)", v);
                return 2;
            }
        } else {
            logf_("unknown option %s (see --help)", a);
            return 2;
        }
        i++;
    }
    const bt_uio_status us = sim ? bt_uio_open_sim(&d.uio, sim) : bt_uio_open(&d.uio, device, root ? root : "");
    if (us != BT_UIO_OK) {
        logf_("%s: %s", sim ? sim : device, bt_uio_strerror(us));
        return 1;
    }
    if (can && (d.can_fd = open_can(can)) < 0) {
        logf_("SocketCAN %s: %s", can, strerror(errno));
        return 3;
    }
    if (udp) {
        char host[64];
        int port = 0;
        if (sscanf(udp, "%63[^:]:%d", host, &port) != 2 || port <= 0 || port > 65535 ||
            inet_pton(AF_INET, host, &d.udp_to.sin_addr) != 1) {
            logf_("--udp %s: not HOST:PORT with an IPv4 address", udp);
            return 2;
        }
        d.udp_to.sin_family = AF_INET;
        d.udp_to.sin_port = htons((uint16_t)port);
        if ((d.udp_fd = socket(AF_INET, SOCK_DGRAM, 0)) < 0) return 3;
    }
    if ((d.listen_fd = open_console(d.console_path)) < 0) {
        logf_("console socket %s: %s", d.console_path, strerror(errno));
        return 3;
    }
    static bt_i2cdev cam = {.fd = -1};
    if (camera && bt_i2cdev_open(&cam, camera) != 0) {
        logf_("camera bus %s: %s", camera, strerror(errno));
        return 3;
    }
    bt_platform plat = {0};
    bt_uio_platform(&d.uio, &plat);
    plat.camera_i2c = camera ? &cam.bus : NULL;
    plat.camera_extclk_hz = (uint32_t)extclk;
    plat.can_send = p_can_send;
    plat.can_recv = p_can_recv;
    plat.uart_read = p_uart_read;
    plat.uart_write = p_uart_write;
    plat.time_ns = p_time_ns;
    static bt_app app;
    if (bt_app_init(&app, &plat, 0, 0) != BT_APP_OK) {
        logf_("the IP did not identify itself");
        return 1;
    }
    if (config) {
        if (apply_config_file(&app, config) != 0) return 4;
        bt_app_apply_config(&app);
    }
    signal(SIGTERM, on_signal);
    signal(SIGINT, on_signal);
    signal(SIGPIPE, SIG_IGN);
    bt_uio_irq_enable(&d.uio);
    logf_("running: device %s (uio%u), console %s%s%s%s%s", device, d.uio.number, d.console_path,
          can ? ", CAN " : "", can ? can : "", udp ? ", UDP " : "", udp ? udp : "");
    while (!stop) {
        struct pollfd p[4] = {{d.uio.fd, POLLIN, 0}, {d.listen_fd, POLLIN, 0}, {d.client_fd, POLLIN, 0},
                              {d.can_fd, POLLIN, 0}};
        const int r = poll(p, 4, 200);
        if (r < 0 && errno != EINTR) break;
        if (r > 0 && (p[0].revents & POLLIN)) {
            if (bt_uio_wait(&d.uio, 0) == BT_UIO_OK) {
                bt_app_on_ip_irq(&app, MAX_ITEMS_PER_IRQ);
                bt_uio_irq_enable(&d.uio);
            }
        }
        if (r > 0 && (p[1].revents & POLLIN)) {
            const int c = accept(d.listen_fd, NULL, NULL);
            if (c >= 0) {
                if (d.client_fd >= 0) close(d.client_fd); /* one console at a time: the newest */
                d.client_fd = c;
                fcntl(c, F_SETFL, O_NONBLOCK);
            }
        }
        while (bt_app_poll(&app)) { /* every waiting console line, 128 bytes a call */
        }
    }
    logf_("stopping (%u frames, %u poses, %u missed interrupts)", app.cnt.frames, app.cnt.poses, d.uio.missed);
    if (d.client_fd >= 0) close(d.client_fd);
    close(d.listen_fd);
    unlink(d.console_path);
    if (d.can_fd >= 0) close(d.can_fd);
    if (d.udp_fd >= 0) close(d.udp_fd);
    bt_i2cdev_close(&cam);
    bt_uio_close(&d.uio);
    return 0;
}
