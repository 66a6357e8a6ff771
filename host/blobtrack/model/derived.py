# SPDX-License-Identifier: MIT
"""Derived (floating-point) features computed from the raw integer features."""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Derived:
    cog: tuple[float, float]
    wcog: tuple[float, float] | None
    cov: tuple[float, float, float]  # cxx, cyy, cxy (n-1 denominator)
    angle: float  # principal axis, radians, in (-pi/2, pi/2]
    eigenvalues: tuple[float, float]  # major >= minor
    aspect_ratio: float  # sqrt(major/minor), inf for a line
    octagon: list[tuple[float, float]]
    octagon_area: float


def derive(r: dict) -> Derived:
    n = r["count"]
    cx, cy = r["sum_x"] / n, r["sum_y"] / n
    wcog = (r["sum_wx"] / r["sum_w"], r["sum_wy"] / r["sum_w"]) if r["sum_w"] > 0 else None
    if n > 1:
        cxx = (r["sum_xx"] - r["sum_x"] * r["sum_x"] / n) / (n - 1)
        cyy = (r["sum_yy"] - r["sum_y"] * r["sum_y"] / n) / (n - 1)
        cxy = (r["sum_xy"] - r["sum_x"] * r["sum_y"] / n) / (n - 1)
    else:
        cxx = cyy = cxy = 0.0
    angle = 0.5 * math.atan2(2.0 * cxy, cxx - cyy)
    mean, diff = (cxx + cyy) / 2.0, math.hypot((cxx - cyy) / 2.0, cxy)
    l1, l2 = mean + diff, max(mean - diff, 0.0)
    aspect = math.sqrt(l1 / l2) if l2 > 0 else (math.inf if l1 > 0 else 1.0)
    octagon = bounding_octagon(r)
    return Derived((cx, cy), wcog, (cxx, cyy, cxy), angle, (l1, l2), aspect, octagon, polygon_area(octagon))


def bounding_octagon(r: dict) -> list[tuple[float, float]]:
    """Bounding box clipped by the 45-degree rectangle (pixel-centre coordinates)."""
    poly = [(r["min_x"], r["min_y"]), (r["max_x"], r["min_y"]), (r["max_x"], r["max_y"]), (r["min_x"], r["max_y"])]
    poly = [(float(x), float(y)) for x, y in poly]
    # half-planes a*x + b*y <= c
    planes = [(-1, -1, -r["min_xpy"]), (1, 1, r["max_xpy"]), (-1, 1, -r["min_xmy"]), (1, -1, r["max_xmy"])]
    for a, b, c in planes:
        poly = _clip(poly, a, b, c)
    out: list[tuple[float, float]] = []
    for p in poly:
        if not out or (abs(out[-1][0] - p[0]) > 1e-9 or abs(out[-1][1] - p[1]) > 1e-9):
            out.append(p)
    if len(out) > 1 and abs(out[0][0] - out[-1][0]) < 1e-9 and abs(out[0][1] - out[-1][1]) < 1e-9:
        out.pop()
    return out


def _clip(poly, a, b, c):
    out = []
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        dp, dq = a * p[0] + b * p[1] - c, a * q[0] + b * q[1] - c
        if dp <= 0:
            out.append(p)
        if (dp < 0 < dq) or (dq < 0 < dp):
            t = dp / (dp - dq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def polygon_area(poly: list[tuple[float, float]]) -> float:
    s = 0.0
    for i, (x0, y0) in enumerate(poly):
        x1, y1 = poly[(i + 1) % len(poly)]
        s += x0 * y1 - x1 * y0
    return abs(s) / 2.0
