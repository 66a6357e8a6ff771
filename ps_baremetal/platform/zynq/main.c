/* SPDX-License-Identifier: MIT
 * main: the Zynq platform of the application (ZedBoard and QEMU builds share this file): GIC,
 * timers, UART1 at 115200 from the SLCR's clocks, the IP and CAN backends, the interrupt of the IP
 * (61) draining the result stream in its handler (at most BT_IRQ_ITEMS items a call: the line is a
 * level, so the rest comes in the next call, after the other interrupts had their turn), a 10 ms
 * tick, and a main loop that serves the console and CAN between interrupts.
 * A card without a bitstream: the PL is never touched (ip_mmio.c checks PCFG_DONE), the console
 * says so and keeps answering, CAN reports its state. */
#include "bt_app.h"
#include "zynq.h"

enum { BT_IRQ_ITEMS = 32, BT_TICK_US = 10000, BT_CONSOLE_BAUD = 115200 };

/* the backends, chosen at link time: ip_mmio.c + can_xcan.c (ZedBoard), ip_replay.c + can_log.c (QEMU) */
int bt_ip_init(void);               /* 1: the PL (or its stand-in) can be accessed */
uint32_t bt_ip_read(uint32_t off);
void bt_ip_write(uint32_t off, uint32_t v);
void bt_ip_console_input(const uint8_t *buf, size_t n);
void bt_ip_after_irq(void);         /* the stand-in's level interrupt: pending again while items wait */
int bt_can_init(uint32_t bitrate);
void bt_can_service(void);
int bt_can_send(const bt_can_frame *f);
int bt_can_recv(bt_can_frame *f);
void bt_can_health_get(bt_can_health *h);
const bt_i2c_bus *bt_camera_i2c(void); /* camera_i2c.c (ZedBoard: I2C0 through EMIO), camera_none.c (QEMU) */
uint32_t bt_camera_extclk_hz(void);

static bt_app app;
static uint32_t can_bitrate;
static volatile uint32_t isr_count, ticks;

static uint32_t p_ip_read(void *ctx, uint32_t off) { return (void)ctx, bt_ip_read(off); }
static void p_ip_write(void *ctx, uint32_t off, uint32_t v) { (void)ctx, bt_ip_write(off, v); }
static int p_can_send(void *ctx, const bt_can_frame *f) { return (void)ctx, bt_can_send(f); }
static int p_can_recv(void *ctx, bt_can_frame *f) { return (void)ctx, bt_can_recv(f); }
static void p_can_status(void *ctx, bt_can_health *h) { (void)ctx, bt_can_health_get(h); }
static int p_can_set_bitrate(void *ctx, uint32_t bitrate) {
    (void)ctx;
    if (bitrate == can_bitrate) return 0;
    can_bitrate = bitrate;
    return bt_can_init(bitrate);
}
static size_t p_uart_read(void *ctx, uint8_t *buf, size_t max) {
    (void)ctx;
    const size_t n = uart_read(buf, max);
    bt_ip_console_input(buf, n);
    return n;
}
static size_t p_uart_write(void *ctx, const char *text, size_t len) { return (void)ctx, uart_write(text, len); }
static uint64_t p_time_ns(void *ctx) { return (void)ctx, gtimer_now() * 1000000000ull / gtimer_hz; }
static uint32_t p_uart_errors(void *ctx) { return (void)ctx, uart_errors(); }

/* the sensor on the camera bus (camera_i2c, set in main) takes the readout window; without one the
 * IP's ROI filter selects the fast-tracking window */
static bt_platform zynq = {0, p_ip_read, p_ip_write, p_can_send, p_can_recv, p_can_status, p_can_set_bitrate,
                           p_uart_read, p_uart_write, p_time_ns, p_uart_errors, NULL, 0};

static void blob_isr(void *ctx) {
    isr_count++;
    bt_app_on_ip_irq(ctx, BT_IRQ_ITEMS);
    bt_ip_after_irq();
}

static void tick(void *ctx) { /* wakes the main loop: CAN start-up, bus-off and retries move on */
    (void)ctx;
    ticks++;
}

static void say(const char *s) {
    size_t n = 0;
    while (s[n]) n++;
    (void)uart_write(s, n);
}

void bt_fault(int kind) {
    static const char *const names[] = {"", "undefined instruction", "svc", "prefetch abort", "data abort", "fiq"};
    say("\nblobtrack: fault: ");
    say(names[kind > 0 && kind < 6 ? kind : 0]);
    say("\n");
    uart_flush();
    for (;;) __asm__ volatile("wfi");
}

static void console_report(void) {
    const uart_setting *u = uart_setting_used();
    char buf[128];
    size_t n = 0;
    static const char a[] = "blobtrack: console ", b[] = " baud (UART reference ", c[] = " MHz, CD ", d[] = ", BDIV ";
    n += bt_fmt_str(buf + n, a);
    n += bt_fmt_u32(buf + n, u->baud);
    n += bt_fmt_str(buf + n, b);
    n += bt_fmt_mhz(buf + n, u->ref_hz);
    n += bt_fmt_str(buf + n, c);
    n += bt_fmt_u32(buf + n, u->cd);
    n += bt_fmt_str(buf + n, d);
    n += bt_fmt_u32(buf + n, u->bdiv);
    buf[n++] = ')', buf[n++] = '\n';
    (void)uart_write(buf, n);
}

int main(void) {
    gic_init();
    gtimer_init();
    (void)uart_init(BT_CONSOLE_BAUD);
    console_report();
    const int pl = bt_ip_init();
    if (!pl)
        say("blobtrack: the PL is not configured (devcfg PCFG_DONE is 0): no bitstream loaded, the BLOB IP is "
            "not accessed; the console and CAN status keep working (docs/flashing.md)\n");
    if (pl) { /* the camera bus runs through the PL (EMIO): only with a bitstream */
        zynq.camera_i2c = bt_camera_i2c();
        zynq.camera_extclk_hz = bt_camera_extclk_hz();
    }
    const bt_app_status st = bt_app_init(&app, &zynq, 0, 0);
    if (pl && st == BT_APP_NO_IP) say("blobtrack: no BLOB IP at 0x43C00000 (is the bitstream the blobtrack design?)\n");
    if (st == BT_APP_VERSION) say("blobtrack: the BLOB IP has a version this firmware does not know\n");
    if (st != BT_APP_OK) { /* bt_app_init stopped before the configuration: CAN still starts */
        can_bitrate = app.cfg.can_bitrate;
        (void)bt_can_init(can_bitrate);
    }
    gic_set_level_triggered(IRQ_BLOB_RESULT);
    gic_set_level_triggered(IRQ_BLOB_FRAME);
    gic_set_priority(IRQ_BLOB_RESULT, 0xA8); /* below the UART, CAN and tick: a busy IP never starves them */
    gic_attach(IRQ_BLOB_RESULT, blob_isr, &app);
    if (st == BT_APP_OK) gic_enable(IRQ_BLOB_RESULT, 1);
    gtimer_tick_start(BT_TICK_US, tick, 0);
    irq_on();
    for (;;) {
        const uint32_t s = irq_save(); /* the console and CAN commands change what the handler uses */
        bt_can_service();
        const int more = bt_app_poll(&app);
        if (!more) __asm__ volatile("wfi"); /* wakes on a pending interrupt, taken when IRQs are on again */
        irq_restore(s);                     /* with more input waiting: the interrupts get their turn first */
    }
}
