# SPDX-License-Identifier: MIT
"""The digital twin's core: the firmware's application (the same C sources as the ARM build) on the
Verilator model of the synthesized bt_axi_blob, driven frame by frame (pl/verilator/bt_twin.cpp).
Every register access of the application is an AXI4-Lite transaction on the netlist; its interrupt
handler runs while irq_region is high. CAN frames come back as the DBC's messages."""
from __future__ import annotations

import math
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Self

import numpy as np

from blobtrack.hostinfo import cpu_model
from blobtrack.images import write_pgm
from blobtrack.rtl.files import AXI_FILES, RTL_FILES
from blobtrack.workspace import ROOT, SimulationError, build_dir, cached_build, run_tool

C_SOURCES = sorted((ROOT / "ps_baremetal/lib/source").glob("*.c")) + [ROOT / "ps_baremetal/app/source/bt_app.c",
                                                                     ROOT / "pl/sim/sensor/bt_sensor_model.c"]
INCLUDES = [ROOT / p for p in ("ps_baremetal/include", "ps_baremetal/lib/include", "ps_baremetal/app/include",
                               "pl/sim/sensor")]
HARNESS = ROOT / "pl/verilator/bt_twin.cpp"


@dataclass(frozen=True)
class TwinSize:
    width: int = 752
    height: int = 480

    @property
    def generics(self) -> dict[str, int | str]:
        # labels and join queue: bt_core's defaults, the worst-case bounds for this width
        return {"MAX_W_G": self.width, "MAX_H_G": self.height, "FIFO_DEPTH_G": 64,
                "MONITOR_G": "true"}  # the core's simulation-only checks as logic: the twin stops on a hazard


def build(size: TwinSize = TwinSize()) -> Path:
    for tool in ("ghdl", "verilator", "g++", "gcc"):
        if shutil.which(tool) is None:
            raise SimulationError(f"{tool} is not installed (run `make setup`)")
    files = [ROOT / f for f in RTL_FILES + AXI_FILES] + C_SOURCES + [HARNESS] + \
        sorted(p for i in INCLUDES for p in i.glob("*.h"))

    def compile_twin(tmp: Path) -> None:
        work = tmp / "ghdl"
        work.mkdir()
        for f in RTL_FILES + AXI_FILES:
            run_tool(["ghdl", "-a", "--std=08", f"--workdir={work}", str(ROOT / f)], tmp)
        res = run_tool(["ghdl", "--synth", "--std=08", f"--workdir={work}",
                    *[f"-g{k}={v}" for k, v in size.generics.items()], "--out=verilog", "bt_axi_blob"], tmp)
        (tmp / "bt_twin.v").write_text(res.stdout)
        objs = []
        for c in C_SOURCES:  # the application and library as C11, as on the ARM
            o = tmp / (c.stem + ".o")
            run_tool(["gcc", "-std=c11", "-Wall", "-Wextra", "-Werror", "-O2", "-c", *[f"-I{i}" for i in INCLUDES],
                  str(c), "-o", str(o)], tmp)
            objs.append(str(o))
        run_tool(["ar", "rcs", str(tmp / "libbtapp.a"), *objs], tmp)
        run_tool(["verilator", "--cc", str(tmp / "bt_twin.v"), "--top-module", "bt_axi_blob", "--prefix", "Vbt_twin",
              "-O3", "--x-assign", "fast", "--x-initial", "fast", "--noassert", "-Wno-fatal", "-Wno-lint",
              "-Wno-style", "--build", "-j", "2", "--exe", str(HARNESS),
              "-CFLAGS", " ".join(["-march=native", *[f"-I{i}" for i in INCLUDES]]),
              "-LDFLAGS", f"{tmp / 'libbtapp.a'} -lm", "-MAKEFLAGS", "OPT_FAST=-O2 OPT_GLOBAL=-O2",
              "-o", "bt_twin", "--Mdir", str(tmp / "obj")], tmp, timeout=3600)
        shutil.copy(tmp / "obj" / "bt_twin", tmp / "bt_twin")

    key = repr((size, cpu_model())).encode()
    return cached_build("twin", key, files, "bt_twin", compile_twin)


@dataclass(frozen=True)
class CameraTiming:
    """The twin's camera (bt_twin.cpp). sensor "mt9v034" or "mt9p031": the register-level sensor model
    on the firmware's camera I2C bus (docs/camera.md), whose registers set the readout window and the
    timing; the other fields are then unused. None: a camera whose window cannot be set (every frame is
    the whole sensor and the IP's ROI filter selects), with blanking in clocks of the 100 MHz core clock
    and the pixel rate in pixels a clock (3: the core's full rate)."""
    hblank: int = 8
    vblank: int = 200
    rate: float = 3.0
    sensor: str | None = None

    def frame_clocks(self, width: int, height: int) -> int:
        """The clocks a window of width x height takes, blanking included (as the model streams it)."""
        beats = -(-width // 3)
        return 1 + height * (math.ceil(beats * 3 / self.rate) + self.hblank) + self.vblank


@dataclass(frozen=True)
class Exposure:
    """A frame's readout window (inclusive sensor pixels), the clock its readout started, and (with
    the sensor camera) the exposure the sensor integrated it with, from its latched shutter."""
    x0: int
    y0: int
    x1: int
    y1: int
    clock: int
    exposure_ns: int = 0

    @property
    def window(self) -> tuple[int, int, int, int]:
        return self.x0, self.y0, self.x1, self.y1

    @property
    def shape(self) -> tuple[int, int]:
        return self.y1 - self.y0 + 1, self.x1 - self.x0 + 1


@dataclass
class Twin:
    """A running twin process; feed frames and console lines, collect what the application sends.
    With serve=PATH it runs no application and is the device of libblobuio's simulation backend
    (blobtrackd --sim PATH, blobtrack.board.uio.Uio.sim(PATH))."""

    size: TwinSize = TwinSize()
    camera: CameraTiming = CameraTiming()
    can: list[tuple[int, bytes]] = field(default_factory=list)
    console: list[str] = field(default_factory=list)
    clocks: int = 0
    bus_errors: int = 0
    serve: Path | None = None   # run no application: be the UIO device of a client on this Unix socket
    exact: bool = False         # simulate every clock (default: idle stretches at once, bt_twin.cpp step())
    skipped: int = 0            # clocks advanced at once so far

    def __post_init__(self) -> None:
        build_dir().mkdir(parents=True, exist_ok=True)
        self._dir = tempfile.TemporaryDirectory(dir=build_dir())
        args = [str(build(self.size))] + (["--serve", str(self.serve)] if self.serve else []) + \
            (["--sensor", self.camera.sensor] if self.camera.sensor else []) + (["--exact"] if self.exact else [])
        self._proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
        self._window: list[str] = []
        self._collect()
        c = self.camera
        if not c.sensor:
            self._cmd(f"camera {self.size.width} {self.size.height} {c.hblank} {c.vblank} {c.rate!r}")

    def _collect(self) -> list[str]:
        out = []
        for line in self._proc.stdout:
            line = line.rstrip("\n")
            if line.startswith("D "):
                parts = line.split()
                self.clocks = int(parts[1])
                if len(parts) > 3:
                    self.bus_errors, self.skipped = int(parts[2]), int(parts[3])
                return out
            if m := re.fullmatch(r"C ([0-9A-F]{3}) ([0-8]) ([0-9A-F]*)", line):
                self.can.append((int(m.group(1), 16), bytes.fromhex(m.group(3))))
            elif line.startswith("W "):
                self._window = line.split()[1:]
            elif line.startswith("U "):
                self.console.append(line[2:])
                out.append(line[2:])
        last = next((ln for ln in reversed(out) if ln.startswith("twin: ")), "")
        raise SimulationError(f"the twin stopped (exit {self._proc.wait()}) {last}".strip())

    def _cmd(self, line: str) -> list[str]:
        self._proc.stdin.write(line + "\n")
        self._proc.stdin.flush()
        return self._collect()

    def expose(self) -> Exposure:
        """The next frame's window (a sensor's: what it latched at the last frame's end)."""
        self._cmd("expose")
        return Exposure(*(int(v) for v in self._window))

    def frame(self, image: np.ndarray) -> None:
        """Stream the latched window's pixels (see expose) and the camera's blanking."""
        path = Path(self._dir.name) / "frame.pgm"
        write_pgm(path, np.ascontiguousarray(image, dtype=np.uint8))
        errors = [ln for ln in self._cmd(f"frame {path}") if ln.startswith("twin: ")]
        if errors:
            raise SimulationError(errors[0])

    def capture(self, image: np.ndarray) -> Exposure:
        """A whole-sensor image: the latched window's part of it streamed."""
        e = self.expose()
        self.frame(image[e.y0:e.y1 + 1, e.x0:e.x1 + 1])
        return e

    def uart(self, line: str) -> list[str]:
        """A console line; its reply (up to OK or ERR)."""
        return self._cmd(f"uart {line}")

    def can_send(self, ident: int, data: bytes) -> None:
        self._cmd(f"can {ident:03X} {data.hex().upper()}")

    def run(self, clocks: int) -> None:
        self._cmd(f"run {clocks}")

    def close(self) -> None:
        if self._proc.poll() is None:
            self._proc.stdin.write("quit\n")
            self._proc.stdin.flush()
            self._proc.wait(timeout=30)
        self._dir.cleanup()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
