# SPDX-License-Identifier: MIT
"""Synthetic microrobot scenes: robots with two infrared LEDs each on a glass plate, seen from below
through a lens with barrel distortion, with ground-truth poses at every instant.

Coordinates are undistorted plate pixels (the pixel pitch turns them into micrometres); a pose is
(x, y, phi) with phi the direction from the first LED to the second. Trajectories take the time in
seconds (the older circle scenes of the firmware tests count in frames: any unit works, a
trajectory only sees numbers)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


class Trajectory(Protocol):
    def pose(self, t: float) -> tuple[float, float, float]: ...


@dataclass(frozen=True)
class Circle:
    cx: float
    cy: float
    radius: float
    omega: float          # rad per time unit
    phase: float = 0.0

    def pose(self, t: float) -> tuple[float, float, float]:
        a = self.omega * t + self.phase
        return self.cx + self.radius * math.cos(a), self.cy + self.radius * math.sin(a), a + math.pi / 2


@dataclass(frozen=True)
class Square:
    """The benchmark of thesis figure 5.16: the edges of a square without rotating, each edge in
    edge_s seconds, stop_s seconds of standstill at each corner."""
    x0: float
    y0: float
    edge: float = 10.0
    edge_s: float = 0.35
    stop_s: float = 0.05
    phi: float = 0.0

    @property
    def period(self) -> float:
        return 4 * (self.edge_s + self.stop_s)

    def pose(self, t: float) -> tuple[float, float, float]:
        corners = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
        t = t % self.period
        i = int(t // (self.edge_s + self.stop_s))
        u = min(1.0, (t - i * (self.edge_s + self.stop_s)) / self.edge_s)
        (ax, ay), (bx, by) = corners[i], corners[i + 1]
        return (self.x0 + self.edge * (ax + u * (bx - ax)), self.y0 + self.edge * (ay + u * (by - ay)), self.phi)


@dataclass(frozen=True)
class Line:
    """Back and forth between two points (a triangle wave), facing along the line."""
    x0: float
    y0: float
    x1: float
    y1: float
    period_s: float
    phase: float = 0.0    # fraction of a period

    def pose(self, t: float) -> tuple[float, float, float]:
        u = (t / self.period_s + self.phase) % 1.0
        u = 2 * u if u < 0.5 else 2 - 2 * u
        return (self.x0 + u * (self.x1 - self.x0), self.y0 + u * (self.y1 - self.y0),
                math.atan2(self.y1 - self.y0, self.x1 - self.x0))


@dataclass(frozen=True)
class RandomWalk:
    """A smooth random path: a sum of random sinusoids (deterministic for a seed), speed px/s."""
    cx: float
    cy: float
    reach: float
    speed: float
    seed: int = 0

    def _terms(self) -> np.ndarray:
        rng = np.random.default_rng(self.seed)
        w = rng.uniform(0.3, 1.0, (3, 4)) * self.speed / self.reach  # rad/s, one row each of x, y, phi
        return np.stack([w, rng.uniform(0, 2 * math.pi, (3, 4)), rng.uniform(0.2, 0.5, (3, 4))])

    def pose(self, t: float) -> tuple[float, float, float]:
        w, p, a = self._terms()
        v = (a * np.sin(w * t + p)).sum(axis=1)
        return self.cx + self.reach * float(v[0]) / 1.4, self.cy + self.reach * float(v[1]) / 1.4, float(v[2]) * 2


@dataclass
class Robot:
    path: Trajectory
    spacing: float = 20.0     # pixels between the two LEDs

    def pose(self, t: float) -> tuple[float, float, float]:
        return self.path.pose(t)

    def leds(self, t: float) -> list[tuple[float, float]]:
        x, y, phi = self.pose(t)
        d = self.spacing / 2
        return [(x - d * math.cos(phi), y - d * math.sin(phi)), (x + d * math.cos(phi), y + d * math.sin(phi))]


@dataclass(frozen=True)
class Lens:
    """Barrel distortion of thesis eq. 5.6: r_u = r_d (1 + k r_d^2) about the centre (cx, cy)."""
    k: float = 0.0
    cx: float = 376.0
    cy: float = 240.0

    def distort(self, xu: float, yu: float) -> tuple[float, float]:
        """The sensor pixel that shows plate pixel (xu, yu): r_d solved from eq. 5.6 by Newton."""
        dx, dy = xu - self.cx, yu - self.cy
        ru = math.hypot(dx, dy)
        if self.k == 0 or ru == 0:
            return xu, yu
        rd = ru
        for _ in range(30):
            step = (rd * (1 + self.k * rd * rd) - ru) / (1 + 3 * self.k * rd * rd)
            rd -= step
            if abs(step) < 1e-12:
                break
        return self.cx + dx * rd / ru, self.cy + dy * rd / ru


@dataclass
class Camera:
    """The sensor seen from the scene: size, exposure and noise (8-bit output)."""
    width: int = 752
    height: int = 480
    exposure_us: float = 100.0
    led_flux: float = 2.3         # DN per microsecond at an LED's centre (peak = flux x exposure)
    sigma: float = 1.5            # LED spot radius (Gaussian), pixels
    background: float = 10.0      # DN
    read_noise: float = 2.0       # DN
    gain_e: float = 0.0           # electrons per DN for shot noise (0: none)


@dataclass
class Scene:
    robots: list[Robot]
    camera: Camera = field(default_factory=Camera)
    lens: Lens = field(default_factory=Lens)

    def exposure_time(self, readout_start_s: float, exposure_s: float | None = None) -> float:
        """The instant a frame shows: the middle of its exposure (default the camera's), which ends
        when readout starts (a global shutter)."""
        return readout_start_s - (exposure_s if exposure_s else self.camera.exposure_us * 1e-6) * 0.5

    def render(self, t: float, window: tuple[int, int, int, int] | None = None, seed: int = 0,
               exposure_s: float | None = None) -> np.ndarray:
        """The sensor's window (x0, y0, x1, y1 inclusive; default the whole sensor) at time t. With
        exposure_s the LEDs are integrated over [t - exposure/2, t + exposure/2] (motion blur), and
        their brightness is the flux times that exposure."""
        c = self.camera
        x0, y0, x1, y1 = window or (0, 0, c.width - 1, c.height - 1)
        rng = np.random.default_rng(seed)
        img = np.full((y1 - y0 + 1, x1 - x0 + 1), c.background)
        peak = c.led_flux * (exposure_s * 1e6 if exposure_s else c.exposure_us)
        steps = 1 if not exposure_s else 4
        times = [t] if steps == 1 else [t + exposure_s * ((i + 0.5) / steps - 0.5) for i in range(steps)]
        reach = math.ceil(5 * c.sigma)
        for r in self.robots:
            for tt in times:
                for xu, yu in r.leds(tt):
                    xd, yd = self.lens.distort(xu, yu)
                    lx, ly = xd - x0, yd - y0
                    ax, bx = max(0, int(lx) - reach), min(img.shape[1], int(lx) + reach + 2)
                    ay, by = max(0, int(ly) - reach), min(img.shape[0], int(ly) + reach + 2)
                    if ax >= bx or ay >= by:
                        continue
                    yy, xx = np.mgrid[ay:by, ax:bx]
                    img[ay:by, ax:bx] += peak / steps * np.exp(-((xx - lx) ** 2 + (yy - ly) ** 2) / (2 * c.sigma**2))
        if c.gain_e > 0:
            img = rng.poisson(np.maximum(img, 0) * c.gain_e) / c.gain_e
        img = img + rng.normal(0.0, c.read_noise, img.shape)
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def default_robots(width: int, height: int, n: int = 3) -> list[Robot]:
    """n robots on circles side by side (time in frames: 0.02 rad a frame and faster)."""
    return [Robot(Circle(cx=width * (i + 1) / (n + 1), cy=height / 2 + (-1) ** i * height / 8,
                         radius=min(width / (2 * n + 2), height / 4) * 0.5, omega=0.02 * (1 + 0.3 * i) * (-1) ** i,
                         phase=i)) for i in range(n)]


def render(robots: list[Robot], t: float, width: int, height: int, sigma: float = 1.5, peak: float = 230.0,
           noise: float = 2.0, seed: int = 0) -> np.ndarray:
    """A whole frame of Gaussian LED spots on a dark plate with read noise, no lens distortion."""
    cam = Camera(width, height, exposure_us=1.0, led_flux=peak, sigma=sigma, read_noise=noise)
    return Scene(robots, cam).render(t, seed=seed)
