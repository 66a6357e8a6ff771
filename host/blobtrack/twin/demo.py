# SPDX-License-Identifier: MIT
"""`make demo`: the whole system without a board.

Microrobots with two LEDs each move on a glass plate (scene.py); a camera model with lens
distortion, exposure, shot and read noise renders the readout window the firmware set; the frame
streams into the Verilator model of the synthesized IP (AXI4-Lite wrapper, result FIFOs, interrupt
lines); the firmware's application, the same C sources as on the Cortex-A9, serves the interrupts
over the bus, corrects distortion, tracks the robots in fast-tracking windows and sends CAN frames.
They go onto a python-can bus (virtual in-process, or udp_multicast across processes), where this
host node decodes them with the DBC (and, with --closed-loop, a controller drives the robots with
eq. 5.10); commands from the bus reach the firmware. The summary compares what the bus carried
with the scene's ground truth."""
from __future__ import annotations

import collections
import itertools
import math
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from blobtrack.board.links import ID_COMMAND, ID_FRAME, ID_REPLY, counter_gaps, decode_pose, load_dbc, open_bus
from blobtrack.twin.closed_loop import DrivenRobot, PIController
from blobtrack.twin.scene import Camera, Circle, Lens, Line, RandomWalk, Robot, Scene, Square
from blobtrack.twin.system import CameraTiming, Twin, TwinSize

CLOCK_HZ = 100e6  # FCLK0: the IP's clock, the twin's time base
SENSORS = {"752x480": (752, 480, 6.0), "2592x1944": (2592, 1944, 2.2)}  # the thesis' two cameras, pitch um
SENSOR_CHIP = {"752x480": "mt9v034", "2592x1944": "mt9p031"}  # their image sensors (docs/camera.md)
# the fast-tracking window's half size: the firmware's default at 752x480; the thesis' 360x360 ROI on
# the 5-Mpixel camera, whose 17 ms full frame lets a robot move far before its first fast update
ROI_HALF = {"752x480": 48, "2592x1944": 180}
# robot speeds (speed 1), made for each sensor's frame times (docs/twin.md): on the MT9V034 a 98 x 98
# window takes 2.6 ms and each of three robots is updated every 7.9 ms, so the square's 10 px edge takes
# 120 ms (0.5 mm/s) and the crossing robots pass at 300 px/s; on the 5-Mpixel camera a robot moves less
# than half the distance to its neighbour during the MT9P031's 70 ms full frame
SPEED = {"752x480": 0.1, "2592x1944": 0.06}


def default_k(sensor: str) -> float:
    """1e-7 px^-2 at 752x480 (the corners move by 2 %), the same relative distortion on any sensor."""
    w, h, _ = SENSORS[sensor]
    return 1e-7 * (math.hypot(376, 240) / math.hypot(w / 2, h / 2)) ** 2


@dataclass
class DemoConfig:
    frames: int = 600
    robots: int = 3
    scene: str = "mixed"
    seed: int = 0
    sensor: str = "752x480"
    k: float = 1e-7                 # barrel distortion, 1/px^2 (eq. 5.6); the firmware is told the same
    exposure_us: float = 50.0       # the firmware's `exposure` (the sensor rounds it to rows)
    read_noise: float = 2.0
    gain_e: float = 4.0             # electrons per DN (shot noise); 0: none
    centre: tuple[float, float] | None = None  # centre of distortion (default: the sensor's centre)
    camera: CameraTiming | None = None  # default: the sensor's register-level model (SENSOR_CHIP)
    can: str = "virtual"
    channel: str | None = None
    closed_loop: bool = False
    speed: float = 1.0              # scales every robot's speed
    commands: list[tuple[int, str]] = field(default_factory=list)  # (frame, console line) before that frame
    can_commands: list[tuple[int, int, bytes]] = field(default_factory=list)  # (frame, id, data) from another node
    keep_images: bool = False       # keep every streamed window (tests compare engines on them)
    socketcand: int | None = None   # serve the bus to socketcand clients on 127.0.0.1:PORT (0: any port)
    exact: bool = False             # the twin simulates every clock (default: idle stretches at once)


    def __post_init__(self) -> None:
        if self.camera is None:
            self.camera = CameraTiming(sensor=SENSOR_CHIP[self.sensor])


def make_scene(cfg: DemoConfig) -> tuple[Scene, list[PIController]]:
    w, h, _ = SENSORS[cfg.sensor]
    rng = np.random.default_rng(cfg.seed)
    robots, ctrl = [], []
    sx, sy = w / 900, h / 500  # positions scale with the sensor, speeds in pixels a second do not
    n, v = cfg.robots, cfg.speed / sx * (752 / 900) * SPEED[cfg.sensor]

    def place(i: int) -> tuple[float, float]:
        return w * (i % 4 + 1) / 5 + rng.uniform(-20, 20) * sx, h * (0.3 if i % 8 < 4 else 0.7) + rng.uniform(-20, 20) * sy

    for i in range(n):
        x, y = place(i)
        kind = cfg.scene if cfg.scene != "mixed" else ("square", "crossing", "crossing", "circles", "random", "lines")[i % 6]
        if cfg.closed_loop:
            kind = "square"
        if kind == "square":
            path = Square(x - 5, y - 5, edge=10 * sx, edge_s=0.012 / v, stop_s=0.003 / v)
            if cfg.closed_loop:
                robot = DrivenRobot(path.x0, path.y0, 0.0)
                ctrl.append(PIController(path))
                robots.append(Robot(robot))
                continue
        elif kind == "circles":
            path = Circle(x, y, 40 * sx, 25.0 * v * (1 + 0.2 * i) * (-1) ** i, phase=i)
        elif kind == "lines":
            path = Line(x - 60 * sx, y - 30 * sy, x + 60 * sx, y + 30 * sy, 0.06 / v, phase=0.3 * i)
        elif kind == "random":
            path = RandomWalk(x, y, 50 * sx, 1500 * v, seed=cfg.seed * 101 + i)
        else:  # crossing: pairs on parallel lines 34 px apart, passing each other in the middle
            j = i - 1 if cfg.scene == "mixed" else i
            pair, side = j // 2, (-1) ** j
            cx, cy = w / 2, h * (0.5 + 0.25 * ((pair % 3) - 1))
            path = Line(cx - 120 * sx, cy + 17 * side, cx + 120 * sx, cy + 17 * side, 0.08 / v, phase=0.15 if side > 0 else 0.75)
        robots.append(Robot(path))
    # an LED's peak: 230 DN at the nominal exposure; the sensor integrates whole rows (50 us: 2 rows of
    # 25.9 us in a 98-wide MT9V034 window, 51.8 us; 2 of 30.5 us in its full frame, 61 us, where the
    # spots' tops clip at 255): brightness follows the exposure the frame integrated
    cam = Camera(w, h, exposure_us=cfg.exposure_us, led_flux=230.0 / cfg.exposure_us, read_noise=cfg.read_noise,
                 gain_e=cfg.gain_e)
    cx, cy = cfg.centre or (w / 2, h / 2)
    return Scene(robots, cam, Lens(cfg.k, cx, cy)), ctrl


@dataclass
class FrameMeta:
    window: tuple[int, int, int, int]
    clock: int          # readout start
    t: float            # the instant it shows (mid-exposure), seconds
    exposure_s: float = 0.0  # the exposure it was integrated with (the sensor's latched shutter)


@dataclass
class Received:
    pose: object        # link.Pose
    frame: int
    clock: int          # when the host node received it (simulated)


@dataclass
class DemoResult:
    cfg: DemoConfig
    scene: Scene
    frames: list[FrameMeta]
    status: list[dict]
    poses: list[Received]
    truth: dict[int, int]           # CAN robot index -> scene robot
    clocks: int
    wall_s: float
    build_s: float
    bus_errors: int
    closed_loop: list[tuple[float, int, float]] = field(default_factory=list)  # (t, robot, trajectory error px)
    images: list = field(default_factory=list)
    replies: list[tuple[int, dict]] = field(default_factory=list)  # (frame, REPLY) the command node received
    console: list[str] = field(default_factory=list)  # the firmware's console output
    skipped: int = 0                # of `clocks`, those the twin advanced at once (idle stretches)


class HostNode:
    """What a user's tool on the bus sees: DBC-decoded frames; poses tied to their frame's status."""

    def __init__(self) -> None:
        self.db = load_dbc()
        self.status: list[dict] = []
        self.poses: list[Received] = []
        self.frame = -1
        self.answer = False
        self.answers: list[dict] = []

    def handle(self, ident: int, data: bytes, clock: int) -> Received | None:
        if ident == ID_REPLY and self.db.decode_message(ID_REPLY, data)["reply_cmd"] == 8:
            self.answer = True  # a status request's answer follows: not a frame's status
            return None
        if ident == ID_FRAME and self.answer:
            self.answer = False
            self.answers.append(self.db.decode_message(ID_FRAME, data))
            return None
        if ident == ID_FRAME:
            s = self.db.decode_message(ID_FRAME, data)
            # frame numbers are modulo 65536 on CAN: unwrap against the last one
            self.frame = s["frame"] if self.frame < 0 else self.frame + ((s["frame"] - self.frame) % 65536)
            self.status.append({**s, "frame": self.frame, "clock": clock})
            return None
        pose = decode_pose(self.db, ident, data, clock / CLOCK_HZ)
        if pose is None:  # replies and tracker status: not this node's business
            return None
        r = Received(pose, self.frame, clock)
        self.poses.append(r)
        return r


def _configure(twin: Twin, cfg: DemoConfig, scene: Scene, pitch: float) -> None:
    spacing = [r.spacing for r in scene.robots]
    lines = [f"set robots {cfg.robots}", f"set pixel_pitch {pitch}", f"set roi_half {ROI_HALF[cfg.sensor]}",
             f"set distortion_c {scene.lens.cx} {scene.lens.cy}", f"set distortion_k {cfg.k!r}",
             f"set led_spacing {min(spacing) * 0.7:.1f} {max(spacing) * 1.3:.1f}"]
    if cfg.camera.sensor:  # the sensor's shutter: what the scene's LEDs are integrated over
        lines.append(f"set exposure {max(1, round(cfg.exposure_us))}")
    for line in lines:
        reply = twin.uart(line)
        if not reply or reply[-1] != "OK":
            raise RuntimeError(f"the firmware refused {line!r}: {reply}")


def run(cfg: DemoConfig, progress=None) -> DemoResult:
    """Run the twin: scene -> camera -> netlist -> firmware -> CAN bus -> host node."""
    import can

    w, h, pitch = SENSORS[cfg.sensor]
    scene, ctrl = make_scene(cfg)
    t0 = time.perf_counter()
    tracker_bus = open_bus(cfg.can, cfg.channel)   # the tracker's CAN controller
    host_bus = open_bus(cfg.can, cfg.channel)      # a host node: this summary, the closed-loop controller
    host = HostNode()
    frames: list[FrameMeta] = []
    loop_err: list[tuple[float, int, float]] = []
    commands = sorted(cfg.commands)
    can_commands = sorted(cfg.can_commands, key=lambda c: c[0])
    images: list = []
    replies: list[tuple[int, dict]] = []
    cmd_bus = open_bus(cfg.can, cfg.channel) if can_commands else None  # a third node: a host sending commands
    server = None
    if cfg.socketcand is not None:
        from blobtrack.board.socketcand import SocketcandServer

        server = SocketcandServer(cfg.can, cfg.channel, port=cfg.socketcand)
        print(f"socketcand server on 127.0.0.1:{server.port} (python-can: interface socketcand, "
              f"host 127.0.0.1, port {server.port}, channel can0)", flush=True)
    sent = pending = 0
    own: collections.Counter = collections.Counter()
    echo = own if cfg.can != "virtual" else None  # only udp_multicast echoes a node's frames
    try:
        with Twin(TwinSize(w, h), cfg.camera, exact=cfg.exact) as twin:
            build_s = time.perf_counter() - t0
            _configure(twin, cfg, scene, pitch)
            twin.can.clear()
            # a sensor streams on: each frame's record is handled during the next frame (or, for the last
            # one, in its vertical blanking, run below as one more step)
            for k in range(cfg.frames + (1 if cfg.camera.sensor else 0)):
                if k == cfg.frames:  # the sensor's last vertical blanking: the last record
                    twin.run(frames[-1].clock - frames[-2].clock if len(frames) > 1 else 1_000_000)
                    pending += _forward(twin, tracker_bus, sent, echo)
                    sent = len(twin.can)
                while k < cfg.frames and commands and commands[0][0] == k:
                    twin.uart(commands.pop(0)[1])
                while k < cfg.frames and can_commands and can_commands[0][0] == k:
                    _, ident, data = can_commands.pop(0)
                    cmd_bus.send(can.Message(arbitration_id=ident, data=data, is_extended_id=False))
                    time.sleep(0 if cfg.can == "virtual" else 0.05)
                    _deliver(twin, tracker_bus, own)
                    pending += _forward(twin, tracker_bus, sent, echo)
                    sent = len(twin.can)
                if k < cfg.frames:
                    e = twin.expose()
                    exposure_s = e.exposure_ns * 1e-9 or cfg.exposure_us * 1e-6  # the sensor's own, if any
                    t = scene.exposure_time(e.clock / CLOCK_HZ, exposure_s)
                    frames.append(FrameMeta(e.window, e.clock, t, exposure_s))
                    img = scene.render(t, e.window, seed=cfg.seed * 1_000_003 + k, exposure_s=exposure_s)
                    if cfg.keep_images:
                        images.append(img)
                    twin.frame(img)
                    pending += _forward(twin, tracker_bus, sent, echo)
                    sent = len(twin.can)
                # the host node: every frame the tracker sent (udp_multicast delivers a little later)
                deadline = time.monotonic() + 5.0
                while pending and time.monotonic() < deadline:
                    m = host_bus.recv(timeout=0.0 if cfg.can == "virtual" else 0.05)
                    if m is None:
                        continue
                    if m.is_extended_id or m.arbitration_id == ID_COMMAND:
                        continue  # another host's command: for the tracker, not for this node
                    pending -= 1
                    r = host.handle(m.arbitration_id, bytes(m.data), twin.clocks)
                    if r is not None and ctrl and not r.pose.lost and r.pose.robot < len(ctrl):
                        _control(ctrl, scene, r, frames, pitch, twin.clocks / CLOCK_HZ, loop_err)
                # frames from other nodes (commands from another process) to the tracker; replies at once
                if _deliver(twin, tracker_bus, own):
                    pending += _forward(twin, tracker_bus, sent, echo)
                    sent = len(twin.can)
                while cmd_bus is not None and (m := cmd_bus.recv(timeout=0.0)) is not None:
                    if m.arbitration_id == ID_REPLY:
                        replies.append((k, host.db.decode_message(ID_REPLY, bytes(m.data))))
                if progress and k < cfg.frames:
                    progress(1)
            clocks, bus_errors, console, skipped = twin.clocks, twin.bus_errors, list(twin.console), twin.skipped
    finally:
        tracker_bus.shutdown()
        host_bus.shutdown()
        if cmd_bus is not None:
            cmd_bus.shutdown()
        if server is not None:
            server.close()
    wall = time.perf_counter() - t0 - build_s
    truth = _identities(host.poses, frames, scene, pitch)
    return DemoResult(cfg, scene, frames, host.status, host.poses, truth, clocks, wall, build_s, bus_errors,
                      loop_err, images, replies, console, skipped)


def _deliver(twin: Twin, bus, own: collections.Counter) -> int:
    """Frames other nodes sent to the tracker (its own udp_multicast echoes dropped); how many."""
    n = 0
    while (m := bus.recv(timeout=0.0)) is not None:
        key = (m.arbitration_id, bytes(m.data))
        if own[key]:
            own[key] -= 1
            continue
        if not m.is_extended_id and not m.is_error_frame and m.dlc <= 8:
            twin.can_send(m.arbitration_id, bytes(m.data))
            n += 1
    return n


def _forward(twin: Twin, bus, sent: int, own: collections.Counter | None) -> int:
    """The tracker's new CAN frames onto the bus; how many. own counts them: udp_multicast delivers
    a node's frames back to it, a CAN controller never receives its own."""
    import can

    out = twin.can[sent:]
    for ident, data in out:
        bus.send(can.Message(arbitration_id=ident, data=data, is_extended_id=False))
        if own is not None:
            own[(ident, bytes(data))] += 1
    return len(out)


def _control(ctrl, scene, r: Received, frames, pitch, now, loop_err) -> None:
    """The closed-loop controller's step for one pose (robot index = controller, the square scene
    puts robot i's square where the tracker's initialisation numbers it: nearest)."""
    p = r.pose
    m = (p.x_um / pitch, p.y_um / pitch, math.radians(p.angle))
    i = min(range(len(scene.robots)), key=lambda j: math.dist(scene.robots[j].pose(now)[:2], m[:2]))
    s, dt = ctrl[i].update(m, frames[r.frame].t, now)
    scene.robots[i].path.command(now, s, dt)
    x, y, _ = scene.robots[i].pose(now)
    tx, ty, _ = ctrl[i].path.pose(now)
    loop_err.append((now, i, math.hypot(x - tx, y - ty)))


def _identities(poses: list[Received], frames: list[FrameMeta], scene: Scene, pitch: float) -> dict[int, int]:
    """Which scene robot each CAN robot index is: the nearest at its first pose."""
    ids: dict[int, int] = {}
    for r in poses:
        if r.pose.robot in ids or r.frame < 0:
            continue
        t = frames[r.frame].t
        x, y = r.pose.x_um / pitch, r.pose.y_um / pitch
        ids[r.pose.robot] = min(range(len(scene.robots)), key=lambda j: math.dist(scene.robots[j].pose(t)[:2], (x, y)))
    return ids


def evaluate(res: DemoResult) -> dict:
    """Errors, rates and losses from what the host node received, against the ground truth."""
    scene, pitch = res.scene, SENSORS[res.cfg.sensor][2]
    err, ang, dist_px, swaps = [], [], [], 0
    per_robot: dict[int, list[Received]] = {}
    for r in res.poses:
        per_robot.setdefault(r.pose.robot, []).append(r)
        if r.pose.lost or r.frame < 0:
            continue
        t = res.frames[r.frame].t
        x, y = r.pose.x_um / pitch, r.pose.y_um / pitch
        d = [math.dist(rb.pose(t)[:2], (x, y)) for rb in scene.robots]
        j = res.truth[r.pose.robot]
        swaps += min(range(len(d)), key=d.__getitem__) != j
        err.append(d[j])
        tx, ty, tphi = scene.robots[j].pose(t)
        dx, dy = scene.lens.distort(tx, ty)
        dist_px.append(math.hypot(dx - tx, dy - ty))
        ang.append(abs((r.pose.angle - math.degrees(tphi) + 90) % 180 - 90))  # two equal LEDs: modulo 180
    lost = sum(counter_gaps([r.pose.counter for r in v]) for v in per_robot.values())
    intervals = {k: [(b.clock - a.clock) / CLOCK_HZ for a, b in itertools.pairwise(v)
                     if not (a.pose.initialising or b.pose.initialising)]
                 for k, v in per_robot.items()}
    fast = [b.clock - a.clock for a, b in itertools.pairwise(res.frames)
            if a.window != (0, 0, scene.camera.width - 1, scene.camera.height - 1)]
    full = [b.clock - a.clock for a, b in itertools.pairwise(res.frames)
            if a.window == (0, 0, scene.camera.width - 1, scene.camera.height - 1)]
    lat = [s["latency"] for s in res.status]
    flagged = sum(1 for s in res.status if s["flags"])
    return {"err": err, "angle": ang, "distortion": dist_px, "swaps": swaps, "lost": lost,
            "lost_flagged": sum(r.pose.lost for r in res.poses), "intervals": intervals, "per_robot": per_robot,
            "fast_clocks": fast, "full_clocks": full, "latency": lat, "flagged": flagged, "pitch": pitch}


def summary(res: DemoResult, ev: dict, isr: dict | None) -> list[tuple[str, str]]:
    cfg, pitch = res.cfg, ev["pitch"]
    rows: list[tuple[str, str]] = []

    def row(name: str, *parts: str) -> None:
        rows.append((name, "".join(parts)))

    def px(v: float) -> str:
        return f"{v:.3f} px ({v * pitch:.2f} um)"

    row("frames", f"{len(res.status)} of {cfg.frames} on CAN ({cfg.sensor} sensor, {cfg.scene} scene, ",
        f"{cfg.can} bus), {ev['flagged']} flagged")
    if ev["err"]:
        row("pose error", f"mean {px(statistics.fmean(ev['err']))}, max {px(max(ev['err']))} ",
            f"(after distortion correction, k = {cfg.k:g})")
        row("without correction", f"the lens moves the robots by mean {px(statistics.fmean(ev['distortion']))}, ",
            f"max {px(max(ev['distortion']))} (eq. 5.6 at the true poses)")
        row("angle error", f"mean {statistics.fmean(ev['angle']):.2f} deg, max {max(ev['angle']):.2f} deg")
    ids_ok = len(set(res.truth.values())) == len(res.truth) and ev["swaps"] == 0
    row("robots", f"{len(ev['per_robot'])} of {cfg.robots} tracked; identities stable: {ids_ok} ",
        f"({ev['swaps']} poses nearer another robot)")
    row("lost updates", f"{ev['lost']} (counter gaps), {ev['lost_flagged']} flagged lost")
    if ev["fast_clocks"]:
        f_roi = CLOCK_HZ / statistics.fmean(ev["fast_clocks"])
        row("frame time", f"full frame {statistics.fmean(ev['full_clocks'] or [0]):.0f} clocks, readout window ",
            f"{statistics.fmean(ev['fast_clocks']):.0f} clocks: f_ROI {f_roi:.0f} Hz; ",
            f"eq. 5.4 f_ROI / c_r = {f_roi / max(1, len(ev['per_robot'])):.0f} Hz a robot")
    for k, iv in sorted(ev["intervals"].items()):
        if len(iv) > 1:
            row(f"robot {k} updates", f"{len(ev['per_robot'][k])}: {1 / statistics.fmean(iv):.0f} Hz, interval ",
                f"{statistics.fmean(iv) * 1e6:.1f} us, jitter (std) {statistics.pstdev(iv) * 1e6:.2f} us, ",
                f"min..max {min(iv) * 1e6:.1f}..{max(iv) * 1e6:.1f} us")
    lat = ev["latency"]
    if lat:
        row("frame-done latency", f"{min(lat)}..{max(lat)} clocks after the last pixel ",
            f"({min(lat) / 100:.2f}..{max(lat) / 100:.2f} us at 100 MHz)")
    if isr:
        row("ISR (QEMU)", f"{isr['base']:.0f} + {isr['per_region']:.0f} x regions + {isr['per_pose']:.0f} x ",
            f"poses ARM instructions a frame (make bench, {isr.get('machine', '?')})")
    else:
        row("ISR (QEMU)", "not measured on this machine yet: make bench")
    if res.closed_loop:
        e = [x for _, _, x in res.closed_loop]
        settled = [x for t, _, x in res.closed_loop if t > 0.01]
        row("closed loop", f"eq. 5.10 (K_P 1, K_I 0.05): trajectory error mean {px(statistics.fmean(e))}, ",
            f"max {px(max(e))}; after 10 ms max {px(max(settled or [0]))}")
    row("simulation", f"{res.clocks} clocks ({res.clocks / CLOCK_HZ * 1e3:.2f} ms simulated) in ",
        f"{res.wall_s:.1f} s ({res.clocks / max(res.wall_s, 1e-9) / 1e6:.2f} M clocks/s, ",
        f"{100 * res.skipped / max(res.clocks, 1):.0f} % of them idle and advanced at once); bus errors {res.bus_errors}")
    return rows


def ok(res: DemoResult, ev: dict) -> bool:
    return (len(res.status) == res.cfg.frames and len(ev["per_robot"]) == res.cfg.robots and ev["lost"] == 0
            and bool(ev["err"]) and max(ev["err"]) < 0.5 and ev["swaps"] == 0 and res.bus_errors == 0)


def load_isr() -> dict | None:
    import json

    from blobtrack.workspace import build_dir

    p = Path(build_dir()) / "bench" / "isr.json"
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError):
        return None


def run_twin_demo(cfg: DemoConfig, out_dir: Path, html: bool = False, plots: bool = True) -> int:
    """The CLI's demo: run, print the summary table, write the pictures (and the HTML page)."""
    import click
    from tqdm import tqdm

    from blobtrack.twin.pictures import html_report, pictures

    click.echo("building the Verilator model of the synthesized IP with the firmware application "
               "(cached after the first run) ...")
    with tqdm(total=cfg.frames, desc="frames", unit="frame", leave=False) as bar:
        res = run(cfg, progress=bar.update)
    ev = evaluate(res)
    rows = summary(res, ev, load_isr())
    click.echo("robots -> camera (readout window) -> netlist of bt_axi_blob over AXI4-Lite -> firmware application "
               f"-> CAN ({cfg.can}) -> DBC, against the ground truth")
    for name, value in rows:
        click.echo(f"  {name:<20} {value}")
    if plots and ev["err"]:
        files = pictures(res, ev, out_dir)
        if html:
            files.append(html_report(rows, files, out_dir, "blobtrack digital twin"))
        for f in files:
            click.echo(f"  wrote {f}")
    good = ok(res, ev)
    if not good:
        click.echo("demo: the tracker did not follow every robot exactly (see the table)", err=True)
    return 0 if good else 1
