# SPDX-License-Identifier: MIT
"""The golden model against an independent OpenCV labelling, on every corpus class."""
import numpy as np
import pytest
from blobtrack.images import (
    ADVERSARIAL,
    adversarial,
    led_scene,
    random_objects,
    salt_pepper,
)
from blobtrack.model import raw_regions

from tests.conftest import assert_same_regions
from tests.model.opencv_reference import opencv_regions


def check(image, threshold, weight="value"):
    got = raw_regions(image, threshold, weight)
    want = opencv_regions(image, threshold, weight)
    assert_same_regions(got, want, f"threshold {threshold} weight {weight}")
    return got


@pytest.mark.parametrize("seed", [1, 2])
def test_random_objects_1023x1024_match_opencv(seed):
    sc = random_objects(seed)
    regions = check(sc.image, sc.threshold, "offset")
    assert len(regions) >= 10


@pytest.mark.parametrize("size", [(126, 128), (255, 256), (510, 512), (1023, 1024), (126, 1024)])
def test_salt_pepper_match_opencv(size):
    sc = salt_pepper(size[0] * 7 + size[1], *size)
    check(sc.image, sc.threshold)
    check(sc.image, 128, "offset")


def test_salt_pepper_2046x2048_match_opencv():
    sc = salt_pepper(99, 2046, 2048)
    check(sc.image, sc.threshold, "offset")


@pytest.mark.parametrize("name", sorted(ADVERSARIAL))
@pytest.mark.parametrize("weight", ["value", "offset"])
def test_adversarial_match_opencv(name, weight):
    sc = adversarial(name)
    check(sc.image, sc.threshold, weight)


def test_led_scene_matches_opencv_and_finds_every_spot():
    sc = led_scene(3, 255, 256, spots=7)
    regions = check(sc.image, sc.threshold, "offset")
    assert len(regions) == 7


def test_threshold_extremes():
    img = np.random.default_rng(5).integers(0, 256, (40, 41), dtype=np.uint8)
    assert len(check(img, 0)) == 1  # everything is foreground
    check(img, 255)
