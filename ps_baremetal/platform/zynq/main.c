/* SPDX-License-Identifier: MIT
 * main: the Zynq platform of the application (ZedBoard and QEMU builds share this file): GIC,
 * timers, UART1, the IP and CAN backends, the interrupt of the IP (61) draining the result stream
 * in its handler, and a main loop that serves the console and CAN commands between interrupts. */
#include "bt_app.h"
#include "zynq.h"

/* the backends, chosen at link time: ip_mmio.c + can_xcan.c (ZedBoard), ip_replay.c + can_log.c (QEMU) */
void bt_ip_init(void);
uint32_t bt_ip_read(uint32_t off);
void bt_ip_write(uint32_t off, uint32_t v);
int bt_can_init(uint32_t bitrate);
int bt_can_send(const bt_can_frame *f);
int bt_can_recv(bt_can_frame *f);
void bt_can_state(uint32_t *tec, uint32_t *rec, uint32_t *errors, uint32_t *bus_off);

int bt_replay_console_seen;
static bt_app app;
static uint32_t can_bitrate;
static volatile uint32_t isr_count;

static uint32_t p_ip_read(void *ctx, uint32_t off) { return (void)ctx, bt_ip_read(off); }
static void p_ip_write(void *ctx, uint32_t off, uint32_t v) { (void)ctx, bt_ip_write(off, v); }
static int p_can_send(void *ctx, const bt_can_frame *f) { return (void)ctx, bt_can_send(f); }
static int p_can_recv(void *ctx, bt_can_frame *f) { return (void)ctx, bt_can_recv(f); }
static void p_can_status(void *ctx, uint32_t *tec, uint32_t *rec, uint32_t *err, uint32_t *off) {
    (void)ctx;
    bt_can_state(tec, rec, err, off);
}
static int p_can_set_bitrate(void *ctx, uint32_t bitrate) {
    (void)ctx;
    if (bitrate == can_bitrate) return 0;
    can_bitrate = bitrate;
    return bt_can_init(bitrate);
}
static size_t p_uart_read(void *ctx, uint8_t *buf, size_t max) {
    (void)ctx;
    const size_t n = uart_read(buf, max);
    for (size_t i = 0; i < n && !bt_replay_console_seen; i++) /* the first whole console line */
        if (buf[i] == '\n') bt_replay_console_seen = 1;
    return n;
}
static size_t p_uart_write(void *ctx, const char *text, size_t len) { return (void)ctx, uart_write(text, len); }
static uint64_t p_time_ns(void *ctx) { return (void)ctx, gtimer_now() * 1000000000ull / gtimer_hz; }
static uint32_t p_uart_errors(void *ctx) { return (void)ctx, uart_errors(); }

/* camera_window NULL: no image-sensor driver yet, the IP's ROI filter selects the fast-tracking window */
static const bt_platform zynq = {0, p_ip_read, p_ip_write, p_can_send, p_can_recv, p_can_status, p_can_set_bitrate,
                                  p_uart_read, p_uart_write, p_time_ns, p_uart_errors, NULL};

static void blob_isr(void *ctx) {
    isr_count++;
    bt_app_on_ip_irq(ctx, 0);
}

void bt_fault(int kind) {
    static const char *const names[] = {"", "undefined instruction", "svc", "prefetch abort", "data abort", "fiq"};
    static const char msg[] = "\nblobtrack: fault: ";
    uart_write(msg, sizeof msg - 1);
    const char *n = names[kind > 0 && kind < 6 ? kind : 0];
    size_t len = 0;
    while (n[len]) len++;
    uart_write(n, len);
    uart_write("\n", 1);
    uart_flush();
    for (;;) __asm__ volatile("wfi");
}

int main(void) {
    gic_init();
    gtimer_init();
    uart_init(115200);
    bt_ip_init();
    const bt_app_status st = bt_app_init(&app, &zynq, 0, 0);
    if (st != BT_APP_OK) {
        static const char no_ip[] = "blobtrack: no BLOB IP at 0x43C00000 (is the bitstream loaded?)\n";
        static const char version[] = "blobtrack: the BLOB IP has a version this firmware does not know\n";
        if (st == BT_APP_NO_IP)
            uart_write(no_ip, sizeof no_ip - 1);
        else
            uart_write(version, sizeof version - 1);
    }
    gic_attach(IRQ_BLOB_RESULT, blob_isr, &app);
    if (st == BT_APP_OK) gic_enable(IRQ_BLOB_RESULT, 1);
    irq_on();
    for (;;) {
        const uint32_t s = irq_save(); /* the console and CAN commands change what the handler uses */
        bt_app_poll(&app);
        __asm__ volatile("wfi");       /* wakes on a pending interrupt, taken when IRQs are on again */
        irq_restore(s);
    }
}
