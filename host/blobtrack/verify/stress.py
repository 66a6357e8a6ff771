# SPDX-License-Identifier: MIT
"""Structured worst cases for the core's queues (issue 15): image families that make many runs in
one line and merge them in a later one, at full width. `blobtrack stress` runs them through an
engine at full load (1-clock blanking, a beat every clock) and prints each image's peak label,
join-queue and finished-queue occupancy next to the build's sizes and the simple bounds of
docs/pl/core.md, with whether the frame was exact (regions equal to the golden model's) or flagged."""
from __future__ import annotations

import math
from collections.abc import Callable

import click
import numpy as np

from blobtrack.rtl.ghdl import join_bound, labels_bound, runs_bound

ON = 200


def comb(w: int, h: int, pitch: int, bar: str = "bottom") -> np.ndarray:
    """1-pixel vertical lines every `pitch` columns across the width, joined by a horizontal bar
    in the bottom row (every tooth a label until the last row), the top row or the middle."""
    img = np.zeros((h, w), np.uint8)
    img[:, ::pitch] = ON
    row = {"bottom": h - 1, "top": 0, "middle": h // 2}[bar]
    img[row, :] = ON
    return img


def stacked_combs(w: int, h: int, teeth: int = 1, pitch: int = 3) -> np.ndarray:
    """Combs of `teeth` rows on a bar, one above the other with an empty row between: every
    `teeth + 2` rows, ceil(w / pitch) new labels that the bar joins and that then finish."""
    img = np.zeros((h, w), np.uint8)
    period = teeth + 2
    for y0 in range(0, h - period + 1, period):
        img[y0:y0 + teeth, ::pitch] = ON
        img[y0 + teeth, :] = ON
    return img


def bricks(w: int, h: int, course: int = 3) -> np.ndarray:
    """A brick wall: horizontal mortar lines every `course` rows, vertical joints offset by half a
    brick in alternate courses (every course joins the bricks of the one above)."""
    img = np.zeros((h, w), np.uint8)
    img[::course, :] = ON
    for y0 in range(0, h, course):
        off = 0 if (y0 // course) % 2 == 0 else 3
        img[y0:y0 + course, off::6] = ON
    return img


def dots_above_bar(w: int, h: int, pitch: int = 3) -> np.ndarray:
    """Columns of dots (a dot every other row, one pixel wide) that a bar at the bottom joins."""
    img = np.zeros((h, w), np.uint8)
    img[0:h - 2:2, ::pitch] = ON
    img[h - 2, ::pitch] = ON
    img[h - 1, :] = ON
    return img


def zigzag(w: int, h: int) -> np.ndarray:
    """Teeth joined at alternate ends, row after row: a comb whose bar moves down the image in steps,
    so the same join work comes again on every step."""
    img = np.zeros((h, w), np.uint8)
    img[:, ::3] = ON
    for y in range(8, h, 8):
        img[y, ::6] = ON
        img[y, 1::6] = ON  # pairs of teeth joined: (0,3), (6,9), ... then shifted
        img[y, 2::6] = 0
    return img


def ladder(w: int, h: int, pitch: int = 3) -> np.ndarray:
    """Rails (every `pitch` columns) of staggered lengths tied together one by one near the bottom."""
    img = np.zeros((h, w), np.uint8)
    rails = list(range(0, w, pitch))
    for i, x in enumerate(rails):
        img[(i * 7) % (h // 2):h - 1, x] = ON
    for i in range(len(rails) - 1):
        y = h - 1 - (i % max(1, h // 4))
        img[y, rails[i]:rails[i + 1] + 1] = ON
    return img


def text_like(w: int, h: int, seed: int = 0) -> np.ndarray:
    """Rows of glyph-like strokes (3x5 cells with random strokes, 1-pixel gaps closed, 2-pixel kept)."""
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w), np.uint8)
    for y0 in range(1, h - 6, 8):
        for x0 in range(1, w - 4, 5):
            cell = rng.random((5, 3)) < 0.5
            img[y0:y0 + 5, x0:x0 + 3][cell] = ON
    return img


def spiral(w: int, h: int) -> np.ndarray:
    from blobtrack.images.generators import spiral as base

    return base(w, h)


FAMILIES: dict[str, Callable[[int, int], list[tuple[str, np.ndarray]]]] = {
    "comb": lambda w, h: [(f"comb p{p} {bar}", comb(w, h, p, bar)) for p in (3, 4, 5, 6)
                          for bar in ("bottom", "top", "middle")],
    "stacked_combs": lambda w, h: [(f"stacked t{t} p{p}", stacked_combs(w, h, t, p)) for t in (1, 2, 8) for p in (3, 6)],
    "bricks": lambda w, h: [("bricks", bricks(w, h))],
    "dots_above_bar": lambda w, h: [(f"dots p{p}", dots_above_bar(w, h, p)) for p in (3, 4)],
    "zigzag": lambda w, h: [("zigzag", zigzag(w, h))],
    "ladder": lambda w, h: [(f"ladder p{p}", ladder(w, h, p)) for p in (3, 4)],
    "spiral": lambda w, h: [("spiral", spiral(w, h))],
    "text": lambda w, h: [("text", text_like(w, h))],
}


# The ZedBoard's own timing (issue 28): an 85 MHz CameraLink camera into the 100 MHz core leaves 15 % of the
# clocks idle, ceil(0.15 B / 0.85) clocks of blanking after a row of B beats (61 at 1023 wide).
BOARD_IDLE = 0.15
# The throughput guarantee (docs/pl/core.md, "Throughput"): every image is exact when each row of B beats
# is followed by at least max(ceil(B * IDLE / (1 - IDLE)), MIN_ROW) clocks of blanking: the ZedBoard's 15 %
# and, at narrow rows, what the equivalence unit spends per row whatever the width (the chains' starts).
# The stack of one-row combs at pitch 3 sets it: since the sixteenth session it needs 8, 7, 7, 8, 8, 7, 6,
# 4, 4 clocks at 48, 63, 96, 126, 189, 252, 504, 1023, 2046 wide (before: 16, 18, 29, 51, 95 at 126 ...
# 2046), so from 126 wide on the ZedBoard's timing alone is the guarantee (tested at 126 and 1023 wide).
GUARANTEE_IDLE = BOARD_IDLE
GUARANTEE_MIN_ROW = 8
# The two-copy build (ONE_COPY_G = false) removes a finished child in four clocks, not two (its merge needs
# STORE_B first): its own guarantee, a fraction of idle clocks (the one-row stack needs 48 % at 1023 wide)
TWO_COPY_IDLE = 0.55


def idle_hblank(width: int, idle: float) -> int:
    """Line blanking (clocks) that leaves a fraction `idle` of the clocks idle for rows of `width` pixels
    (3 a beat)."""
    beats = runs_bound(width)  # a beat of 3 pixels; as many beats as a line can hold runs
    return math.ceil(beats * idle / (1 - idle) - 1e-9)


def guarantee_hblank(width: int, one_copy: bool = True) -> int:
    """Line blanking (clocks) of the throughput guarantee for rows of `width` pixels (3 a beat), for the
    default build (one copy of the feature record) or the two-copy build."""
    if not one_copy:
        return idle_hblank(width, TWO_COPY_IDLE)
    return max(idle_hblank(width, GUARANTEE_IDLE), GUARANTEE_MIN_ROW)


def board_hblank(width: int) -> int:
    """Line blanking (clocks) of the ZedBoard's timing (15 % idle: 85 MHz camera, 100 MHz core)."""
    return idle_hblank(width, BOARD_IDLE)


def bounds(w: int) -> dict[str, int]:
    """docs/pl/core.md: runs a line can hold after the closing, and the worst-case sizes built from it."""
    return {"runs_per_line": runs_bound(w), "labels": labels_bound(w), "join": join_bound(w)}


def run_stress(width: int, height: int, families: list[str], engine: str, alone: bool = True,
               labels: int | None = None, join_depth: int | None = None, ds_rd_reg: bool = True,
               hblank: int = 1, one_copy: bool | None = None) -> list[dict]:
    """Each family image (alone, or all back to back) through `engine` with a beat every clock of a line
    and `hblank` clocks of line blanking (1: full load); a row per image with its peaks and verdict."""
    from blobtrack.model import Config, region_key, run_frame
    from blobtrack.rtl import run_ghdl, run_verilator
    from blobtrack.rtl.ghdl import CameraTiming, CoreSize

    size = CoreSize(width, height, labels=labels, join_depth=join_depth, ds_rd_reg=ds_rd_reg, one_copy=one_copy)
    images = [(name, img, fam) for fam in families for name, img in FAMILIES[fam](width, height)]
    cfg = Config(threshold=100)
    runner = run_verilator if engine == "verilator" else run_ghdl
    timing = CameraTiming(hblank=hblank, vblank=1)
    # each image alone (an overflowed frame's backlog would flag the next one), then all back to back
    res = [runner([img], cfg, timing, size=size)[0] for _, img, _ in images] if alone else \
        runner([img for _, img, _ in images], cfg, timing, size=size)
    rows = []
    for (name, img, fam), r in zip(images, res):
        want = run_frame(img, cfg)
        st = r.status
        exact = sorted(map(region_key, r.regions)) == sorted(map(region_key, want.regions))
        rows.append({"image": name, "family": fam, "regions": len(want.regions), "labels": st["max_labels"],
                     "join": st["max_join_queue"], "finished": st["max_finished_queue"],
                     "flagged": bool(st["overflow"]), "exact": exact, "labels_size": st["labels"],
                     "join_size": st["join_queue_depth"]})
    return rows


def idle_needed(img: np.ndarray, engine: str = "verilator", limit: int = 4096, labels: int | None = None,
                join_depth: int | None = None, ds_rd_reg: bool = True, one_copy: bool | None = None) -> int:
    """The fewest clocks of line blanking (1-clock frame blanking) that make the frame exact and
    unflagged: a binary search; -1 when even `limit` does not."""
    from blobtrack.model import Config, region_key, run_frame
    from blobtrack.rtl import run_ghdl, run_verilator
    from blobtrack.rtl.ghdl import CameraTiming, CoreSize

    h, w = img.shape
    cfg = Config(threshold=100)
    want = sorted(map(region_key, run_frame(img, cfg).regions))
    runner = run_verilator if engine == "verilator" else run_ghdl

    def ok(hb: int) -> bool:
        r = runner([img], cfg, CameraTiming(hblank=hb, vblank=1),
                   size=CoreSize(w, h, labels=labels, join_depth=join_depth, ds_rd_reg=ds_rd_reg,
                                   one_copy=one_copy))[0]
        return not r.status["overflow"] and sorted(map(region_key, r.regions)) == want

    if not ok(limit):
        return -1
    lo, hi = 1, limit
    while lo < hi:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if ok(mid) else (mid + 1, hi)
    return lo


@click.command("stress")
@click.option("--width", type=click.IntRange(8, 4095), default=1023, show_default=True)
@click.option("--height", type=click.IntRange(8, 4096), default=1024, show_default=True)
@click.option("--family", "families", multiple=True, type=click.Choice(sorted(FAMILIES)),
              help="Families to run (default: all).")
@click.option("--engine", type=click.Choice(["verilator", "ghdl"]), default="verilator", show_default=True)
@click.option("--back-to-back", is_flag=True, help="All images in one stream (default: each frame alone).")
@click.option("--find-idle", is_flag=True, help="For each flagged image: the line blanking that makes it exact.")
@click.option("--labels", type=click.IntRange(2), default=None, help="LABELS_G (default: the default build's).")
@click.option("--join-depth", type=click.IntRange(2), default=None, help="JQ_DEPTH_G (default: the default build's).")
@click.option("--ds-rd-reg/--no-ds-rd-reg", default=True, show_default=True,
              help="The equivalence unit with its RAM words registered (the default build) or the thesis' timing.")
@click.option("--one-copy/--two-copies", default=None,
              help="One copy of the feature record (ONE_COPY_G, the default build's) or two (more headroom at full "
                   "load, 7 RAMB36 more at 1024²).")
@click.option("--hblank", type=click.IntRange(1), default=None,
              help="Clocks of line blanking (default 1: full load).")
@click.option("--guarantee", is_flag=True,
              help=f"Line blanking of the throughput guarantee ({GUARANTEE_IDLE:.0%} of the clocks idle, at "
                   f"least {GUARANTEE_MIN_ROW} clocks a row; {TWO_COPY_IDLE:.0%} idle with --two-copies).")
@click.option("--zedboard", is_flag=True,
              help=f"Line blanking of the ZedBoard's timing ({BOARD_IDLE:.0%} of the clocks idle: an 85 MHz "
                   "camera into the 100 MHz core).")
def stress_cmd(width, height, families, engine, back_to_back, find_idle, labels, join_depth, ds_rd_reg,
               one_copy, hblank, guarantee, zedboard) -> None:
    """Structured worst cases at full load (or with --hblank / --guarantee / --zedboard): peak queue
    occupancies against the build's sizes and the bounds of docs/pl/core.md."""
    if sum([guarantee, zedboard, hblank is not None]) > 1:
        raise click.UsageError("--guarantee, --zedboard and --hblank exclude each other")
    if one_copy and not ds_rd_reg:
        raise click.UsageError("--one-copy needs --ds-rd-reg (the thesis timing builds two copies)")
    hb = (guarantee_hblank(width, one_copy is not False) if guarantee else board_hblank(width) if zedboard
          else (hblank or 1))  # (one_copy None: the default build, one copy)
    rows = run_stress(width, height, list(families or FAMILIES), engine, alone=not back_to_back, labels=labels,
                      join_depth=join_depth, ds_rd_reg=ds_rd_reg, hblank=hb, one_copy=one_copy)
    b = bounds(width)
    load = "full load (a beat every clock, 1-clock blanking)" if hb == 1 else \
        f"{hb} clocks of line blanking ({100 * hb / (runs_bound(width) + hb):.1f} % idle)"
    click.echo(f"labels bound {b['labels']}, join-queue bound {b['join']}")
    click.echo(f"{width}x{height}, {engine}, {load}; "
               f"labels {rows[0]['labels_size']}, join queue {rows[0]['join_size']}; a line holds at most "
               f"{b['runs_per_line']} runs")
    click.echo(f"{'image':<18} {'regions':>7} {'labels':>7} {'join q':>7} {'fin q':>6}  result")
    for r in rows:
        verdict = "exact" if r["exact"] and not r["flagged"] else ("flagged" if r["flagged"] else "WRONG, not flagged")
        extra = ""
        if find_idle and r["flagged"]:
            img = dict(FAMILIES[r["family"]](width, height))[r["image"]]
            hb = idle_needed(img, engine, labels=labels, join_depth=join_depth, ds_rd_reg=ds_rd_reg,
                             one_copy=one_copy)
            beats = runs_bound(width)
            extra = (f"; exact from {hb} clocks of line blanking ({100 * hb / (beats + hb):.0f} % idle)" if hb >= 0
                     else "; not exact even at 4096 clocks of line blanking")
        click.echo(f"{r['image']:<18} {r['regions']:>7} {r['labels']:>7} {r['join']:>7} {r['finished']:>6}  "
                   f"{verdict}{extra}")
    if any(not r["exact"] and not r["flagged"] for r in rows):
        raise click.ClickException("a frame was wrong without its overflow flag")


def structured_search(iterations: int, seed: int, w: int = 126, h: int = 128, out=None,
                      hblank: int | None = None) -> dict:
    """Hill climbing that aims at the bounds: start from the family image that fills the queues most,
    mutate it structurally (add a tooth, a bar piece, a dot row; clear a block) and keep what raises
    the peak occupancy relative to the worst-case bounds of docs/pl/core.md and to the equivalence unit's
    own bound, max(labels / labels_bound, join queue / join_bound, finished queue / runs a row): the unit
    keeps up while the labels that finished wait for less than a row's worth of its work (a row brings at
    most runs_bound(w) finishes), so the last term is its backlog in rows. On a build with queues four
    times the bounds (so no peak is cut off by a full queue), with the line blanking of the throughput
    guarantee by default. Above 1: an image needs more than a bound (or the unit fell a row behind).
    Every candidate is checked against the golden model (wrong and not flagged counts), and the worst
    image once more on the default build: it must be exact there."""
    from blobtrack.images import write_pgm
    from blobtrack.model import Config, region_key, run_frame
    from blobtrack.rtl import run_verilator
    from blobtrack.rtl.ghdl import CameraTiming, CoreSize

    rng = np.random.default_rng(seed)
    b = bounds(w)
    bl, bj = b["labels"], b["join"]
    hb = guarantee_hblank(w) if hblank is None else hblank
    cfg, timing = Config(threshold=100), CameraTiming(hblank=hb, vblank=1)
    size = CoreSize(w, h, labels=4 * bl, join_depth=4 * bj)
    silent = 0

    def exact_on(img: np.ndarray, sz: CoreSize) -> tuple[bool, dict]:
        r = run_verilator([img], cfg, timing, size=sz)[0]
        return sorted(map(region_key, r.regions)) == sorted(map(region_key, run_frame(img, cfg).regions)), r.status

    def score(img: np.ndarray) -> tuple[float, dict]:
        nonlocal silent
        exact, st = exact_on(img, size)
        silent += int(not exact and not st["overflow"])
        occ = max(st["max_labels"] / bl, st["max_join_queue"] / bj, st["max_finished_queue"] / runs_bound(w))
        return occ, {**st, "exact": exact}

    seeds = [img for fam in FAMILIES for _, img in FAMILIES[fam](w, h)]
    scored = [(score(img), img) for img in seeds]
    (best_occ, best_st), best = max(scored, key=lambda s: s[0][0])
    start = best_occ
    for _ in range(iterations):
        cand = best.copy()
        op = rng.integers(4)
        x, y = int(rng.integers(w)), int(rng.integers(h))
        if op == 0:
            cand[: y + 1, x] = ON                                  # a tooth down to row y
        elif op == 1:
            cand[y, x: x + int(rng.integers(3, w // 2))] = ON      # a bar piece
        elif op == 2:
            cand[y, ::int(rng.integers(3, 7))] = ON                # a row of dots
        else:
            cand[y: y + int(rng.integers(1, 8)), x: x + int(rng.integers(1, 16))] = 0  # clear a block
        occ, st = score(cand)
        if occ >= best_occ:
            best, best_occ, best_st = cand, occ, st
    path = None
    if out is not None:
        path = out / f"structured-search-{w}x{h}.pgm"
        write_pgm(path, best)
    default_exact, default_st = exact_on(best, CoreSize(w, h))
    return {"iterations": iterations, "hblank": hb, "idle": hb / (runs_bound(w) + hb),
            "start_occupancy": start, "occupancy": best_occ,
            "max_labels": best_st["max_labels"], "labels": best_st["labels"],
            "max_join_queue": best_st["max_join_queue"], "join_queue_depth": best_st["join_queue_depth"],
            "max_finished_queue": best_st["max_finished_queue"],
            "overflow": best_st["overflow"], "exact": best_st["exact"], "silent_mismatches": silent,
            "bound_labels": bl, "bound_join": bj,
            "default_build_exact": default_exact and not default_st["overflow"],
            "image": str(path) if path else None}
