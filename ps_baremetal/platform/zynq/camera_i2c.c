/* SPDX-License-Identifier: MIT
 * camera_i2c (ZedBoard build): the camera sensor's I2C bus, the PS's I2C0 through EMIO to Pmod JA
 * (docs/pl/top.md, docs/camera.md "Wiring"). Clock and reset from the SLCR (docs/hardware.md CLK-6,
 * CLK-8, I2C-1): APER_CLK_CTRL bit 18 (I2C0's CPU_1x clock, Linux clkc.c i2c0_aper), I2C_RST_CTRL bit 0
 * pulsed, the controller's clock CPU_1x computed from ARM_CLK_CTRL and CLK_621_TRUE as the SLCR holds
 * them; SCL 400 kHz (both sensors' two-wire interfaces take it). Bus recovery through EMIO GPIO 0 (SCL)
 * and 1 (SDA), wired beside the controller in bt_zed_top (zynq_gpio.h; GPIO's CPU_1x clock APER_CLK_CTRL
 * bit 22). */
#include "cdns_i2c.h"
#include "zynq.h"
#include "zynq_gpio.h"
#include "zynq_clk.h"

#include "bt_i2c.h"

#define SLCR(r) REG32(ZYNQ_SLCR + (r))

static uint32_t mmio_rd(void *ctx, uint32_t off) { return REG32((uintptr_t)ctx + off); }
static void mmio_wr(void *ctx, uint32_t off, uint32_t v) { REG32((uintptr_t)ctx + off) = v; }
static uint64_t now_us(void *ctx) { return (void)ctx, gtimer_now() / (gtimer_hz / 1000000u); }

static void delay_us(void *ctx, uint32_t us) {
    const uint64_t end = now_us(ctx) + us;
    while (now_us(ctx) < end) {
    }
}

static zynq_gpio_pins pins = {.rd = mmio_rd, .wr = mmio_wr, .ctx = (void *)ZYNQ_GPIO, .delay_us = delay_us,
                              .scl = 0, .sda = 1};
static cdns_i2c_dev i2c0 = {.rd = mmio_rd, .wr = mmio_wr, .now_us = now_us, .scl = zynq_gpio_i2c_scl,
                            .sda = zynq_gpio_i2c_sda, .set_sda = zynq_gpio_i2c_set_sda,
                            .delay_us = zynq_gpio_i2c_delay, .ctx = (void *)ZYNQ_I2C0, .pin_ctx = &pins};
static const bt_i2c_bus bus = {&i2c0, cdns_i2c_xfer};

const bt_i2c_bus *bt_camera_i2c(void) {
    const zynq_plls p = {SLCR(ZYNQ_SLCR_ARM_PLL_CTRL), SLCR(ZYNQ_SLCR_DDR_PLL_CTRL), SLCR(ZYNQ_SLCR_IO_PLL_CTRL),
                         ZYNQ_PS_CLK_HZ};
    SLCR(ZYNQ_SLCR_UNLOCK) = ZYNQ_SLCR_UNLOCK_KEY;
    SLCR(ZYNQ_SLCR_APER_CLK_CTRL) |= 1u << 18 | 1u << 22; /* I2C0_CPU_1XCLKACT, GPIO_CPU_1XCLKACT */
    SLCR(ZYNQ_SLCR_I2C_RST_CTRL) = 0x1u;       /* I2C0_CPU1X_RST on, then off */
    SLCR(ZYNQ_SLCR_I2C_RST_CTRL) = 0x0u;
    SLCR(ZYNQ_SLCR_LOCK) = ZYNQ_SLCR_LOCK_KEY;
    i2c0.ref_hz = zynq_cpu_1x_hz(&p, SLCR(ZYNQ_SLCR_ARM_CLK_CTRL), SLCR(ZYNQ_SLCR_CLK_621_TRUE));
    return cdns_i2c_init(&i2c0, 400000u) == 0 ? &bus : 0;
}

/* the sensor module's master clock is its own oscillator's, not known here: 0 lets the driver assume
 * the sensor's typical pixel clock (a module whose EXTCLK is known: return it, and an MT9P031's PLL is
 * set up from it) */
uint32_t bt_camera_extclk_hz(void) { return 0; }
