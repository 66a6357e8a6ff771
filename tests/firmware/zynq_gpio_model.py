# SPDX-License-Identifier: MIT
"""The Zynq-7000 GPIO controller's EMIO bank (bank 2) as docs/hardware.md GPIO-1..GPIO-3 describe it (UG585
ch. 14, Linux gpio-zynq.c), not from our driver: DATA (0x048) output data, DATA_RO (0x068) the pins'
levels, DIRM (0x284) direction (1 output), OUTEN (0x208 + 0x80 = 0x288) output enable, all reset to 0. A pin
drives when it is an output and enabled (the PS7's EMIOGPIOTN); bt_zed_top makes EMIO GPIO 0 and 1 open
drain on SCL and SDA (a driven 0 pulls the line, anything else leaves it to the pull-up), and both lines'
levels come back on those pins."""
from __future__ import annotations

DATA, DATA_RO, DIRM, OUTEN = 0x048, 0x068, 0x284, 0x288


class ZynqGpioModel:
    def __init__(self, bus) -> None:
        self.bus = bus  # a CdnsI2cModel: its set_scl/set_sda/sda are the board's lines
        self.regs = {DATA: 0, DIRM: 0, OUTEN: 0}

    def _pull(self, pin: int) -> bool:
        m = 1 << pin
        return bool(self.regs[DIRM] & m and self.regs[OUTEN] & m and not self.regs[DATA] & m)

    def _apply(self) -> None:
        self.bus.set_scl(0 if self._pull(0) else 1)
        self.bus.set_sda(0 if self._pull(1) else 1)

    def read(self, off: int) -> int:
        if off == DATA_RO:
            return self.bus.scl_level | self.bus.sda() << 1
        return self.regs.get(off, 0)

    def write(self, off: int, v: int) -> None:
        if off in self.regs:
            self.regs[off] = v & 0xFFFFFFFF
            self._apply()
