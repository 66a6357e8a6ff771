/* SPDX-License-Identifier: MIT
 * camera_none (QEMU build): QEMU 7.2's xilinx-zynq-a9 has no model of the PS's I2C controller (its
 * binary has the Cadence UART and GEM, no Cadence I2C; docs/camera.md), so the replayed IP's frames come
 * without a sensor: the application uses the IP's ROI filter, as on a board without a camera bus. */
#include "bt_i2c.h"

const bt_i2c_bus *bt_camera_i2c(void) { return 0; }
uint32_t bt_camera_extclk_hz(void) { return 0; }
