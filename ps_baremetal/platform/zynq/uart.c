/* SPDX-License-Identifier: MIT
 * Cadence UART1 (the ZedBoard's USB-UART): receive and transmit rings filled and drained by its
 * interrupt. Transmit is enabled in CR (the reset value leaves it off). A full transmit ring
 * is drained by polling the FIFO, for at most 50 ms, so no caller waits forever. */
#include "zynq.h"

enum {
    CR = 0x00, MR = 0x04, IER = 0x08, IDR = 0x0C, ISR = 0x14, BAUDGEN = 0x18, RXWM = 0x20, SR = 0x2C, FIFO = 0x30,
    BAUDDIV = 0x34,
    SR_RXEMPTY = 1u << 1, SR_TXFULL = 1u << 4,
    I_RXTRIG = 1u << 0, I_TXEMPTY = 1u << 3, I_RXOVR = 1u << 5, I_FRAME = 1u << 6, I_PARE = 1u << 7,
    RX_N = 1024, TX_N = 16384
};
#define U(r) REG32(ZYNQ_UART1 + (r))

static volatile uint8_t rx[RX_N], tx[TX_N];
static volatile uint32_t rx_head, rx_tail, tx_head, tx_tail, errors;

static void tx_pump(void) {
    while (tx_tail != tx_head && !(U(SR) & SR_TXFULL)) {
        U(FIFO) = tx[tx_tail % TX_N];
        tx_tail++;
    }
    if (tx_tail == tx_head)
        U(IDR) = I_TXEMPTY;
    else
        U(IER) = I_TXEMPTY;
}

static void uart_isr(void *ctx) {
    (void)ctx;
    const uint32_t isr = U(ISR);
    U(ISR) = isr;
    if (isr & (I_RXOVR | I_FRAME | I_PARE)) errors++;
    while (!(U(SR) & SR_RXEMPTY)) {
        const uint8_t b = (uint8_t)U(FIFO);
        if (rx_head - rx_tail < RX_N) {
            rx[rx_head % RX_N] = b;
            rx_head++;
        } else {
            errors++;
        }
    }
    tx_pump();
}

void uart_init(uint32_t baud) {
    U(IDR) = 0x1FFFu;
    U(CR) = 0x28u | 0x03u; /* disable RX and TX, reset both FIFOs */
    U(MR) = 0x20u;         /* 8 data bits, no parity, 1 stop bit */
    /* 100 MHz reference (UART_REF_CLK of the ZedBoard's PS configuration): baud = ref / (CD (BDIV + 1)) */
    const uint32_t bdiv = 6, cd = (100000000u + baud * (bdiv + 1) / 2) / (baud * (bdiv + 1));
    U(BAUDGEN) = cd;
    U(BAUDDIV) = bdiv;
    U(RXWM) = 1;
    U(ISR) = 0x1FFFu;
    U(CR) = 0x14u; /* RX and TX enabled */
    gic_attach(IRQ_UART1, uart_isr, 0);
    gic_enable(IRQ_UART1, 1);
    U(IER) = I_RXTRIG | I_RXOVR | I_FRAME | I_PARE;
}

size_t uart_read(uint8_t *buf, size_t max) {
    const uint32_t s = irq_save();
    size_t n = 0;
    while (n < max && rx_tail != rx_head) {
        buf[n++] = rx[rx_tail % RX_N];
        rx_tail++;
    }
    irq_restore(s);
    return n;
}

/* Text goes into the ring only; the transmit interrupt moves it to the FIFO. So a writer's cost does
 * not depend on how full the FIFO happens to be (the interrupt handler's instruction count stays
 * the same from run to run), and only a full ring makes a writer pump the FIFO itself. */
size_t uart_write(const char *text, size_t len) {
    size_t n = 0;
    uint64_t t0 = 0;
    while (n < len) {
        const uint32_t s = irq_save();
        while (n < len && tx_head - tx_tail < TX_N) {
            tx[tx_head % TX_N] = (uint8_t)text[n++];
            tx_head++;
        }
        if (n < len)
            tx_pump(); /* the ring is full: make room by polling the FIFO */
        else
            U(IER) = I_TXEMPTY;
        irq_restore(s);
        if (n < len) { /* ring full: drain by polling, with a time limit */
            if (!t0) t0 = gtimer_now();
            if (gtimer_now() - t0 > gtimer_hz / 20u) break;
        }
    }
    return n;
}

void uart_flush(void) {
    const uint64_t t0 = gtimer_now();
    while (tx_tail != tx_head && gtimer_now() - t0 < gtimer_hz / 10u) {
        const uint32_t s = irq_save();
        tx_pump();
        irq_restore(s);
    }
}

uint32_t uart_errors(void) { return errors; }
