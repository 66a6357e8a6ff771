# SPDX-License-Identifier: MIT
"""`blobtrack bench`: how fast the engines simulate, printed with the machine they ran on."""
from __future__ import annotations

import json
import os
import platform
import time

import click

from blobtrack.hostinfo import cpu_model
from blobtrack.images import random_objects, salt_pepper
from blobtrack.model import Config, run_frame
from blobtrack.workspace import build_dir


def machine() -> str:
    return f"{platform.node()}: {cpu_model()}, {os.cpu_count()} cores, Python {platform.python_version()}"


def lib_instructions(robots: int = 3, frames: int = 600) -> dict:
    """Instructions (callgrind) the portable C library spends per region, per pose and per frame."""
    import re
    import shutil
    import subprocess
    import tempfile
    from pathlib import Path

    from blobtrack.board import clib

    if shutil.which("valgrind") is None:
        raise click.ClickException("valgrind is not installed (run `make setup`)")
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        exe = d / "bench"
        subprocess.run(["gcc", "-std=c11", "-O2", "-g", f"-I{clib.LIB / 'include'}", *map(str, clib.SOURCES),
                        str(clib.LIB / "bench/bt_lib_bench.c"), "-lm", "-o", str(exe)], check=True)
        out = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={d / 'cg.out'}", str(exe),
                              str(robots), str(frames)], check=True, capture_output=True, text=True).stdout
        calls = dict(zip(("regions", "poses", "frames"), map(int, re.findall(r"\d+", out))))
        ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(d / "cg.out")], check=True,
                             capture_output=True, text=True).stdout
    ir = {}
    for line in ann.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*:(\w+)", line)
        if m:
            ir.setdefault(m.group(2), int(m.group(1).replace(",", "")))
    return {"calls": calls, "region": ir.get("bt_region_derive", 0) / calls["regions"],
            "undistort": ir.get("bt_optics_undistort", 0) / calls["regions"],
            "track_frame": ir.get("bt_track_frame", 0) / calls["frames"],
            "per_pose": ir.get("bt_track_frame", 0) / max(1, calls["poses"])}


def run_bench(frames: int = 3, ghdl: bool = True) -> None:
    from blobtrack.rtl import run_ghdl, run_verilator

    click.echo(f"machine: {machine()}")
    from blobtrack.verify.qemu import isr_model, isr_timing

    samples = []
    for robots in (1, 3, 8):
        s = isr_timing(robots)
        samples += s
        worst = max(x["instructions"] for x in s)
        click.echo(f"firmware in QEMU (-icount shift=0, ARM instructions in the IP interrupt handler), {robots} robots, "
                   f"{s[1]['regions']} regions a frame: median {sorted(x['instructions'] for x in s)[len(s) // 2]}, "
                   f"worst {worst} per frame")
    m = isr_model(samples)
    out = build_dir() / "bench"
    out.mkdir(parents=True, exist_ok=True)
    (out / "isr.json").write_text(json.dumps({"machine": machine(), **m}, indent=1))  # the demo's summary shows it
    click.echo(f"  fit over {len(samples)} frames: {m['base']:.0f} + {m['per_region']:.0f} x regions + "
               f"{m['per_pose']:.0f} x poses instructions per frame (goal: <= 2000 per region with its pose share)")
    for robots in (1, 3, 8):
        r = lib_instructions(robots)
        click.echo(f"C library on the host (gcc -O2, x86-64 instructions, callgrind), {robots} robots: "
                   f"{r['region']:.0f} per region (bt_region_derive) + {r['undistort']:.0f} (bt_optics_undistort); "
                   f"bt_track_frame {r['track_frame']:.0f} per frame = {r['per_pose']:.0f} per pose")
    scenes = [random_objects(s) for s in range(frames)] + [salt_pepper(s, 1023, 1024) for s in range(frames)]
    cfg = Config(threshold=100, weight="offset")
    imgs = [s.image for s in scenes]
    t = time.perf_counter()
    for im in imgs:
        run_frame(im, cfg)
    dt = time.perf_counter() - t
    click.echo(f"golden model: {len(imgs)} frames 1023x1024 in {dt:.2f} s ({len(imgs) / dt:.1f} frames/s)")
    run_verilator(imgs[:1], cfg)  # build outside the timing
    stats: dict = {}
    t = time.perf_counter()
    run_verilator(imgs, cfg, stats=stats)
    wall = time.perf_counter() - t
    rate = stats["clocks"] / stats["seconds"]
    click.echo(f"verilator netlist: {stats['clocks']} clocks, {len(imgs)} frames 1023x1024 in {stats['seconds']:.2f} s"
               f" simulated ({rate / 1e6:.2f} M clocks/s, {len(imgs) / stats['seconds']:.1f} frames/s; "
               f"{wall:.2f} s with I/O)")
    # the gate-level engine (what synth_xilinx maps) at the size the test suite uses: a 1023-wide gate
    # netlist takes far longer to compile than to simulate
    from blobtrack.rtl import CoreSize, run_gates

    small = [salt_pepper(s, 126, 128).image for s in range(8)]
    size = CoreSize(126, 128)
    t = time.perf_counter()
    run_gates(small[:1], cfg, size=size)  # synthesis and compile (cached after the first run)
    built = time.perf_counter() - t
    stats = {}
    run_gates(small, cfg, size=size, stats=stats)
    rate = stats["clocks"] / stats["seconds"]
    click.echo(f"gates (synth_xilinx netlist in Verilator, 126x128): {stats['clocks']} clocks, {len(small)} frames in "
               f"{stats['seconds']:.2f} s ({rate / 1e3:.1f} k clocks/s; {built:.0f} s to map, compile and run the first)")
    if ghdl:
        t = time.perf_counter()
        res = run_ghdl(imgs[:1], cfg, check=False)
        dt = time.perf_counter() - t
        clocks = res[0].status["frame_clocks"]
        click.echo(f"ghdl rtl (checkers off): 1 frame ({clocks} clocks) in {dt:.1f} s ({clocks / dt / 1e3:.1f} k clocks/s)")
