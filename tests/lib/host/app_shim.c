/* SPDX-License-Identifier: MIT
 * app_shim: the application (bt_app) built for the host with its platform given by the test (cffi):
 * the test owns no bt_app layout, only these accessors. */
#include "bt_app.h"

static bt_app app;
static bt_platform plat;

bt_platform *shim_platform(void) { return &plat; }
int shim_init(uint32_t w, uint32_t h) { return (int)bt_app_init(&app, &plat, w, h); }
int shim_poll(void) { return bt_app_poll(&app); }
int shim_irq(int max_items) { return bt_app_on_ip_irq(&app, max_items); }
const bt_counters *shim_counters(void) { return &app.cnt; }

/* the camera sensor: the register-level model of pl/sim/sensor on a model I2C bus (no time passes) */
#include "bt_sensor_model.h"

static bt_sensor_model sensor;
static int bus_xfer(void *ctx, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen) {
    return bt_sm_xfer(ctx, addr, w, wlen, r, rlen) == 0 ? BT_I2C_OK : BT_I2C_NACK_ADDR;
}
static bt_i2c_bus bus = {&sensor, bus_xfer};

bt_sensor_model *shim_sensor(int kind, uint8_t addr) {
    bt_sm_init(&sensor, kind, addr);
    plat.camera_i2c = &bus;
    return &sensor;
}
