# SPDX-License-Identifier: MIT
"""Every corpus class through the GHDL simulation of the core, against the golden model."""
import pytest
from blobtrack.images import (
    ADVERSARIAL,
    adversarial,
    led_scene,
    random_objects,
    salt_pepper,
)
from blobtrack.model import Config
from blobtrack.rtl import CameraTiming

from tests.rtl.conftest import check_exact

TIGHT = CameraTiming(hblank=1, vblank=1)
STALLS = CameraTiming(hblank=2, vblank=3, dv_delay=2, fv_pad=1, stall_prob=0.25, seed=7)
SKIP = CameraTiming(hblank=1, vblank=1, dv_skip=True, seed=3)


@pytest.mark.parametrize("timing", [TIGHT, STALLS, SKIP], ids=["blank1", "stalls", "dvskip"])
def test_adversarial_corpus_back_to_back(timing):
    names = sorted(ADVERSARIAL)
    imgs = [adversarial(n).image for n in names]
    check_exact(imgs, Config(threshold=10, weight="offset"), names, timing=timing)


@pytest.mark.parametrize("timing", [TIGHT, STALLS], ids=["blank1", "stalls"])
def test_salt_pepper_small_sizes(timing):
    scenes = [salt_pepper(s, 126, 128) for s in range(4)] + [salt_pepper(11, 255, 256)]
    # one configuration per run: use each scene's own random threshold in its own run
    for sc in scenes:
        check_exact([sc.image], Config(threshold=sc.threshold), [sc.name], timing=timing)


def test_salt_pepper_mid_thresholds_many_labels():
    """Thresholds near 50 % foreground give the most labels and joins."""
    imgs = [salt_pepper(s, 126, 128).image for s in range(3)]
    res = check_exact(imgs, Config(threshold=128, weight="offset"), timing=STALLS)
    assert max(r.status["max_labels"] for r in res) > 10


def test_salt_pepper_tall_126x1024():
    sc = salt_pepper(5, 126, 1024)
    check_exact([sc.image], Config(threshold=120), [sc.name], timing=TIGHT)


def test_random_objects_scaled():
    imgs = [random_objects(s, 255, 256).image for s in (1, 2)]
    check_exact(imgs, Config(threshold=60, weight="offset"), timing=STALLS)


def test_led_scene():
    sc = led_scene(4, 255, 256, spots=8)
    res = check_exact([sc.image], Config(threshold=sc.threshold, weight="offset"), timing=TIGHT)
    assert res[0].status["regions"] == 8


def test_random_objects_1023x1024():
    sc = random_objects(3)
    res = check_exact([sc.image], Config(threshold=sc.threshold, weight="offset"), [sc.name], timing=TIGHT)
    assert len(res[0].regions) >= 10


def test_salt_pepper_1023x1024():
    sc = salt_pepper(1023, 1023, 1024)
    check_exact([sc.image], Config(threshold=140), [sc.name], timing=TIGHT)


@pytest.mark.campaign
def test_salt_pepper_2046x2048():
    sc = salt_pepper(2046, 2046, 2048)
    check_exact([sc.image], Config(threshold=sc.threshold), [sc.name], timing=TIGHT)
