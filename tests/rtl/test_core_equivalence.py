# SPDX-License-Identifier: MIT
"""Hand-made images for each join and shrink situation; every equivalence state must be entered."""
from pathlib import Path

import pytest
from blobtrack.images import read_text, salt_pepper
from blobtrack.model import Config
from blobtrack.rtl import CoreSize

from tests.rtl.conftest import check_exact

HERE = Path(__file__).parent / "images"
HAND_MADE = sorted(HERE.glob("*.txt"))
STATES = ["startup_s", "idle_s", "check_join_s", "check_masters_s", "check_master_flags_s", "join_fin_masters_s",
          "correct_masters_s", "update_masters_s", "correct_last_child_s", "get_finished_s", "check_finished_s",
          "check_master_fin_s", "close_gap_s", "acc_set_s", "acc_store_a_s", "acc_store_b_s", "acc_merge_s",
          "fast_join_s", "fast_flush_s"]
# the thesis' master exchange: only the DS_RD_REG_G = false build (the default build uses accumulators)
EXCHANGE_STATES = ["clear_element_s", "replace_master_s"]


def test_hand_made_images_exist():
    assert len(HAND_MADE) >= 8


def test_every_equivalence_state_is_entered_and_results_are_exact():
    coverage: dict = {}
    for path in HAND_MADE:
        check_exact([read_text(path)], Config(threshold=1), [path.name], coverage=coverage)
    imgs = [salt_pepper(s, 60, 40).image for s in range(3)]
    check_exact(imgs, Config(threshold=100), coverage=coverage)
    never = [s for s in STATES if coverage.get(s, 0) == 0]
    assert not never, f"states never entered: {never} (coverage {coverage})"
    assert set(coverage) == set(STATES + EXCHANGE_STATES), "the testbench reports states this test does not know"
    assert all(coverage[s] == 0 for s in EXCHANGE_STATES), coverage  # no list walk for a finished child


def test_the_thesis_timing_build_exchanges_masters_and_is_exact():
    cov: dict = {}
    for path in HAND_MADE:
        check_exact([read_text(path)], Config(threshold=1), [path.name], coverage=cov,
                    size=CoreSize(*read_text(path).shape[::-1], ds_rd_reg=False))
    assert all(cov.get(s, 0) > 0 for s in EXCHANGE_STATES), cov
    assert all(cov.get(s, 0) == 0 for s in ("acc_set_s", "acc_store_a_s", "acc_store_b_s", "acc_merge_s")), cov


@pytest.mark.parametrize("path", HAND_MADE, ids=lambda p: p.stem)
@pytest.mark.parametrize("weight", ["value", "offset"])
def test_hand_made_with_offsets_and_weights(path, weight):
    img = read_text(path) * 20
    check_exact([img], Config(threshold=15, weight=weight), [path.name])
