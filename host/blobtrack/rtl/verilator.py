# SPDX-License-Identifier: MIT
"""Verilator engine: the GHDL-synthesized netlist of the core, compiled to C++ (cached per size)."""
from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import numpy as np

from blobtrack.hostinfo import cpu_model
from blobtrack.model import Config
from blobtrack.rtl.ghdl import (
    RTL_FILES,
    CameraTiming,
    CoreSize,
    RtlFrame,
    _parse,
    default_size,
    write_frame_list,
)
from blobtrack.workspace import ROOT, SimulationError, build_dir, cached_build, run_tool

HARNESS = ["pl/verilator/bt_vsim.cpp", "pl/verilator/bt_vsim_main.cpp", "pl/verilator/bt_vsim.h"]


def netlist(size: CoreSize, out: Path) -> Path:
    """Write the Verilog netlist of bt_core for this size with `ghdl --synth`."""
    work = out / "ghdl"
    work.mkdir(parents=True, exist_ok=True)
    for f in RTL_FILES:
        run_tool(["ghdl", "-a", "--std=08", f"--workdir={work}", str(ROOT / f)], work)
    gen = {"MAX_W_G": size.max_width, "MAX_H_G": size.max_height, "LABELS_G": size.n_labels,
           "JQ_DEPTH_G": size.n_join, "DS_RD_REG_G": str(size.ds_rd_reg).lower(),
           "ONE_COPY_G": str(size.is_one_copy).lower(),
           "SIZE_CHECK_G": str(size.size_check).lower(),
           "MONITOR_G": "true"}  # the simulation-only checks as logic: bt_vsim stops on a hazard
    res = run_tool(["ghdl", "--synth", "--std=08", f"--workdir={work}", *[f"-g{k}={v}" for k, v in gen.items()],
                "--out=verilog", "bt_core_top"], work)
    path = out / "bt_core.v"
    path.write_text(res.stdout)
    return path


def build(size: CoreSize) -> Path:
    """Netlist, verilate and compile; returns the bt_vsim executable (cached by sources and size)."""
    for tool in ("ghdl", "verilator", "g++"):
        if shutil.which(tool) is None:
            raise SimulationError(f"{tool} is not installed (run `make setup`)")
    # -march=native: the cached model belongs to this CPU, so the CPU is part of its key
    key = repr((size.max_width, size.max_height, size.n_labels, size.n_join, size.ds_rd_reg, size.is_one_copy, cpu_model())).encode()

    def compile_model(tmp: Path) -> None:
        v = netlist(size, tmp)
        inc = ROOT / "pl/verilator"
        run_tool(["verilator", "--cc", str(v), "--top-module", "bt_core_top", "--prefix", "Vbt_core", "-O3",
              "--x-assign", "fast", "--x-initial", "fast", "--noassert", "-Wno-fatal", "-Wno-lint", "-Wno-style",
              "--build", "-j", "2", "--exe", str(inc / "bt_vsim.cpp"), str(inc / "bt_vsim_main.cpp"),
              # Verilator's makefile compiles the model with OPT_FAST (-Os by default), after -CFLAGS
              "-CFLAGS", f"-march=native -I{inc}", "-MAKEFLAGS", "OPT_FAST=-O2 OPT_GLOBAL=-O2",
              "-o", "bt_vsim", "--Mdir", str(tmp / "obj")], tmp, timeout=3600)
        shutil.copy(tmp / "obj" / "bt_vsim", tmp / "bt_vsim")

    return cached_build("verilator", key, [ROOT / f for f in RTL_FILES + HARNESS], "bt_vsim", compile_model)


def run_verilator(images: list[np.ndarray], cfg: Config, timing: CameraTiming = CameraTiming(),
                  size: CoreSize | None = None, commands: list[str] | None = None,
                  stats: dict | None = None, timeout: float = 3600.0) -> list[RtlFrame]:
    """Stream images back to back through the Verilator model; same results as run_ghdl."""
    size = size or default_size(images)
    return run_harness(build(size), images, cfg, timing, size, commands, stats, timeout)


def run_harness(exe: Path, images: list[np.ndarray], cfg: Config, timing: CameraTiming, size: CoreSize,
                commands: list[str] | None, stats: dict | None, timeout: float) -> list[RtlFrame]:
    """Run a compiled bt_vsim harness (the netlist's or the gates' model) on images."""
    run_root = build_dir() / "runs"
    run_root.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=run_root) as d:
        d = Path(d)
        write_frame_list(list(images) * timing.repeat, (commands or []) * timing.repeat or None, d)
        roi = cfg.roi or (0, 0, 65535, 65535)
        max_count = min(cfg.max_count if cfg.max_count is not None else 2**31 - 1, 2**31 - 1)
        args = [str(d / "frames.lst"), str(d / "out.txt"), cfg.threshold, int(cfg.weight == "offset"),
                cfg.min_count, max_count, roi[0], roi[1], min(roi[2], 65535), min(roi[3], 65535), timing.hblank,
                timing.vblank, timing.dv_delay, int(timing.dv_skip), timing.fv_pad,
                round(timing.stall_prob * 1000), max(1, timing.seed)]
        run_tool([str(exe), *map(str, args)], d, timeout)
        out = d / "out.txt"
        if stats is not None:
            for line in out.read_text().splitlines():
                if line.startswith("T "):
                    _, clocks, secs = line.split()
                    stats["clocks"] = int(clocks)
                    stats["seconds"] = float(secs)
        return _parse(out, list(images) * timing.repeat, cfg, size)
