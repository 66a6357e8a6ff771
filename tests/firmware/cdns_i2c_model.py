# SPDX-License-Identifier: MIT
"""A register-level model of the Zynq-7000 I2C controller (Cadence) in master mode with a bus of devices,
written from docs/hardware.md (rows I2C-1 to I2C-9: UG585 ch. 20 and B.16, Linux i2c-cadence.c), not from
our driver. It keeps its own time (`now_us`), and a transfer goes on at the SCL rate the divisors give:
- CR: RW bit 0, MS 1, NEA 2, ACK_EN 3, HOLD 4, CLR_FIFO 6 (clears both FIFOs and the transfer size, reads
  back 0), DIV_B 13:8, DIV_A 15:14; SCL = ref / (22 (DIV_A + 1) (DIV_B + 1)) (I2C-2);
- writing ADDR in master mode starts a transfer (I2C-4): transmit sends the address and the FIFO's bytes
  (at most 16, more set TX_OVF), receive the address and then reads XFER_SIZE bytes into the FIFO (SR.RXDV
  while it holds one; more than 16 unread set RX_OVF); XFER_SIZE reads the bytes still in the transmit FIFO,
  or the bytes still to receive (I2C-5);
- a transfer ends with ISR.COMP; without HOLD the controller sends a stop, with HOLD it keeps the bus (SCL
  low) and the next ADDR write starts with a repeated start; HOLD cleared while the bus is kept sends the
  stop, unless an ADDR write follows before the bus moves on (Linux clears HOLD, then writes ADDR, for the
  last message of a repeated-start transfer) (I2C-6);
- a device that does not acknowledge its address or a byte: ISR.NACK, the rest is not sent, stop (or hold);
  another master winning: ISR.ARB_LOST, the bus released (I2C-7);
- ISR is write-1-to-clear; SR.BA is set from a start to its stop, and while a device holds SDA low (I2C-8);
- a device holding SDA low lets it go after its remaining clocks on SCL (bus recovery, I2C-9).
Devices are called once per transaction (start .. stop), with the bytes written and how many are read."""
from __future__ import annotations

from collections import deque
from collections.abc import Callable

CR, SR, ADDR, DATA, ISR, XFER_SIZE, TIME_OUT, IMR, IER, IDR = 0x00, 0x04, 0x08, 0x0C, 0x10, 0x14, 0x1C, 0x20, 0x24, 0x28
RW, MS, NEA, ACK_EN, HOLD, CLR_FIFO = 1, 2, 4, 8, 16, 64
RXDV, BA = 1 << 5, 1 << 8
COMP, DATA_I, NACK, TO, RX_OVF, TX_OVF, RX_UNF, ARB_LOST = 1, 2, 4, 8, 32, 64, 128, 512

# a device: (address byte acknowledged?) and per transaction (written bytes, read count) -> read bytes
Device = Callable[[bytes, int], bytes]


class CdnsI2cModel:
    def __init__(self, ref_hz: int = 111_111_111) -> None:
        self.ref_hz = ref_hz
        self.now_us = 0.0
        self.devices: dict[int, Device] = {}
        self.nack_data_at: dict[int, int] = {}  # address -> index of the written byte it refuses
        self.lose_arbitration = False           # the next transfer loses arbitration after its address
        self.stretch_forever = False            # the addressed device holds SCL low for good
        self.sda_held_clocks = 0                # a device holds SDA low for this many more SCL clocks
        self.cr = self.isr = self.xfer = 0
        self.timeout_reg = 0x1F
        self.imr = 0x2FF
        self.tx: deque[int] = deque()
        self.rx: deque[int] = deque()
        self.active = False    # a transfer in progress
        self.kept = False      # the bus kept after a transfer (HOLD)
        self.release_pending = False
        self.pending_w: bytes | None = None  # bytes written in this transaction, not yet delivered
        self.addr = 0
        self.bits = 0.0        # bit times elapsed in the current transfer
        self.plan: list[tuple[str, int]] = []  # the transfer's bytes: ("addr"|"tx"|"rx", value)
        self.log: list[tuple[str, int, bytes, int]] = []  # ("xfer", addr, written, read count)
        self.starts = self.repeated_starts = self.stops = 0
        self.scl_level, self.sda_driven = 1, 1
        self.scl_pulses = 0

    # --- time -------------------------------------------------------------------------------------
    def scl_hz(self) -> float:
        a, b = self.cr >> 14 & 3, self.cr >> 8 & 0x3F
        return self.ref_hz / (22 * (a + 1) * (b + 1))

    def advance(self, us: float) -> None:
        self.now_us += us
        if self.release_pending:
            self.release_pending = False
            if self.kept and not self.active:
                self._stop()
        if not self.active or self.stretch_forever or self.sda_held_clocks > 0:
            return
        if not self.plan:  # the FIFO was cleared under a transfer: it ends with the byte on the bus
            self._end(0)
            return
        self.bits += us * 1e-6 * self.scl_hz()
        while self.active and self.plan and self.bits >= 9:
            self.bits -= 9
            self._byte()

    # --- bus --------------------------------------------------------------------------------------
    def sr(self) -> int:
        busy = self.active or self.kept or self.sda_held_clocks > 0
        return (RXDV if self.rx else 0) | (BA if busy else 0)

    def _deliver(self, rlen: int) -> bytes:
        w = self.pending_w or b""
        self.pending_w = None
        self.log.append(("xfer", self.addr, w, rlen))
        return self.devices[self.addr](w, rlen)

    def _stop(self) -> None:
        if self.pending_w is not None:
            self._deliver(0)
        self.kept = False
        self.stops += 1

    def _end(self, flag: int) -> None:
        self.active = False
        self.isr |= flag
        if self.cr & HOLD:
            self.kept = True
        else:
            self._stop()

    def _byte(self) -> None:
        kind, value = self.plan.pop(0)
        if kind == "addr":
            if self.lose_arbitration:
                self.lose_arbitration = False
                self.active = self.kept = False
                self.pending_w = None
                self.isr |= ARB_LOST
                return
            if self.addr not in self.devices:
                self.pending_w = None
                self._end(NACK)
                return
            if self.cr & RW:  # the device's bytes: one transaction with what was written before
                data = self._deliver(self.xfer)
                self.plan = [("rx", b) for b in data[:self.xfer]]
                if not self.plan:
                    self._end(COMP)
            elif not self.tx:
                self._end(COMP)
            return
        if kind == "tx":
            b = self.tx.popleft()
            index = len(self.pending_w or b"")
            self.pending_w = (self.pending_w or b"") + bytes([b])
            if self.nack_data_at.get(self.addr) == index:
                self._end(NACK)
                return
            if not self.tx:
                self._end(COMP)
            return
        if len(self.rx) >= 16:
            self.isr |= RX_OVF
        else:
            self.rx.append(value)
        self.xfer -= 1
        if self.xfer == 0:
            self._end(COMP)

    def _start(self, addr: int) -> None:
        self.addr = addr & 0x7F
        if self.kept:
            self.repeated_starts += 1
        else:
            self.starts += 1
            self.pending_w = None
        self.kept = False
        self.release_pending = False
        self.active, self.bits = True, 0.0  # while a device holds SDA the start waits (advance)
        if self.cr & RW:
            self.plan = [("addr", 0)]
        else:
            self.plan = [("addr", 0)] + [("tx", 0)] * len(self.tx)

    # --- recovery pins (bus recovery through GPIO) --------------------------------------------------
    def set_scl(self, level: int) -> None:
        if level and not self.scl_level:
            self.scl_pulses += 1
            if self.sda_held_clocks > 0:
                self.sda_held_clocks -= 1
        self.scl_level = level

    def sda(self) -> int:
        return 0 if self.sda_held_clocks > 0 or not self.sda_driven else 1

    def set_sda(self, level: int) -> None:
        self.sda_driven = level

    # --- registers --------------------------------------------------------------------------------
    def read(self, off: int) -> int:
        if off == CR:
            return self.cr
        if off == SR:
            return self.sr()
        if off == ADDR:
            return self.addr
        if off == DATA:
            if not self.rx:
                self.isr |= RX_UNF
                return 0
            return self.rx.popleft()
        if off == ISR:
            return self.isr
        if off == XFER_SIZE:
            return len(self.tx) if not self.cr & RW else self.xfer
        if off == TIME_OUT:
            return self.timeout_reg
        if off == IMR:
            return self.imr
        return 0

    def write(self, off: int, v: int) -> None:
        if off == CR:
            if self.kept and self.cr & HOLD and not v & HOLD:
                self.release_pending = True
            self.cr = v & ~CLR_FIFO & 0xFFFF
            if v & CLR_FIFO:
                self.tx.clear(), self.rx.clear()
                self.xfer = 0
                if self.active:  # what was still to go is gone (Linux aborts a transfer this way)
                    self.plan = []
        elif off == ADDR:
            if self.cr & MS:
                self._start(v)
        elif off == DATA:
            if len(self.tx) >= 16:
                self.isr |= TX_OVF
            else:
                self.tx.append(v & 0xFF)
        elif off == ISR:
            self.isr &= ~v
        elif off == XFER_SIZE:
            self.xfer = v & 0xFF
        elif off == TIME_OUT:
            self.timeout_reg = v & 0xFF
        elif off == IER:
            self.imr &= ~v
        elif off == IDR:
            self.imr |= v & 0x2FF
