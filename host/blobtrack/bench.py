# SPDX-License-Identifier: MIT
"""`blobtrack bench`: how fast the engines simulate, printed with the machine they ran on."""
from __future__ import annotations

import os
import platform
import time

import click

from .hostinfo import cpu_model
from .images import random_objects, salt_pepper
from .model import Config, run_frame


def machine() -> str:
    return f"{platform.node()}: {cpu_model()}, {os.cpu_count()} cores, Python {platform.python_version()}"


def run_bench(frames: int = 3, ghdl: bool = True) -> None:
    from .rtl import run_ghdl, run_verilator

    click.echo(f"machine: {machine()}")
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
    if ghdl:
        t = time.perf_counter()
        res = run_ghdl(imgs[:1], cfg, check=False)
        dt = time.perf_counter() - t
        clocks = res[0].status["frame_clocks"]
        click.echo(f"ghdl rtl (checkers off): 1 frame ({clocks} clocks) in {dt:.1f} s ({clocks / dt / 1e3:.1f} k clocks/s)")
