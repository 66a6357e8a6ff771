# SPDX-License-Identifier: MIT
"""`blobtrack campaign`: queue and label sizing (thesis table 3.4), exactness and latency on the netlist.

Every frame goes through the Verilator model of the synthesized core sized by thesis equations
3.25-3.27 for its image size, and is compared with the golden model.
"""
from __future__ import annotations

import json
import statistics
from dataclasses import dataclass, field
from pathlib import Path

import click
import numpy as np

from blobtrack.images import random_objects, write_pgm
from blobtrack.model import Config, region_key, run_frame
from blobtrack.rtl import CameraTiming, CoreSize, run_verilator

THESIS_TABLE_3_4 = {  # labels, join queue, finished queue
    (2046, 2048): (502, 18, 333), (1023, 1024): (261, 10, 173), (510, 512): (139, 6, 89),
    (255, 256): (73, 4, 49), (126, 128): (38, 2, 26), (126, 1024): (41, 3, 27)}
THESIS_OBJECTS = (148, 7, 50)
CFG = Config(threshold=128)


@dataclass
class ClassResult:
    name: str
    width: int
    height: int
    frames: int = 0
    mismatches: int = 0
    overflows: int = 0
    silent: int = 0  # mismatched frames without the overflow flag: the ones a user cannot tell
    max_labels: int = 0
    max_join: int = 0
    max_fin: int = 0
    frame_latency: list[int] = field(default_factory=list)
    region_latency: list[int] = field(default_factory=list)
    worst_image: str = ""

    def summary(self) -> dict:
        def stats(v):
            return {"min": min(v), "median": statistics.median(v), "max": max(v)} if v else None
        return {"class": self.name, "width": self.width, "height": self.height, "frames": self.frames,
                "mismatches": self.mismatches, "overflows": self.overflows,
                "silent_mismatches": self.silent, "max_labels": self.max_labels,
                "max_join_queue": self.max_join, "max_finished_queue": self.max_fin,
                "frame_done_latency": stats(self.frame_latency), "region_latency": stats(self.region_latency),
                "worst_image": self.worst_image}


def noise_binary(rng: np.random.Generator, w: int, h: int) -> np.ndarray:
    """Salt and pepper with a random threshold, binarised (the thesis' procedure)."""
    t = int(rng.integers(0, 256))
    return np.where(rng.integers(0, 256, size=(h, w)) >= t, 255, 0).astype(np.uint8)


ZED_TIMING = CameraTiming(stall_prob=0.15, seed=5)  # an 85 MHz camera into the 100 MHz core: ~15 % idle clocks


def run_class(name: str, images: list[np.ndarray], out: Path, batch: int = 8,
              progress=None, timing: CameraTiming = ZED_TIMING, build: dict | None = None) -> ClassResult:
    """`build`: CoreSize's build options (ds_rd_reg, one_copy); the default build without."""
    h, w = images[0].shape
    res = ClassResult(name, w, h)
    size = CoreSize(w, h, **(build or {}))
    worst = -1
    for i in range(0, len(images), batch):
        chunk = images[i:i + batch]
        frames = run_verilator(chunk, CFG, timing, size=size)
        for img, fr in zip(chunk, frames):
            res.frames += 1
            want = run_frame(img, CFG)
            st = fr.status
            if sorted(map(region_key, want.regions)) != sorted(map(region_key, fr.regions)):
                res.mismatches += 1
                res.silent += int(not st["overflow"])
            res.overflows += int(st["overflow"])
            res.max_labels = max(res.max_labels, st["max_labels"])
            res.max_join = max(res.max_join, st["max_join_queue"])
            res.max_fin = max(res.max_fin, st["max_finished_queue"])
            res.frame_latency.append(st["frame_done_latency"])
            res.region_latency += fr.latencies
            if st["max_labels"] > worst:
                worst = st["max_labels"]
                path = out / f"worst-{name}-{w}x{h}.pgm"
                write_pgm(path, img)
                res.worst_image = str(path)
        if progress:
            progress.update(len(chunk))
    return res


def adversarial_search(out: Path, iterations: int, seed: int, w: int = 126, h: int = 128,
                       build: dict | None = None) -> dict:
    """Hill climbing on a small image: mutations that raise label use or frame-done latency are kept."""
    rng = np.random.default_rng(seed)
    best = noise_binary(rng, w, h)

    def score(img):
        fr = run_verilator([img], CFG, size=CoreSize(w, h, **(build or {})))[0]
        want = run_frame(img, CFG)
        exact = sorted(map(region_key, want.regions)) == sorted(map(region_key, fr.regions))
        return (fr.status["max_labels"], fr.status["frame_done_latency"]), exact, fr.status

    best_score, exact, st = score(best)
    mismatches = int(not exact)
    for _ in range(iterations):
        cand = best.copy()
        ys, xs = rng.integers(0, h, 40), rng.integers(0, w, 40)
        cand[ys, xs] = 255 - cand[ys, xs]
        sc, ok, st2 = score(cand)
        mismatches += int(not ok)
        if sc >= best_score:
            best, best_score, st = cand, sc, st2
    path = out / f"adversarial-search-{w}x{h}.pgm"
    write_pgm(path, best)
    return {"image": str(path), "max_labels": best_score[0], "frame_done_latency": best_score[1],
            "max_join_queue": st["max_join_queue"], "max_finished_queue": st["max_finished_queue"],
            "iterations": iterations, "mismatches": mismatches, "overflow": st["overflow"]}


def run_campaign(n: int, sizes: list[tuple[int, int]], objects: int, search: int, out: Path,
                 seed: int = 1, timing: CameraTiming = ZED_TIMING, build: dict | None = None,
                 structured: int = 0) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    size_opts = CoreSize(8, 8, **(build or {}))  # what the options build (for the report)
    rng = np.random.default_rng(seed)
    results = []
    from tqdm import tqdm

    total = n * len(sizes) + objects
    with tqdm(total=total, desc="campaign", unit="frame") as bar:
        for w, h in sizes:
            imgs = [noise_binary(rng, w, h) for _ in range(n)]
            results.append(run_class("noise", imgs, out, progress=bar, timing=timing, build=build))
        if objects:
            imgs = [(random_objects(seed * 1000 + i).image >= 1).astype(np.uint8) * 255 for i in range(objects)]
            results.append(run_class("objects", imgs, out, progress=bar, timing=timing, build=build))
    report = {"frames_per_size": n, "classes": [r.summary() for r in results],
              "camera": {"stall_prob": timing.stall_prob, "hblank": timing.hblank, "vblank": timing.vblank},
              "ds_rd_reg": size_opts.ds_rd_reg, "one_copy": size_opts.is_one_copy}
    if search:
        report["adversarial_search"] = adversarial_search(out, search, seed, build=build)
    if structured:
        from blobtrack.verify.stress import structured_search

        report["structured_search"] = structured_search(structured, seed, out=out)
    report["mismatches"] = sum(r.mismatches for r in results) + report.get("adversarial_search", {}).get(
        "mismatches", 0)
    report["overflows"] = sum(r.overflows for r in results)
    (out / "campaign.json").write_text(json.dumps(report, indent=1) + "\n")
    (out / "campaign.md").write_text(markdown(report))
    plot(results, out / "latency.png")
    return report


def markdown(rep: dict) -> str:
    lines = ["# Measurement campaign (Verilator netlist, the default build: labels and join queue sized by the worst-case bounds)", "",
             (f"Camera: data-valid stall probability {rep['camera']['stall_prob']} per clock, line blanking "
             f"{rep['camera']['hblank']}, frame blanking {rep['camera']['vblank']} clocks. Core: DS_RD_REG_G = "
             f"{str(rep.get('ds_rd_reg', True)).lower()}, ONE_COPY_G = {str(rep.get('one_copy', False)).lower()}."), "",
             (f"{rep['frames_per_size']} salt-and-pepper frames per size (thesis: 5000). Mismatches against the "
             f"golden model: **{rep['mismatches']}**; overflowed frames: **{rep['overflows']}**; mismatches "
             f"without the overflow flag: **{sum(c['silent_mismatches'] for c in rep['classes'])}**."), "",
             ("| class | size | frames | labels (thesis) | join queue (thesis) | finished queue (thesis) | "
             "frame-done latency min/median/max | region latency min/median/max |"),
             "|---|---|---|---|---|---|---|---|"]
    for c in rep["classes"]:
        t = THESIS_TABLE_3_4.get((c["width"], c["height"])) if c["class"] == "noise" else THESIS_OBJECTS
        t = t or ("-", "-", "-")
        fl, rl = c["frame_done_latency"], c["region_latency"]
        lines.append(f"| {c['class']} | {c['width']}x{c['height']} | {c['frames']} | {c['max_labels']} ({t[0]}) | "
                     f"{c['max_join_queue']} ({t[1]}) | {c['max_finished_queue']} ({t[2]}) | "
                     f"{fl['min']}/{fl['median']}/{fl['max']} | "
                     + (f"{rl['min']}/{rl['median']}/{rl['max']} |" if rl else "- |"))
    if "adversarial_search" in rep:
        a = rep["adversarial_search"]
        lines += ["", (f"Adversarial search ({a['iterations']} mutations of a 126x128 image): labels {a['max_labels']}, "
                  f"join queue {a['max_join_queue']}, finished queue {a['max_finished_queue']}, frame-done "
                  f"latency {a['frame_done_latency']} clocks, overflow {a['overflow']}; saved as {a['image']}.")]
    if "structured_search" in rep:
        s = rep["structured_search"]
        lines += ["", (f"Structured search ({s['iterations']} mutations from the fullest stress family, 126x128, "
                  f"{s['hblank']} clocks of line blanking ({100 * s['idle']:.0f} % idle, the throughput guarantee), "
                  f"queues 4x the bounds): occupancy {s['start_occupancy']:.2f} -> {s['occupancy']:.2f} of "
                  f"the bounds; labels {s['max_labels']} (bound {s['bound_labels']}), join queue "
                  f"{s['max_join_queue']} (bound {s['bound_join']}), finished queue {s['max_finished_queue']} "
                  f"(the equivalence unit's backlog; a row brings at most 42); overflow {s['overflow']}, wrong without a "
                  f"flag {s['silent_mismatches']}; exact on the default build: {s['default_build_exact']}; "
                  f"saved as {s['image']}.")]
    lines += ["", ("Latencies in clocks: frame-done from the frame's last data beat; region from the end of the row "
              "below its last row. Queue figures are peak occupancies. Our finished queue holds every label, so "
              "it cannot overflow; its peak is reported for comparison with the thesis."), ""]
    return "\n".join(lines)


def plot(results: list[ClassResult], path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for r in results:
        label = f"{r.name} {r.width}x{r.height}"
        axes[0].hist(r.frame_latency, bins=20, alpha=0.5, label=label)
        if r.region_latency:
            axes[1].hist(r.region_latency, bins=40, alpha=0.5, label=label, log=True)
    axes[0].set_title("frame-done latency (clocks after the last pixel)")
    axes[1].set_title("region latency (clocks after the row below)")
    for a in axes:
        a.legend(fontsize=7)
        a.set_xlabel("clocks")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


@click.command("campaign")
@click.option("--frames", "n", type=click.IntRange(1), default=20, show_default=True, help="Frames per size.")
@click.option("--sizes", default="126x128,255x256,510x512,1023x1024,2046x2048,126x1024", show_default=True)
@click.option("--objects", type=click.IntRange(0), default=5, show_default=True, help="Random-ellipse frames.")
@click.option("--search", type=click.IntRange(0), default=50, show_default=True, help="Adversarial mutations.")
@click.option("--out", type=click.Path(file_okay=False), default="build/campaign", show_default=True)
@click.option("--seed", type=int, default=1, show_default=True)
@click.option("--stall-prob", type=click.FloatRange(0.0, 0.95), default=0.15, show_default=True,
              help="Idle clocks of the camera stream (0.15: 85 MHz camera, 100 MHz core; 0: full load).")
@click.option("--ds-rd-reg/--no-ds-rd-reg", default=True, show_default=True,
              help="Core built with the equivalence unit's RAM words registered (faster clock) or not.")
@click.option("--one-copy/--two-copies", default=None,
              help="One copy of the feature record (ONE_COPY_G) or two (default: the default build's).")
@click.option("--structured", type=click.IntRange(0), default=0, show_default=True,
              help="Mutations of the structured search that aims at the queue bounds (blobtrack.verify.stress).")
def campaign_cmd(n, sizes, objects, search, out, seed, stall_prob, ds_rd_reg, one_copy, structured) -> None:
    """Queue sizing, exactness and latency over many frames (JSON, Markdown, PNG)."""
    try:
        size_list = [tuple(int(v) for v in s.lower().split("x")) for s in sizes.split(",") if s]
    except ValueError:
        raise click.BadParameter(f"{sizes!r} is not a list of WxH") from None
    if one_copy and not ds_rd_reg:
        raise click.UsageError("--one-copy needs --ds-rd-reg (the thesis timing builds two copies)")
    build = {"ds_rd_reg": ds_rd_reg} | ({} if one_copy is None else {"one_copy": one_copy})
    rep = run_campaign(n, size_list, objects, search, Path(out), seed, CameraTiming(stall_prob=stall_prob, seed=5),
                       build, structured)
    click.echo((Path(out) / "campaign.md").read_text())
    if rep["mismatches"] or rep["overflows"]:
        raise click.ClickException(f"{rep['mismatches']} mismatches, {rep['overflows']} overflowed frames")
