# SPDX-License-Identifier: MIT
"""Synthetic microrobot scenes: robots with two LEDs each, seen from below, with ground-truth poses."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Robot:
    cx: float
    cy: float
    radius: float
    omega: float      # rad per frame along a circle
    phase: float = 0.0
    spacing: float = 20.0

    def pose(self, t: float) -> tuple[float, float, float]:
        a = self.omega * t + self.phase
        return self.cx + self.radius * math.cos(a), self.cy + self.radius * math.sin(a), a + math.pi / 2

    def leds(self, t: float) -> list[tuple[float, float]]:
        x, y, phi = self.pose(t)
        d = self.spacing / 2
        return [(x - d * math.cos(phi), y - d * math.sin(phi)), (x + d * math.cos(phi), y + d * math.sin(phi))]


def default_robots(width: int, height: int, n: int = 3) -> list[Robot]:
    out = []
    for i in range(n):
        out.append(Robot(cx=width * (i + 1) / (n + 1), cy=height / 2 + (-1) ** i * height / 8,
                         radius=min(width / (2 * n + 2), height / 4) * 0.5, omega=0.02 * (1 + 0.3 * i) * (-1) ** i,
                         phase=i))
    return out


def render(robots: list[Robot], t: float, width: int, height: int, sigma: float = 1.5, peak: float = 230.0,
           noise: float = 2.0, seed: int = 0) -> np.ndarray:
    """Gaussian LED spots on a dark plate with a little read noise (8-bit)."""
    rng = np.random.default_rng(seed)
    img = rng.normal(10.0, noise, (height, width))
    yy, xx = np.mgrid[0:height, 0:width]
    for r in robots:
        for x, y in r.leds(t):
            img += peak * np.exp(-((xx - x) ** 2 + (yy - y) ** 2) / (2 * sigma**2))
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)
