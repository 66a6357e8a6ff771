# SPDX-License-Identifier: MIT
"""A register-level model of the Zynq-7000 CAN controller, written from its documented behaviour
(UG585 ch. 18; ../shared/FACTS.md), for testing the firmware's xcan driver without a board:
- after a software reset (SRR.SRST) the controller is in configuration mode (SR.CONFIG);
- BRPR and BTR are writable only in configuration mode (writes are ignored otherwise); an
  acceptance filter's mask and ID are writable only while its AFR enable bit is 0;
- SRR.CEN leaves configuration mode; normal mode (SR.NORMAL) follows after 11 recessive bits,
  modelled as `normal_after` reads of SR (never, when None);
- writing TXFIFO_DW2 queues the frame from ID, DLC, DW1, DW2 (64 deep, SR.TXFLL when full);
  in normal mode queued frames go onto the bus unless the bus is stalled;
- a received frame is popped once all four RX FIFO words have been read; ISR.RXNEMP follows
  the FIFO (it cannot be cleared while a frame waits);
- ISR bits are cleared by writing 1 to ICR; ESR is write-1-to-clear;
- bus-off (SR.ESTAT = 3, ISR.BSOFF) is left only by a reset."""
from __future__ import annotations

from collections import deque

SRR, MSR, BRPR, BTR, ECR, ESR, SR, ISR, IER, ICR = 0x00, 0x04, 0x08, 0x0C, 0x10, 0x14, 0x18, 0x1C, 0x20, 0x24
TXID, TXDLC, TXDW1, TXDW2, RXID, RXDLC, RXDW1, RXDW2, AFR = 0x30, 0x34, 0x38, 0x3C, 0x50, 0x54, 0x58, 0x5C, 0x60
AFMR = (0x64, 0x6C, 0x74, 0x7C)
AFIR = (0x68, 0x70, 0x78, 0x80)
RXNEMP, ERROR, BSOFF, TXOK = 1 << 7, 1 << 8, 1 << 9, 1 << 1


class XcanModel:
    def __init__(self, normal_after: int | None = 2) -> None:
        self.normal_after = normal_after
        self.bus: list[tuple[int, int, bytes]] = []  # (id, dlc, data) sent
        self.stalled = False
        self.rx: deque[list[int]] = deque()
        self.log: list[tuple[str, int, int]] = []
        self.reset()

    def reset(self) -> None:
        self.mode = "config"
        self.srr = 0
        self.brpr = self.btr = self.msr = 0
        self.ecr = self.esr = self.isr = self.ier = 0
        self.afr = 0
        self.afmr = [0] * 4
        self.afir = [0] * 4
        self.tx_regs = [0, 0, 0]
        self.txq: deque[tuple[int, int, int, int]] = deque()
        self.rx_read: set[int] = set()
        self.sr_reads = 0
        self.bus_off = False

    # -- what a test does to the bus
    def inject(self, ident: int, data: bytes, extended: bool = False) -> None:
        word = (ident & 0x7FF) << 21 if not extended else (ident >> 18 & 0x7FF) << 21 | 1 << 19 | (ident & 0x3FFFF) << 1
        d = data.ljust(8, b"\0")
        self.rx.append([word, len(data) << 28, int.from_bytes(d[:4], "big"), int.from_bytes(d[4:], "big")])

    def go_bus_off(self) -> None:
        self.bus_off = True
        self.isr |= BSOFF
        self.ecr = 0xFF

    def _transmit(self) -> None:
        while self.mode == "normal" and not self.stalled and not self.bus_off and self.txq:
            ident, dlc, w1, w2 = self.txq.popleft()
            data = (w1.to_bytes(4, "big") + w2.to_bytes(4, "big"))[: dlc >> 28]
            self.bus.append((ident >> 21, dlc >> 28, data))
            self.isr |= TXOK

    # -- the bus interface the driver sees
    def read(self, off: int) -> int:
        self.log.append(("r", off, 0))
        if off == SR:
            self.sr_reads += 1
            if self.mode == "starting" and self.normal_after is not None and self.sr_reads >= self.normal_after:
                self.mode = "normal"
                self._transmit()
            estat = 3 if self.bus_off else (1 if self.mode == "normal" else 0)
            return ((self.mode == "config") * 1 | (self.mode == "normal") * (1 << 3) | estat << 7
                    | (len(self.txq) >= 64) << 10)
        if off == ISR:
            return self.isr | (RXNEMP if self.rx else 0)
        if off in (RXID, RXDLC, RXDW1, RXDW2):
            if not self.rx:
                return 0
            word = self.rx[0][(off - RXID) // 4]
            self.rx_read.add(off)
            if len(self.rx_read) == 4:  # all four words read: the frame leaves the FIFO
                self.rx.popleft()
                self.rx_read.clear()
            return word
        return {SRR: self.srr, MSR: self.msr, BRPR: self.brpr, BTR: self.btr, ECR: self.ecr, ESR: self.esr,
                IER: self.ier, AFR: self.afr}.get(off, 0)

    def write(self, off: int, v: int) -> None:
        self.log.append(("w", off, v))
        if off == SRR:
            if v & 1:
                self.reset()
                return
            self.srr = v & 2
            if v & 2:
                if self.mode == "config":
                    self.mode = "starting"
                    self.sr_reads = 0
            else:
                self.mode = "config"
        elif off in (BRPR, BTR, MSR):
            if self.mode == "config":
                setattr(self, {BRPR: "brpr", BTR: "btr", MSR: "msr"}[off], v & {BRPR: 0xFF, BTR: 0x1FF, MSR: 7}[off])
        elif off == ICR:
            self.isr &= ~v
        elif off == ESR:
            self.esr &= ~v
        elif off == IER:
            self.ier = v
        elif off in (TXID, TXDLC, TXDW1):
            self.tx_regs[(off - TXID) // 4] = v
        elif off == TXDW2:
            if len(self.txq) < 64:
                self.txq.append((self.tx_regs[0], self.tx_regs[1], self.tx_regs[2], v))
            self._transmit()
        elif off == AFR:
            self.afr = v & 0xF
        elif off in AFMR or off in AFIR:
            k = (AFMR if off in AFMR else AFIR).index(off)
            if not self.afr >> k & 1:
                (self.afmr if off in AFMR else self.afir)[k] = v
