# SPDX-License-Identifier: MIT
"""The Verilator engine runs the synthesized netlist: it must agree with the golden model and GHDL."""
import pytest
from blobtrack.images import ADVERSARIAL, adversarial, random_objects, salt_pepper
from blobtrack.model import Config, run_frame
from blobtrack.rtl import CameraTiming, CoreSize, run_ghdl, run_verilator

from tests.conftest import assert_same_regions

STALLS = CameraTiming(hblank=2, vblank=2, dv_delay=1, stall_prob=0.2, seed=5)


def exact(images, cfg, results):
    for i, (img, res) in enumerate(zip(images, results)):
        assert not res.status["overflow"], res.status
        want = run_frame(img, cfg)
        assert_same_regions(res.regions, want.regions, f"frame {i}")
        assert res.status["regions"] == len(want.regions)
        assert res.status["dropped_by_filter"] == want.dropped


@pytest.mark.parametrize("timing", [CameraTiming(), STALLS], ids=["blank1", "stalls"])
def test_netlist_matches_model_on_adversarial_and_noise(timing):
    imgs = [adversarial(n).image for n in sorted(ADVERSARIAL)] + [salt_pepper(s, 126, 128).image for s in range(3)]
    cfg = Config(threshold=100, weight="offset", min_count=2)
    exact(imgs, cfg, run_verilator(imgs, cfg, timing))


def test_netlist_matches_model_on_random_objects_1023x1024():
    imgs = [random_objects(s).image for s in (7, 8)]
    cfg = Config(threshold=40, weight="offset")
    exact(imgs, cfg, run_verilator(imgs, cfg))


def test_netlist_agrees_with_ghdl_on_status_and_flags():
    noise = salt_pepper(3, 126, 128).image
    good = adversarial("comb").image
    imgs = [noise, good, None, good]
    cmds = ["frame", "ragged", "empty", "trunc 5 4"]
    size = CoreSize(126, 128, labels=8, join_depth=4)
    cfg = Config(threshold=128)
    g = run_ghdl(imgs, cfg, size=size, commands=cmds)
    v = run_verilator(imgs, cfg, size=size, commands=cmds)
    for a, b in zip(g, v):
        flags = ("overflow", "pool_exhausted", "join_overflow", "truncated", "line_length", "no_lines", "too_large")
        assert {k: a.status[k] for k in flags} == {k: b.status[k] for k in flags}
        assert_same_regions(b.regions, a.regions, "ghdl vs verilator")
    assert v[0].status["overflow"] and v[1].status["line_length"] and v[2].status["no_lines"]


def test_engine_reports_the_clocks_it_simulated():
    # speed goals are measured by `blobtrack bench`, never asserted here
    stats: dict = {}
    img = salt_pepper(1, 255, 256).image
    run_verilator([img] * 4, Config(threshold=128), stats=stats)
    assert stats["clocks"] > 4 * 255 * 256 // 3
