/* SPDX-License-Identifier: MIT
 * zynq_gpio: the Zynq-7000 GPIO controller's EMIO pins (bank 2: EMIO GPIO 0..31) as open-drain lines,
 * for the I2C bus recovery (bt_zed_top wires EMIO GPIO 0 to SCL and 1 to SDA beside the controller:
 * docs/camera.md). Register access through the device's operations (host tests: a model written from
 * docs/hardware.md GPIO-1..GPIO-3). Sources: UG585 ch. 14 and B.19 (gpio); Linux
 * drivers/gpio/gpio-zynq.c (ZYNQ_GPIO_DATA_OFFSET, _DATA_RO_, _DIRM_, _OUTEN_; banks of 32, 22, 32, 32). */
#ifndef BT_ZYNQ_GPIO_H
#define BT_ZYNQ_GPIO_H

#include <stdint.h>

enum {
    ZYNQ_GPIO_EMIO_BANK = 2,
    ZYNQ_GPIO_DATA = 0x040 + 4 * ZYNQ_GPIO_EMIO_BANK,     /* 0x048: output data */
    ZYNQ_GPIO_DATA_RO = 0x060 + 4 * ZYNQ_GPIO_EMIO_BANK,  /* 0x068: the pins' levels */
    ZYNQ_GPIO_DIRM = 0x204 + 0x40 * ZYNQ_GPIO_EMIO_BANK,  /* 0x284: 1 output */
    ZYNQ_GPIO_OUTEN = 0x208 + 0x40 * ZYNQ_GPIO_EMIO_BANK  /* 0x288: 1 output enabled (EMIOGPIOTN) */
};

typedef struct {
    uint32_t (*rd)(void *ctx, uint32_t off);
    void (*wr)(void *ctx, uint32_t off, uint32_t v);
    void *ctx;
    void (*delay_us)(void *ctx, uint32_t us);
    unsigned scl, sda;         /* EMIO pins of the I2C recovery: 0 and 1 on bt_zed_top */
} zynq_gpio_pins;

/* an EMIO pin as open drain: level 0 pulls it low (data 0, output, enabled), 1 releases it (disabled) */
void zynq_gpio_open_drain(zynq_gpio_pins *p, unsigned pin, int level);
int zynq_gpio_level(zynq_gpio_pins *p, unsigned pin);
/* cdns_i2c_dev's recovery operations on pin_ctx = a zynq_gpio_pins */
void zynq_gpio_i2c_scl(void *pins, int level);
int zynq_gpio_i2c_sda(void *pins);
void zynq_gpio_i2c_set_sda(void *pins, int level);
void zynq_gpio_i2c_delay(void *pins, uint32_t us);

#endif
