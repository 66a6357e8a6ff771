# SPDX-License-Identifier: MIT
"""A fake UIO device for the tests, laid out as libblobuio expects under a root prefix: sysfs name and
map size, a file-backed register window (dev/uioN.map0), an event FIFO (dev/uioN) that a helper
writes 4-byte counts into (read and poll on it behave as on a UIO node), and dev/uioN.irqcontrol
where re-enables land."""
from __future__ import annotations

import os
import struct
from pathlib import Path

from blobtrack import regs


class FakeUio:
    def __init__(self, root: Path, number: int = 0, name: str = "blobtrack", size: int = 0x10000,
                 ident: int = 0x424C4F42, version: int = 0x00000200) -> None:
        self.root, self.number = root, number
        d = root / "sys/class/uio" / f"uio{number}"
        (d / "maps/map0").mkdir(parents=True)
        (d / "name").write_text(name + "\n")
        (d / "maps/map0/size").write_text(f"0x{size:08x}\n")
        (d / "maps/map0/addr").write_text("0x43c00000\n")
        dev = root / "dev"
        dev.mkdir(exist_ok=True)
        self.map = dev / f"uio{number}.map0"
        self.map.write_bytes(b"\0" * max(size, 4))
        self.poke(regs.address("id"), ident)
        self.poke(regs.address("version"), version)
        self.poke(regs.address("size"), 1023 | 1024 << 16)
        self.events = dev / f"uio{number}"
        os.mkfifo(self.events)
        self.irqcontrol = dev / f"uio{number}.irqcontrol"
        self._w = None
        self.count = 0

    def poke(self, offset: int, value: int) -> None:
        with open(self.map, "r+b") as f:
            f.seek(offset)
            f.write(struct.pack("<I", value))

    def peek(self, offset: int) -> int:
        with open(self.map, "rb") as f:
            f.seek(offset)
            return struct.unpack("<I", f.read(4))[0]

    def interrupt(self, count: int | None = None) -> None:
        """The kernel's event counter reaches count (default: one more)."""
        if self._w is None:
            self._w = os.open(self.events, os.O_WRONLY | os.O_NONBLOCK)
        self.count = self.count + 1 if count is None else count
        os.write(self._w, struct.pack("<I", self.count))

    def enables(self) -> list[int]:
        data = self.irqcontrol.read_bytes() if self.irqcontrol.exists() else b""
        return list(struct.unpack(f"<{len(data) // 4}I", data))
