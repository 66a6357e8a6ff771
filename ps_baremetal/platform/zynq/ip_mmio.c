/* SPDX-License-Identifier: MIT
 * ip_mmio (ZedBoard build): the BLOB IP's registers at the PS7's M_AXI_GP0 window. */
#include "zynq.h"

void bt_ip_init(void);
void bt_ip_init(void) {}

uint32_t bt_ip_read(uint32_t off);
uint32_t bt_ip_read(uint32_t off) { return REG32(ZYNQ_PL_BLOB + off); }

void bt_ip_write(uint32_t off, uint32_t v);
void bt_ip_write(uint32_t off, uint32_t v) { REG32(ZYNQ_PL_BLOB + off) = v; }
