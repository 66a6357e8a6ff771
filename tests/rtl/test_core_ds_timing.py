# SPDX-License-Identifier: MIT
"""bt_core built with DS_RD_REG_G = false (the equivalence unit uses its RAM words in the clock after
the read, as in the thesis) must be as exact as the default build, in RTL and as a netlist."""
from blobtrack.images import ADVERSARIAL, adversarial, salt_pepper
from blobtrack.model import Config
from blobtrack.rtl import CameraTiming, CoreSize, run_verilator

from tests.rtl.conftest import check_exact
from tests.rtl.test_verilator_engine import exact

STALLS = CameraTiming(hblank=2, vblank=3, dv_delay=2, fv_pad=1, stall_prob=0.25, seed=7)


def test_adversarial_corpus_without_the_read_register():
    names = sorted(ADVERSARIAL)
    imgs = [adversarial(n).image for n in names]
    h = max(i.shape[0] for i in imgs)
    w = max(i.shape[1] for i in imgs)
    check_exact(imgs, Config(threshold=10, weight="offset"), names, timing=STALLS,
                size=CoreSize(w, h, ds_rd_reg=False))


def test_noise_without_the_read_register():
    imgs = [salt_pepper(s, 126, 128).image for s in range(3)]
    cov = {}
    res = check_exact(imgs, Config(threshold=128, weight="offset"), timing=STALLS,
                      size=CoreSize(126, 128, ds_rd_reg=False), coverage=cov)
    assert max(r.status["max_labels"] for r in res) > 10
    assert cov.get("update_masters_s", 0) > 0 and cov.get("close_gap_s", 0) > 0


def test_netlist_without_the_read_register_matches_model():
    imgs = [adversarial(n).image for n in ("comb", "spiral", "u_shapes")] + \
           [salt_pepper(s, 126, 128).image for s in range(2)]
    cfg = Config(threshold=100, weight="offset", min_count=2)
    exact(imgs, cfg, run_verilator(imgs, cfg, STALLS, size=CoreSize(126, 128, ds_rd_reg=False)))
