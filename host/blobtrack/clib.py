# SPDX-License-Identifier: MIT
"""The portable C library of ps_baremetal/lib, built for the host and loaded with cffi (ABI mode).

The same sources are compiled for the ARM firmware; here they serve the tests and the host tools.
"""
from __future__ import annotations

import math
import subprocess
from functools import cache
from pathlib import Path

from cffi import FFI

from .model import RAW_FEATURES
from .rtl.ghdl import ROOT, SimulationError, cached_build

LIB = ROOT / "ps_baremetal/lib"
SOURCES = sorted((LIB / "source").glob("*.c"))
HEADERS = sorted((LIB / "include").glob("*.h"))
CFLAGS = ["-std=c11", "-Wall", "-Wextra", "-Werror", "-Wpedantic", "-O2", "-fPIC", "-shared"]

_CDEF = """
typedef struct {
    uint64_t count; uint64_t min_x, max_x, min_y, max_y; uint64_t sum_x, sum_y; uint64_t sum_xx, sum_yy, sum_xy;
    uint64_t sum_w, sum_wx, sum_wy; int64_t min_xpy, max_xpy, min_xmy, max_xmy;
} bt_region_raw;
typedef struct {
    double cog_x, cog_y; int has_wcog; double wcog_x, wcog_y; double cxx, cyy, cxy; double angle; double l1, l2;
    double aspect; double elongation; int n_vertices; double octagon[8][2]; double octagon_area; double bbox_area;
    double octagon_pixels; double density; double solidity; double roundness;
} bt_region_derived;
int bt_region_from_words(const uint32_t words[34], bt_region_raw *out);
int bt_region_derive(const bt_region_raw *r, bt_region_derived *out);
"""
DERIVED = ("cog_x", "cog_y", "wcog_x", "wcog_y", "cxx", "cyy", "cxy", "angle", "l1", "l2", "aspect", "elongation",
           "octagon_area", "bbox_area", "octagon_pixels", "density", "solidity", "roundness")


def build() -> Path:
    """libbt.so from the library's sources (cached by their contents)."""

    def compile_lib(tmp: Path) -> None:
        res = subprocess.run(["gcc", *CFLAGS, f"-I{LIB / 'include'}", *map(str, SOURCES), "-lm", "-o",
                              str(tmp / "libbt.so")], check=False, capture_output=True, text=True)
        if res.returncode != 0:
            raise SimulationError("gcc failed: " + res.stderr.strip()[-2000:])

    return cached_build("clib", repr(CFLAGS).encode(), SOURCES + HEADERS, "libbt.so", compile_lib)


@cache
def _lib():
    ffi = FFI()
    ffi.cdef(_CDEF)
    return ffi, ffi.dlopen(str(build()))


def derive(region: dict) -> dict:
    """The C library's derived values of a region given by its raw features; raises ValueError on its errors."""
    ffi, lib = _lib()
    raw = ffi.new("bt_region_raw *")
    for name in RAW_FEATURES:
        setattr(raw, name, int(region[name]))
    out = ffi.new("bt_region_derived *")
    rc = lib.bt_region_derive(raw, out)
    if rc != 0:
        raise ValueError({-1: "empty region", -2: "inconsistent raw features"}.get(rc, f"error {rc}"))
    d = {k: getattr(out, k) for k in DERIVED}
    d["has_wcog"] = bool(out.has_wcog)
    d["octagon"] = [(out.octagon[i][0], out.octagon[i][1]) for i in range(out.n_vertices)]
    if not d["has_wcog"]:
        d["wcog_x"] = d["wcog_y"] = math.nan
    return d


def from_words(words: list[int]) -> dict:
    """Raw features from the 34 result-window words, decoded by the C library."""
    ffi, lib = _lib()
    raw = ffi.new("bt_region_raw *")
    lib.bt_region_from_words(ffi.new("uint32_t[34]", list(words)), raw)
    return {name: int(getattr(raw, name)) for name in RAW_FEATURES}
