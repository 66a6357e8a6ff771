# SPDX-License-Identifier: MIT
"""Hand-made images for each join and shrink situation; every equivalence state must be entered."""
from pathlib import Path

import pytest
from blobtrack.images import read_text, salt_pepper
from blobtrack.model import Config

from tests.rtl.conftest import check_exact

HERE = Path(__file__).parent / "images"
HAND_MADE = sorted(HERE.glob("*.txt"))
STATES = ["startup_s", "idle_s", "check_join_s", "check_masters_s", "check_master_flags_s", "join_fin_masters_s",
          "correct_masters_s", "update_masters_s", "correct_last_child_s", "get_finished_s", "check_finished_s",
          "check_master_fin_s", "close_gap_s", "clear_element_s", "replace_master_s"]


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
    assert set(coverage) == set(STATES), "the testbench reports states this test does not know"


@pytest.mark.parametrize("path", HAND_MADE, ids=lambda p: p.stem)
@pytest.mark.parametrize("weight", ["value", "offset"])
def test_hand_made_with_offsets_and_weights(path, weight):
    img = read_text(path) * 20
    check_exact([img], Config(threshold=15, weight=weight), [path.name])
