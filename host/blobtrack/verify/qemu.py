# SPDX-License-Identifier: MIT
"""The bare-metal firmware in QEMU: record a scene for its replay source, run it with UART1 on a TCP
socket, and compute what it must answer with the same C library built for the host; the ISR's
instruction counts for `make bench` (docs/firmware.md)."""
from __future__ import annotations

import math
import shutil
import socket
import struct
import subprocess
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from blobtrack.board import clib
from blobtrack.flows.firmware import build
from blobtrack.model import RAW_FEATURES, Config, run_frame
from blobtrack.workspace import SimulationError

REPLAY_ADDR = 0x0800_0000
REPLAY_MAGIC = 0x594C5052  # 'RPLY'


def region_words(region: dict, frame: int, cycle: int = 0) -> list[int]:
    words = []
    for name in RAW_FEATURES:
        v = int(region[name]) & (2**64 - 1)
        words += [v & 0xFFFF_FFFF, v >> 32]
    return [*words, cycle & 0xFFFF_FFFF, frame]


def record_words(frame: int, width: int, height: int, regions: int, suppressed: int) -> list[int]:
    """A frame record (layout: the register map's record_* constants) with plausible time stamps."""
    from blobtrack import regs

    w = [0] * (regs.RECORD_CYCLE_DONE_WORD + 1)
    last = (width + 2) // 3 * height
    w[regs.RECORD_FRAME_WORD] = frame
    w[regs.RECORD_SIZE_WORD] = width | height << 16
    w[regs.RECORD_REGIONS_WORD] = regions
    w[regs.RECORD_SUPPRESSED_WORD] = suppressed
    w[regs.RECORD_CYCLE_START_WORD] = 0
    w[regs.RECORD_CYCLE_LAST_WORD] = last
    w[regs.RECORD_CYCLE_DONE_WORD] = last + 200
    return w


def write_replay(path: Path, images: list[np.ndarray], cfg: Config, period_us: int = 0) -> list[list[dict]]:
    """The replay image of docs/firmware.md from the golden model's regions; returns them per frame.
    period_us: one frame every so many microseconds (0: the firmware's default, 4 ms)."""
    h, w = images[0].shape
    out = [REPLAY_MAGIC, 1, w, h, len(images), period_us]
    per_frame = []
    for k, img in enumerate(images):
        res = run_frame(img, cfg)
        items = [[1, *region_words(r, k)] for r in res.regions]
        items.append([2, *record_words(k, w, h, len(res.regions), res.dropped)])
        out.append(len(items))
        for it in items:
            out += it
        per_frame.append(res.regions)
    path.write_bytes(struct.pack(f"<{len(out)}I", *out))
    return per_frame


def expected_poses(regions_per_frame: list[list[dict]], width: int, height: int, *,
                   settings: dict | None = None, windows: list | None = None,
                   sensor_origins: list[tuple[int, int]] | None = None) -> list[dict]:
    """What the application must send: the same C library (built for the host) on the same regions
    with the application's defaults (bt_config_defaults, the image size of the replay) changed by
    `settings` (robots, pixel_pitch, distortion_k, distortion_c, led_spacing). Without
    sensor_origins every frame is the whole image (the IP's ROI filter selects the tracker's window).
    sensor_origins: the frames come from an image sensor's readout windows, frame f's regions are in
    the coordinates of its window, whose origin on the sensor is sensor_origins[f] (the sensor aligns
    it); the sensor latches a window at a frame's end, so frame f was read with the window the
    tracker asked for after frame f - 2 (bt_app.c sensor_window_of; frames 0 and 1: the start's), and
    frame 0, integrated with the sensor's reset shutter, is not tracked (bt_app.c).
    The windows the tracker asked for (where they lie on the sensor: moved by the lens, unaligned) are
    appended to `windows` when given, one a frame: the one that frame was read with."""
    ffi, lib = clib.ffi_lib()
    cfg = ffi.new("bt_config *")
    lib.bt_config_defaults(cfg)
    st = settings or {}
    robots = st.get("robots", cfg.robots)
    smin, smax = st.get("led_spacing", (cfg.led_spacing_min, cfg.led_spacing_max))
    pitch, k = st.get("pixel_pitch", cfg.pixel_pitch_um), st.get("distortion_k", cfg.dist_k)
    cx, cy = st.get("distortion_c", (width / 2, height / 2))
    tc = ffi.new("bt_track_config *", {"robots": robots, "spacing_min": smin, "spacing_max": smax,
                                       "lost_limit": cfg.lost_limit, "roi_half": cfg.roi_half, "width": width,
                                       "height": height, "size_ratio": 0})
    t = ffi.new("bt_tracker *")
    assert lib.bt_track_init(t, tc) == 0
    win, out = ffi.new("bt_window *"), ffi.new("bt_track_out *")
    optics = ffi.new("bt_optics *", {"cx": cx, "cy": cy, "k": k, "pitch_um": pitch})
    xu, yu = ffi.new("double *"), ffi.new("double *")
    poses, sent = [], [0] * 16
    keys = ("x0", "y0", "x1", "y1", "target", "epoch")
    asked: list[dict] = []  # the tracker's windows in the order asked: [0] at the start, [j] after frame j - 1
    for f, regions in enumerate(regions_per_frame):
        lib.bt_track_window(t, win)
        asked.append({k: getattr(win, k) for k in keys})
        if sensor_origins is not None:
            win = ffi.new("bt_window *", asked[max(0, f - 1)])
        sx0, sy0 = _sensor_origin(lib, optics, win, width, height)
        if windows is not None:  # where the window lies on the sensor (the lens moves it)
            windows.append((sx0, sy0, sx0 + win.x1 - win.x0, sy0 + win.y1 - win.y0))
        ox, oy = sensor_origins[f] if sensor_origins is not None else (0, 0)
        pts = []
        for r in regions[:64]:
            d = clib.derive(r)
            x, y = (d["wcog_x"], d["wcog_y"]) if d["has_wcog"] else (d["cog_x"], d["cog_y"])
            lib.bt_optics_undistort(optics, x + ox, y + oy, xu, yu)
            pts.append({"x": xu[0], "y": yu[0], "size": r["count"]})
        if sensor_origins is not None and f == 0:
            continue  # the reset's exposure: not tracked
        arr = ffi.new("bt_track_point[]", pts or 1)
        full = ffi.new("bt_window *", {"x0": win.x0, "y0": win.y0, "x1": win.x1, "y1": win.y1, "target": win.target,
                                        "epoch": win.epoch})
        lib.bt_track_frame(t, full, arr, len(pts), out)
        for i in range(out.n_poses):
            p = out.pose[i]
            deg = np.degrees(p.phi) % 360.0
            poses.append({"frame": f, "robot": p.robot, "x_um": p.x * pitch, "y_um": p.y * pitch, "angle": deg,
                          "counter": sent[p.robot] % 32, "lost": int(bool(p.status & 1)),
                          "initialising": int(bool(p.status & 2))})
            sent[p.robot] += 1
    return poses


def _sensor_origin(lib, optics, win, width: int, height: int) -> tuple[int, int]:
    """The application's rule (bt_app.c write_window): a fast-tracking window's centre moved by the
    lens (bt_optics_distort), its size kept, inside the image."""
    if win.target < 0 or optics.k == 0:
        return win.x0, win.y0
    ffi = clib.ffi_lib()[0]
    xd, yd = ffi.new("double *"), ffi.new("double *")
    lib.bt_optics_distort(optics, (win.x0 + win.x1) / 2, (win.y0 + win.y1) / 2, xd, yd)

    def start(c: float, length: int, size: int) -> int:
        return int(min(max(0.0, math.floor(c - (length - 1) / 2 + 0.5)), size - length))
    return start(xd[0], win.x1 - win.x0 + 1, width), start(yd[0], win.y1 - win.y0 + 1, height)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def boot(elf: Path | None, replay: Path | None = None, icount: bool = True, extra: list[str] | None = None,
         connect: bool = True, monitor: Path | None = None):
    """QEMU's xilinx-zynq-a9 running the ELF (or, with elf None, what `extra` loads), UART1 on a TCP
    server socket; yields a pyserial port (`socket://`), exactly as a terminal talks to the board.
    connect=False yields the port's URL instead, for a tool to connect (QEMU starts the guest when
    the first client connects and takes a new client after one closes). monitor: a Unix socket for
    QEMU's monitor (read registers with `monitor_word`)."""
    import serial

    if shutil.which("qemu-system-arm") is None:
        raise SimulationError("qemu-system-arm is not installed (run `make setup`)")
    port = free_port()
    mon = f"unix:{monitor},server=on,wait=off" if monitor else "none"
    cmd = ["qemu-system-arm", "-M", "xilinx-zynq-a9", "-m", "1G", "-display", "none", "-monitor", mon,
           "-serial", "null", "-serial", f"tcp:127.0.0.1:{port},server=on,wait=on"]
    if elf is not None:
        cmd += ["-kernel", str(elf)]
    if icount:
        cmd += ["-icount", "shift=0,sleep=off"]
    if replay is not None:
        cmd += ["-device", f"loader,file={replay},addr=0x{REPLAY_ADDR:08X},force-raw=on"]
    proc = subprocess.Popen([*cmd, *(extra or [])], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        if not connect:
            for _ in range(200):  # listening?
                with socket.socket() as probe:
                    if probe.connect_ex(("127.0.0.1", port)) == 0:
                        break
                if proc.poll() is not None:
                    raise SimulationError("qemu exited: " + proc.stdout.read().decode(errors="replace"))
                time.sleep(0.05)
            yield f"socket://127.0.0.1:{port}"
            return
        ser = None
        for _ in range(200):
            try:
                ser = serial.serial_for_url(f"socket://127.0.0.1:{port}", timeout=0.2)
                break
            except serial.SerialException:
                if proc.poll() is not None:
                    raise SimulationError("qemu exited: " + proc.stdout.read().decode(errors="replace")) from None
                time.sleep(0.05)
        if ser is None:
            raise SimulationError("qemu's serial port did not open")
        yield ser
        ser.close()
    finally:
        proc.kill()
        proc.wait(timeout=10)


def monitor_word(monitor: Path, addr: int, timeout: float = 5.0) -> int:
    """One 32-bit word of the guest's physical address space (device registers included), read through
    QEMU's monitor (`xp /1wx`): what QEMU's device models hold, not what the firmware believes."""
    import re

    with socket.socket(socket.AF_UNIX) as s:
        s.settimeout(timeout)
        s.connect(str(monitor))
        s.sendall(f"xp /1wx 0x{addr:08x}\n".encode())
        buf, t0 = b"", time.monotonic()
        while time.monotonic() - t0 < timeout:
            buf += s.recv(4096)
            m = re.search(rb"%08x: (0x[0-9a-f]+)" % addr, buf)
            if m:
                return int(m.group(1), 16)
    raise SimulationError(f"no answer from QEMU's monitor for 0x{addr:08x}")


class Lines:
    """Lines from a serial port; bytes after the line that ended a wait are kept for the next one."""

    def __init__(self, ser) -> None:
        self.ser, self.buf = ser, b""

    def until(self, predicate, timeout: float = 20.0) -> list[str]:
        """Lines until predicate(line) holds for one (that line included)."""
        lines, t0 = [], time.monotonic()
        while time.monotonic() - t0 < timeout:
            while b"\n" in self.buf:
                line, self.buf = self.buf.split(b"\n", 1)
                text = line.decode("ascii", errors="replace").rstrip("\r")  # U-Boot ends lines with CRLF
                lines.append(text)
                if predicate(text):
                    return lines
            self.buf += self.ser.read(4096)
        raise SimulationError(f"timeout after {timeout} s; last lines: {lines[-5:]}")

    def command(self, line: bytes, timeout: float = 20.0) -> list[str]:
        """Send a console line; its reply up to and including OK or ERR."""
        self.ser.write(line + b"\n")
        return self.until(lambda s: s == "OK" or s.startswith("ERR "), timeout)


def scene_images(robots: int, frames: int, width: int | None = None, height: int = 192) -> list[np.ndarray]:
    from blobtrack.twin.scene import default_robots, render

    width = width or max(320, 80 * robots)
    rs = default_robots(width, height, robots)
    return [render(rs, t, width, height, seed=t) for t in range(frames)]


def isr_timing(robots: int, frames: int = 30, elf: Path | None = None) -> list[dict]:
    """Run a recorded scene in QEMU with -icount shift=0 (one instruction = 1 ns of guest time) and
    return the interrupt handler's time per frame from the console's timing stream (T lines)."""
    import tempfile

    elf = elf or build()["qemu"]
    images = scene_images(robots, frames)
    with tempfile.TemporaryDirectory() as d:
        replay = Path(d) / "scene.rpl"
        write_replay(replay, images, Config(threshold=100))
        with boot(elf, replay) as ser:
            rx = Lines(ser)
            rx.until(lambda s: s == "blobtrack 0.2.0 ready")
            ser.write(b"stream timing on\n")
            lines = rx.until(lambda s: s.startswith(f"T {frames - 1} "), timeout=60)
    out = []
    for ln in lines:
        if ln.startswith("T "):
            frame, ns, regions, poses = map(int, ln.split()[1:])
            out.append({"frame": frame, "instructions": ns, "regions": regions, "poses": poses})
    return out


def isr_model(samples: list[dict]) -> dict:
    """Least squares: instructions per frame = base + per_region * regions + per_pose * poses."""
    a = np.array([[1.0, s["regions"], s["poses"]] for s in samples])
    y = np.array([s["instructions"] for s in samples], float)
    (base, per_region, per_pose), *_ = np.linalg.lstsq(a, y, rcond=None)
    return {"base": base, "per_region": per_region, "per_pose": per_pose,
            "worst": max(samples, key=lambda s: s["instructions"])}
