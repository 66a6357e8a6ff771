# SPDX-License-Identifier: MIT
"""`make demo`: the whole system without a board. Microrobots with two LEDs each move on a plate; a
752 x 480 camera streams each frame into the Verilator model of the synthesized IP (AXI4-Lite
wrapper included); the firmware's application, the same C sources as on the Cortex-A9, serves the
IP's interrupts over the bus, tracks the robots in fast-tracking windows and sends their poses as
CAN frames, decoded here with the DBC and compared with the scene's ground truth."""
from __future__ import annotations

import itertools
import math
import statistics
import time

import cantools
import click
from tqdm import tqdm

from .robots import default_robots, render
from .rtl.ghdl import ROOT
from .twin import Twin, TwinSize

PITCH_UM = 6.0    # the application's default pixel pitch (the thesis' 752 x 480 camera)
CLOCK_HZ = 100e6  # FCLK0


def run_twin_demo(frames: int = 60, robots: int = 3, seed: int = 0, width: int = 752, height: int = 480) -> int:
    dbc = cantools.database.load_file(str(ROOT / "ps_baremetal/lib/proto/blobtrack.dbc"))
    scene = default_robots(width, height, robots)
    click.echo("building the Verilator model of the synthesized IP with the firmware application "
               "(cached after the first run) ...")
    t0 = time.perf_counter()
    with Twin(TwinSize(width, height)) as twin:
        build_s = time.perf_counter() - t0
        for k in tqdm(range(frames), desc="frames", unit="frame", leave=False):
            twin.frame(render(scene, k, width, height, seed=seed + k))
        clocks, can = twin.clocks, list(twin.can)
    sim_s = time.perf_counter() - t0 - build_s
    status = [dbc.decode_message(i, d) for i, d in can if i == 0x120]
    poses = [(i - 0x100, dbc.decode_message(i, d)) for i, d in can if 0x100 <= i < 0x110]
    # which frame each pose belongs to: poses follow their frame's status message
    frame_of, k = [], -1
    for i, _ in can:
        if i == 0x120:
            k += 1
        elif 0x100 <= i < 0x110:
            frame_of.append(k)
    ids: dict[int, int] = {}
    err_px, err_deg, per_robot = [], [], {}
    for (robot, p), f in zip(poses, frame_of):
        x, y = p["x"] / PITCH_UM, p["y"] / PITCH_UM
        dist = [math.hypot(x - r.pose(f)[0], y - r.pose(f)[1]) for r in scene]
        truth = ids.setdefault(robot, min(range(len(scene)), key=dist.__getitem__))
        err_px.append(dist[truth])
        true_deg = math.degrees(scene[truth].pose(f)[2])
        err_deg.append(abs((p["angle"] - true_deg + 90) % 180 - 90))  # two equal LEDs: modulo 180 degrees
        per_robot.setdefault(robot, []).append((f, p["counter"]))
    lost = sum(sum((b[1] - a[1]) % 32 - 1 for a, b in itertools.pairwise(v)) for v in per_robot.values())
    lost_flags = sum(p["lost"] for _, p in poses)
    clocks_per_frame = clocks / max(1, frames)
    f_roi = CLOCK_HZ / clocks_per_frame
    lat = [s["latency"] for s in status]
    rows = [
        ("frames", f"{len(status)} of {frames} ({width}x{height}, 3 pixels a clock)"),
        ("robots tracked", f"{len(per_robot)} of {robots}, identities stable: {len(set(ids.values())) == len(ids)}"),
        ("pose error", (f"mean {statistics.fmean(err_px):.3f} px ({statistics.fmean(err_px) * PITCH_UM:.2f} um), "
                       f"max {max(err_px):.3f} px ({max(err_px) * PITCH_UM:.2f} um)")),
        ("angle error", f"mean {statistics.fmean(err_deg):.2f} deg, max {max(err_deg):.2f} deg"),
        ("updates per robot", ", ".join(f"{r}: {len(v)}" for r, v in sorted(per_robot.items()))),
        ("lost updates", f"{lost} (counter gaps), {lost_flags} flagged lost"),
        ("clocks per frame", (f"{clocks_per_frame:.0f} (f_ROI {f_roi:.0f} Hz at 100 MHz; per robot "
                             f"f_ROI / c_r = {f_roi / max(1, len(per_robot)):.0f} Hz, eq. 5.4)")),
        ("frame-done latency", f"{min(lat)}..{max(lat)} clocks ({min(lat) / 100:.2f}..{max(lat) / 100:.2f} us)"),
        ("simulation", f"{clocks} clocks in {sim_s:.1f} s ({clocks / sim_s / 1e6:.2f} M clocks/s)"),
    ]
    click.echo("camera -> netlist (bt_axi_blob) -> firmware application -> CAN -> DBC, against ground truth")
    for name, value in rows:
        click.echo(f"  {name:<20} {value}")
    ok = len(status) == frames and len(per_robot) == robots and max(err_px) < 0.5 and lost == 0
    if not ok:
        click.echo("demo: the tracker did not follow every robot exactly", err=True)
    return 0 if ok else 1
