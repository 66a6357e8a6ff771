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

from blobtrack.model import RAW_FEATURES
from blobtrack.workspace import ROOT, SimulationError, cached_build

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

typedef struct {
    uint32_t threshold, weight_offset, min_count, max_count, roi_x0, roi_y0, roi_x1, roi_y1, line_width;
    double dist_cx, dist_cy, dist_k, pixel_pitch_um;
    uint32_t can_bitrate, can_base_id, robots;
    double led_spacing_min, led_spacing_max;
    uint32_t lost_limit, roi_half;
    uint32_t exposure_us; double gain, gain_max;
    uint32_t stream_poses, stream_regions, stream_frames, stream_timing;
    uint32_t fixed_params;
} bt_config;
typedef struct { int n; double v[4]; } bt_values;
void bt_config_defaults(bt_config *c);
int bt_config_set(bt_config *c, int p, const bt_values *vals);
void bt_config_get(const bt_config *c, int p, bt_values *out);
const char *bt_param_name(int p);

typedef struct { double cx, cy, k, pitch_um; } bt_optics;
void bt_optics_undistort(const bt_optics *o, double xd, double yd, double *xu, double *yu);
int bt_optics_distort(const bt_optics *o, double xu, double yu, double *xd, double *yd);
double bt_optics_um(const bt_optics *o, double px);

typedef struct { uint32_t id; uint8_t dlc; uint8_t data[8]; } bt_can_frame;
typedef struct { uint32_t robot; double x_um, y_um, angle_deg; uint32_t counter, lost, initialising, corrected; } bt_can_pose;
typedef struct { uint32_t frame, flags, regions, latency, fifo_dropped; } bt_can_frame_status;
typedef struct { int reinit, status, config_changed; } bt_can_actions;
void bt_can_pose_encode(uint32_t base_id, const bt_can_pose *p, bt_can_frame *f);
int bt_can_pose_decode(uint32_t base_id, const bt_can_frame *f, bt_can_pose *p);
void bt_can_status_encode(const bt_can_frame_status *s, bt_can_frame *f);
typedef struct { uint32_t tec, rec, errors, state, up, state_changes, bus_off, tx_dropped; } bt_can_tracker_status;
void bt_can_tracker_encode(const bt_can_tracker_status *s, bt_can_frame *f);
typedef struct { uint32_t unknown, uart_errors, console_dropped, init_failures, restarts; } bt_can_link_status;
void bt_can_link_encode(const bt_can_link_status *s, bt_can_frame *f);
int bt_can_command(bt_config *cfg, const bt_can_frame *rx, bt_can_frame *reply, bt_can_actions *act);

typedef struct { double x, y, size; } bt_track_point;
typedef struct { uint32_t x0, y0, x1, y1; int32_t target; uint32_t epoch; } bt_window;
typedef struct {
    uint32_t robots; double spacing_min, spacing_max; uint32_t lost_limit, roi_half, width, height; double size_ratio;
} bt_track_config;
typedef struct { int valid, lost; double x, y, phi, spacing, vx, vy; uint32_t last_frame, counter, misses; } bt_robot;
typedef struct {
    bt_track_config cfg; int state; bt_robot robot[16]; int next; uint32_t frame; uint32_t reinits; int initialised; int force_init; uint32_t epoch, stale;
} bt_tracker;
typedef struct { int robot; double x, y, phi; uint32_t counter, status; } bt_pose;
typedef struct {
    int n_poses; bt_pose pose[16]; int unpaired; bt_track_point unpaired_at[64]; int ignored; int state;
    bt_window next_window;
} bt_track_out;
int bt_track_init(bt_tracker *t, const bt_track_config *cfg);
void bt_track_reinit(bt_tracker *t);
void bt_track_window(const bt_tracker *t, bt_window *w);
int bt_track_frame(bt_tracker *t, const bt_window *used, const bt_track_point *pts, int n, bt_track_out *out);
uint32_t bt_track_roi_half(double spacing_max, double v_max, double f_roi, uint32_t robots, double margin);

typedef struct {
    uint32_t frames, regions, fifo_dropped, records_lost, cam_lost, frames_flagged, frames_untracked, poses, reinits;
    uint32_t can_tx, can_rx, can_unknown, can_tx_dropped, can_errors, can_bus_off, uart_errors, uart_overruns, tec, rec;
    uint32_t can_state, can_state_changes, can_init_failures, can_restarts;
} bt_counters;
typedef void (*bt_console_write_fn)(void *ctx, const char *text, size_t len);
typedef struct {
    bt_config *cfg; const bt_counters *cnt; bt_console_write_fn write; void *ctx; const char *version;
    int reinit_request; int config_changed; char line[121]; size_t len; int overlong, bad_char; uint32_t lines, errors;
} bt_console;
void bt_console_init(bt_console *c, bt_config *cfg, const bt_counters *cnt, bt_console_write_fn write, void *ctx,
                     const char *version);
void bt_console_input(bt_console *c, const uint8_t *bytes, size_t n);
void bt_console_pose(bt_console *c, const bt_pose *p, double x_um, double y_um, double angle_deg);
void bt_console_timing(bt_console *c, uint32_t frame, uint32_t ns, uint32_t regions, uint32_t poses);
"""

DERIVED = ("cog_x", "cog_y", "wcog_x", "wcog_y", "cxx", "cyy", "cxy", "angle", "l1", "l2", "aspect", "elongation",
           "octagon_area", "bbox_area", "octagon_pixels", "density", "solidity", "roundness")


def shared_library(kind: str, sources: list[Path], headers: list[Path], includes: list[Path],
                   cflags: list[str] = CFLAGS) -> Path:
    """A host build of C sources as a shared library for cffi, cached by their contents (and the
    headers'); one helper for the library, libblobuio and the drivers under test."""
    name = f"lib{kind}.so"

    def compile_lib(tmp: Path) -> None:
        res = subprocess.run(["gcc", *cflags, *[f"-I{i}" for i in includes], *map(str, sources), "-lm", "-o",
                              str(tmp / name)], check=False, capture_output=True, text=True)
        if res.returncode != 0:
            raise SimulationError("gcc failed: " + res.stderr.strip()[-2000:])

    return cached_build(kind, repr(cflags).encode(), sources + headers, name, compile_lib)


def build() -> Path:
    """libbt.so from the library's sources (cached by their contents)."""
    return shared_library("bt", SOURCES, HEADERS, [LIB / "include"])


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


@cache
def param_names() -> tuple[str, ...]:
    """The parameters of bt_config, in their order, as the C library names them (bt_param_name)."""
    ffi, lib = _lib()
    names = []
    while (name := ffi.string(lib.bt_param_name(len(names))).decode()) != "?":
        names.append(name)
    return tuple(names)


def ffi_lib():
    """The cffi handle and the loaded library (for tests that drive the C structures directly)."""
    return _lib()


class Console:
    """The C console (bt_console) on a bt_config: feed bytes, collect the text it writes."""

    def __init__(self, version: str = "test") -> None:
        ffi, lib = _lib()
        self.ffi, self.lib = ffi, lib
        self.cfg = ffi.new("bt_config *")
        lib.bt_config_defaults(self.cfg)
        self.counters = ffi.new("bt_counters *")
        self.c = ffi.new("bt_console *")
        self._out: list[bytes] = []
        self._cb = ffi.callback("void(void *, const char *, size_t)",
                                lambda _ctx, text, n: self._out.append(ffi.buffer(text, n)[:]))
        self._version = ffi.new("char[]", version.encode())
        lib.bt_console_init(self.c, self.cfg, self.counters, self._cb, ffi.NULL, self._version)

    def feed(self, data: bytes) -> str:
        """Bytes in; the text written back (decoded as ASCII)."""
        self._out.clear()
        self.lib.bt_console_input(self.c, data, len(data))
        return b"".join(self._out).decode("ascii")

    def line(self, text: str) -> list[str]:
        return self.feed(text.encode("latin-1") + b"\n").splitlines()

    def params(self) -> dict[str, tuple]:
        """Every parameter as the C store holds it (not through the console)."""
        out = {}
        v = self.ffi.new("bt_values *")
        for i, name in enumerate(param_names()):
            self.lib.bt_config_get(self.cfg, i, v)
            out[name] = tuple(v.v[k] for k in range(v.n))
        return out
