# SPDX-License-Identifier: MIT
"""The basic filter in the core: count bounds and ROI, suppressed regions counted."""
import pytest
from blobtrack.images import adversarial, salt_pepper
from blobtrack.model import Config

from tests.rtl.conftest import check_exact


@pytest.mark.parametrize("cfg", [
    Config(threshold=100, min_count=3, max_count=20),
    Config(threshold=100, roi=(10, 5, 40, 30)),
    Config(threshold=100, min_count=2, roi=(0, 0, 0, 0)),
    Config(threshold=100, min_count=0, max_count=0),
], ids=["count", "roi", "corner", "none-pass"])
def test_filter_matches_model(cfg):
    imgs = [salt_pepper(21, 60, 40).image, adversarial("blocks").image]
    res = check_exact(imgs, cfg)
    assert sum(r.status["dropped_by_filter"] for r in res) > 0
