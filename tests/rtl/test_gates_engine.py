# SPDX-License-Identifier: MIT
"""The gate engine (`blobtrack rtl run --engine gates`): what synth_xilinx maps for the XC7Z020, in
Verilator with checked cell models, is exact against the golden model on the corpora at a small size,
and agrees with the other engines on status and flags."""
import pytest
from blobtrack.images import ADVERSARIAL, adversarial, random_objects, salt_pepper
from blobtrack.model import Config
from blobtrack.rtl import CameraTiming, CoreSize, run_gates, run_verilator

from tests.rtl.test_verilator_engine import exact

GATE_SIZE = CoreSize(24, 16)  # one build serves every test here (mapping and compiling take minutes)
# every test of the gate build in one worker: the build is made once, not by two workers at the same time
pytestmark = pytest.mark.xdist_group("gates")
W, H = GATE_SIZE.max_width, GATE_SIZE.max_height
STALLS = CameraTiming(hblank=2, vblank=2, dv_delay=1, stall_prob=0.2, seed=5)


def corpus():
    imgs = [adversarial(n).image[:H, :W] for n in sorted(ADVERSARIAL)]
    imgs += [salt_pepper(s, W, H).image for s in range(4)]
    imgs += [random_objects(s).image[500:500 + H, 500:500 + W] for s in (7, 8)]
    return imgs


@pytest.mark.parametrize("timing", [CameraTiming(), STALLS], ids=["blank1", "stalls"])
def test_gate_netlist_matches_model_on_the_corpora(timing):
    imgs = corpus()
    cfg = Config(threshold=100, weight="offset", min_count=2)
    exact(imgs, cfg, run_gates(imgs, cfg, timing, size=GATE_SIZE))


def test_gate_netlist_agrees_with_the_netlist_engine_on_flags():
    noise = salt_pepper(3, W, H).image
    good = adversarial("comb").image[:H, :W]
    imgs, cmds = [noise, good, None, good], ["frame", "ragged", "empty", "trunc 5 4"]
    small = CoreSize(W, H, labels=8, join_depth=4)
    cfg = Config(threshold=128)
    v = run_verilator(imgs, cfg, size=small, commands=cmds)
    gates = run_gates(imgs[1:], cfg, size=GATE_SIZE, commands=cmds[1:])  # the suite's one gate build
    flags = ("truncated", "line_length", "no_lines", "too_large")
    assert [{k: r.status[k] for k in flags} for r in gates] == [{k: r.status[k] for k in flags} for r in v[1:]]
    assert gates[0].status["line_length"] and gates[1].status["no_lines"] and gates[2].status["truncated"]


def test_gate_engine_reports_the_clocks_it_simulated():
    stats: dict = {}
    run_gates([salt_pepper(1, W, H).image] * 2, Config(threshold=128), size=GATE_SIZE, stats=stats)
    assert stats["clocks"] > 2 * H * W // 3 and stats["seconds"] > 0


@pytest.mark.campaign
def test_demo_scene_through_the_gate_netlist_at_752x480():
    """`make campaign`: frames of the demo's scene (robots with LED markers on the thesis' 752x480
    camera) through the gate netlist built for that size, equal to the golden model."""
    from blobtrack.twin.scene import default_robots, render

    robots = default_robots(752, 480, 3)
    imgs = [render(robots, float(t), 752, 480, seed=t) for t in range(0, 40, 8)]
    cfg = Config(threshold=100, weight="offset", min_count=2)
    exact(imgs, cfg, run_gates(imgs, cfg, size=CoreSize(752, 480), timeout=14400))
