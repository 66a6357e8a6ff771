/* SPDX-License-Identifier: MIT
 * zynq_gpio: see zynq_gpio.h. */
#include "zynq_gpio.h"

static void set_bit(zynq_gpio_pins *p, uint32_t off, unsigned pin, int on) {
    const uint32_t v = p->rd(p->ctx, off), m = 1u << pin;
    p->wr(p->ctx, off, on ? v | m : v & ~m);
}

void zynq_gpio_open_drain(zynq_gpio_pins *p, unsigned pin, int level) {
    if (pin > 31) return;
    if (level) {
        set_bit(p, ZYNQ_GPIO_OUTEN, pin, 0); /* released: the pull-up makes it high */
        return;
    }
    set_bit(p, ZYNQ_GPIO_DATA, pin, 0); /* data first: the pin never drives a 1 */
    set_bit(p, ZYNQ_GPIO_DIRM, pin, 1);
    set_bit(p, ZYNQ_GPIO_OUTEN, pin, 1);
}

int zynq_gpio_level(zynq_gpio_pins *p, unsigned pin) {
    return pin <= 31 && (p->rd(p->ctx, ZYNQ_GPIO_DATA_RO) >> pin & 1u);
}

void zynq_gpio_i2c_scl(void *pins, int level) {
    zynq_gpio_pins *p = pins;
    zynq_gpio_open_drain(p, p->scl, level);
}
int zynq_gpio_i2c_sda(void *pins) {
    zynq_gpio_pins *p = pins;
    return zynq_gpio_level(p, p->sda);
}
void zynq_gpio_i2c_set_sda(void *pins, int level) {
    zynq_gpio_pins *p = pins;
    zynq_gpio_open_drain(p, p->sda, level);
}
void zynq_gpio_i2c_delay(void *pins, uint32_t us) {
    zynq_gpio_pins *p = pins;
    if (p->delay_us) p->delay_us(p->ctx, us);
}
