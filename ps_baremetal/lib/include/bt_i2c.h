/* SPDX-License-Identifier: MIT
 * bt_i2c: the I2C bus as the portable library sees it. A platform provides one struct of operations
 * (the ZedBoard: the Zynq's Cadence I2C0 through EMIO, platform/zynq/cdns_i2c.c; the digital twin: the
 * model bus of its sensor model); the sensor drivers (bt_sensor.h) call nothing else.
 * Portable C11: no hardware, no OS.
 */
#ifndef BT_I2C_H
#define BT_I2C_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    BT_I2C_OK = 0,
    BT_I2C_NACK_ADDR = -1, /* nobody acknowledged the address */
    BT_I2C_NACK_DATA = -2, /* the device refused a byte */
    BT_I2C_ARB_LOST = -3,  /* another master won the bus */
    BT_I2C_TIMEOUT = -4,   /* the controller did not finish in time (the bus is then recovered) */
    BT_I2C_BUSY = -5,      /* the bus stayed busy (SDA or SCL held low), recovery did not free it */
    BT_I2C_ARG = -6        /* a transfer this bus cannot carry (length 0 both ways, too long) */
} bt_i2c_status;

typedef struct {
    void *ctx;
    /* One transaction with the device at the 7-bit address addr: wlen bytes written, then, when
     * rlen > 0, a repeated start and rlen bytes read (the last one not acknowledged), then a stop.
     * Returns BT_I2C_OK or a negative bt_i2c_status. */
    int (*xfer)(void *ctx, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen);
} bt_i2c_bus;

/* the error's name, for logs */
const char *bt_i2c_status_name(int status);

#ifdef __cplusplus
}
#endif
#endif
