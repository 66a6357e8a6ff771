# SPDX-License-Identifier: MIT
"""Seeded image generators for the test corpora (see docs/corpora.md)."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np

SALT_PEPPER_SIZES: tuple[tuple[int, int], ...] = (
    (126, 128), (255, 256), (510, 512), (1023, 1024), (2046, 2048), (126, 1024))


@dataclass
class Scene:
    """A generated image, the threshold it is meant for, and ground truth where known."""

    name: str
    image: np.ndarray
    threshold: int
    truth: list[tuple[float, float]] = field(default_factory=list)  # spot centres (x, y)


def random_objects(seed: int, width: int = 1023, height: int = 1024,
                   n_min: int = 500, n_max: int = 5000) -> Scene:
    """Thesis-style scene: filled ellipses, semi-axes 2..30 px, random rotation and grey level."""
    rng = np.random.default_rng(seed)
    scale = (width * height) / (1023 * 1024)
    lo, hi = max(1, int(n_min * scale)), max(2, int(n_max * scale))
    n = int(rng.integers(lo, hi + 1))
    img = np.zeros((height, width), np.uint8)
    for _ in range(n):
        cx, cy = int(rng.integers(0, width)), int(rng.integers(0, height))
        ax, ay = int(rng.integers(2, 31)), int(rng.integers(2, 31))
        angle = float(rng.uniform(0, 180))
        grey = int(rng.integers(16, 256))
        cv2.ellipse(img, (cx, cy), (ax, ay), angle, 0, 360, grey, thickness=-1)
    return Scene(f"objects-{width}x{height}-s{seed}", img, int(rng.integers(1, 128)))


def salt_pepper(seed: int, width: int = 1023, height: int = 1024) -> Scene:
    """Uniform random pixels 0..255 with a random threshold (thesis table 3.4)."""
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, size=(height, width), dtype=np.uint8)
    return Scene(f"noise-{width}x{height}-s{seed}", img, int(rng.integers(0, 256)))


def led_scene(seed: int, width: int = 255, height: int = 256, spots: int = 6,
              sigma: float = 2.5, noise: float = 4.0, centres: list[tuple[float, float]] | None = None) -> Scene:
    """Gaussian LED spots on a noisy dark background; truth holds the spot centres."""
    rng = np.random.default_rng(seed)
    if centres is None:
        centres = []
        margin = 4 * sigma + 2
        while len(centres) < spots:
            c = (float(rng.uniform(margin, width - margin)), float(rng.uniform(margin, height - margin)))
            if all((c[0] - d[0]) ** 2 + (c[1] - d[1]) ** 2 > (8 * sigma) ** 2 for d in centres):
                centres.append(c)
    yy, xx = np.mgrid[0:height, 0:width].astype(np.float64)
    img = 12.0 + rng.normal(0.0, noise, size=(height, width))
    for cx, cy in centres:
        img += 230.0 * np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * sigma * sigma))
    return Scene(f"leds-{width}x{height}-s{seed}", np.clip(np.rint(img), 0, 255).astype(np.uint8),
                 60, list(centres))


# ---------------------------------------------------------------- adversarial shapes
def _canvas(w: int, h: int) -> np.ndarray:
    return np.zeros((h, w), np.uint8)


def u_shapes(w: int = 64, h: int = 48) -> np.ndarray:
    img = _canvas(w, h)
    x = 1
    while x + 7 < w:
        img[2:h - 2, x] = img[2:h - 2, x + 5] = 200
        img[h - 3, x:x + 6] = 200
        x += 9
    return img


def comb(w: int = 64, h: int = 40, pitch: int = 3) -> np.ndarray:
    img = _canvas(w, h)
    img[1:h - 2, 0:w:pitch] = 180
    img[h - 2, :] = 180
    return img


def spiral(w: int = 61, h: int = 61) -> np.ndarray:
    """Nested rings 3 px apart, each cut open and bridged to the next: one long spiral-like region."""
    img = _canvas(w, h)
    k = 0
    while 3 * k + 4 < min(w, h) - 3 * k:
        x0, y0, x1, y1 = 3 * k, 3 * k, w - 1 - 3 * k, h - 1 - 3 * k
        img[y0, x0:x1 + 1] = img[y1, x0:x1 + 1] = 255
        img[y0:y1 + 1, x0] = img[y0:y1 + 1, x1] = 255
        img[y0, x0 + 1:x0 + 3] = 0          # cut the ring open (2 px, the closing cannot bridge it)
        if 3 * (k + 1) + 4 < min(w, h) - 3 * (k + 1):
            img[y0:y0 + 4, x0 + 3] = 255     # bridge down to the next ring
        k += 1
    return img


def staircase(w: int = 60, h: int = 60, step: int = 1) -> np.ndarray:
    img = _canvas(w, h)
    for k in range(0, w + h, 4):
        for y in range(h):
            x = k - y // step
            if 0 <= x < w:
                img[y, x] = 220
    return img


def ladder(w: int = 60, h: int = 64) -> np.ndarray:
    """Rails tied together one by one from the bottom: many late joins of finished labels."""
    img = _canvas(w, h)
    rails = list(range(1, w - 1, 4))
    for i, x in enumerate(rails):
        top = 1 + (i * 5) % (h // 2)
        img[top:h - 1 - i, x] = 200
    for i in range(len(rails) - 1):
        y = h - 2 - i
        img[y, rails[i]:rails[i + 1] + 1] = 200
    return img


def blocks(w: int = 64, h: int = 64) -> np.ndarray:
    """2x2 blocks with 2-px gaps: the largest possible number of regions."""
    img = _canvas(w, h)
    for y in range(0, h, 4):
        for x in range(0, w, 4):
            img[y:y + 2, x:x + 2] = 255
    return img


def one_pixel_gaps(w: int = 62, h: int = 20) -> np.ndarray:
    """Patterns that only the horizontal closing connects, plus some it must not connect."""
    img = _canvas(w, h)
    img[1, 0:w:2] = 150          # dotted line: one region through the closing
    img[3, 0:w:3] = 150          # 2-px gaps: stays separate
    img[5:9, 10] = img[5:9, 12] = 150  # two bars 1 px apart
    img[11, 5] = img[12, 6] = img[11, 7] = 150  # diagonal touch
    img[14:18, 30] = 150
    img[14:18, 32] = 150
    img[15, 31] = 3  # a background pixel with value below threshold between them
    return img


def checker(w: int = 33, h: int = 32) -> np.ndarray:
    yy, xx = np.mgrid[0:h, 0:w]
    return np.where((xx + yy) % 2 == 0, 255, 0).astype(np.uint8)


def border_regions(w: int = 50, h: int = 40) -> np.ndarray:
    img = _canvas(w, h)
    img[0, :] = 90
    img[:, w - 1] = 120
    img[h - 1, 3:w - 3] = 200
    img[5:h - 5, 0] = 70
    return img


ADVERSARIAL: dict[str, Callable[[], np.ndarray]] = {
    "u_shapes": u_shapes,
    "comb": comb,
    "spiral": spiral,
    "staircase": staircase,
    "staircase2": lambda: staircase(61, 50, 2),
    "ladder": ladder,
    "blocks": blocks,
    "one_pixel_gaps": one_pixel_gaps,
    "checker": checker,
    "full_white": lambda: np.full((20, 31), 255, np.uint8),
    "full_black": lambda: np.zeros((20, 31), np.uint8),
    "one_row": lambda: np.array([[0, 9, 9, 0, 9, 0, 0, 9, 0, 9, 9, 9, 0, 0]], np.uint8) * 20,
    "one_column": lambda: (np.array([[1, 1, 0, 1, 0, 0, 1, 1, 1, 0, 1]], np.uint8).T * 200),
    "width_1": lambda: np.array([[200], [0], [200]], np.uint8),
    "width_2": lambda: np.array([[200, 0], [0, 200], [200, 200]], np.uint8),
    "width_4": lambda: comb(4, 9, 2),
    "width_5": lambda: comb(5, 9, 2),
    "border_regions": border_regions,
}


def adversarial(name: str) -> Scene:
    if name not in ADVERSARIAL:
        raise KeyError(f"unknown adversarial image {name!r}; known: {', '.join(sorted(ADVERSARIAL))}")
    return Scene(f"adv-{name}", ADVERSARIAL[name](), 10)


CLASSES = ("objects", "noise", "adversarial", "leds")


def generate(kind: str, seed: int = 0, width: int | None = None, height: int | None = None,
             name: str | None = None) -> list[Scene]:
    """Scenes of one corpus class (adversarial: every shape, or the one given by name)."""
    size = {} if width is None else {"width": width}
    if height is not None:
        size["height"] = height
    if kind == "objects":
        return [random_objects(seed, **size)]
    if kind == "noise":
        return [salt_pepper(seed, **size)]
    if kind == "leds":
        return [led_scene(seed, **size)]
    if kind == "adversarial":
        names = [name] if name else sorted(ADVERSARIAL)
        return [adversarial(n) for n in names]
    raise KeyError(f"unknown image class {kind!r}; known: {', '.join(CLASSES)}")


def test_pattern(frame: int, width: int = 255, height: int = 256, spots: int = 4, size: int = 6) -> Scene:
    """The frames of the PL's built-in test-pattern generator (pl/rtl/video/bt_test_pattern.vhd)."""
    img = np.zeros((height, width), np.uint8)
    truth = []
    for k in range(spots):
        x = (11 + 37 * k + 3 * frame) % (width - size)
        y = (7 + 23 * k + 2 * frame) % (height - size)
        img[y:y + size, x:x + size] = 250
        truth.append((x + (size - 1) / 2, y + (size - 1) / 2))
    return Scene(f"pattern-{width}x{height}-f{frame}", img, 128, truth)
