# SPDX-License-Identifier: MIT
"""The twin with its camera as the register-level MT9V034 (pl/sim/sensor) on the firmware's camera I2C bus:
the board's code path (sensor probe, window, exposure and gain through the sensor driver, each transfer's
400 kHz time on the twin's clock, the window latched at each frame's end and used from the frame after
the one its write completed in) end to end against the scene's ground truth (docs/camera.md).

The demo's robots are made for the core's full rate (a 97 x 97 window in 35 us); the sensor reads one in
2.6 ms and its full frame in 15 ms, so the robots here move at 2 % of the demo's speed (about 100 pixels a
second: under a pixel between two updates of a robot)."""
import math
import statistics

import pytest
from blobtrack.twin.demo import SENSORS, DemoConfig, evaluate, run
from blobtrack.twin.system import CameraTiming

FRAMES = 26
PIXCLK = 26_660_000  # MTV-8


@pytest.fixture(scope="module")
def sensor_demo():
    res = run(DemoConfig(frames=FRAMES, scene="mixed", speed=0.02, camera=CameraTiming(sensor="mt9v034")))
    return res, evaluate(res)


def test_poses_from_sensor_windows_match_the_ground_truth_and_none_is_lost(sensor_demo):
    res, ev = sensor_demo
    assert len(res.status) == FRAMES and res.bus_errors == 0
    assert ev["lost"] == 0 and ev["swaps"] == 0
    good = [r for r in res.poses if not r.pose.lost and not r.pose.initialising]
    # one robot a fast frame (after the start frame and the stale full frame still in the sensor's pipeline)
    assert len(good) == FRAMES - 2 and {r.pose.robot for r in good} == {0, 1, 2}
    assert statistics.fmean(ev["err"]) < 0.15 and max(ev["err"]) < 0.4, (statistics.fmean(ev["err"]), max(ev["err"]))
    assert any(line.startswith("camera: MT9V034") for line in res.console)


def test_the_sensor_reads_aligned_windows_at_its_own_frame_time(sensor_demo):
    """MTV-5: the tracker's 97 x 97 window read as 98 x 98 (even origin and size); MTV-6/MTV-8: the frame
    time of such a window, (98 + 4) rows x 690 clocks (the minimum row time) + 4 at 26.66 MHz, is what the
    twin streamed (within the rounding of its beats to 100 MHz clocks)."""
    res, ev = sensor_demo
    w, h, _ = SENSORS[res.cfg.sensor]
    assert res.frames[0].window == (0, 0, w - 1, h - 1)
    sizes = {(f.window[2] - f.window[0] + 1, f.window[3] - f.window[1] + 1) for f in res.frames[3:]}
    assert sizes == {(98, 98)}
    assert all(f.window[0] % 2 == 0 and f.window[1] % 2 == 0 for f in res.frames)
    want = ((98 + 4) * 690 + 4) / PIXCLK * 100e6
    fast = ev["fast_clocks"][3:]
    assert fast and all(math.isclose(c, want, rel_tol=0.01) for c in fast), (want, fast[:5])
    full = ((480 + 4) * (752 + 61) + 4) / PIXCLK * 100e6
    assert math.isclose(ev["full_clocks"][0], full, rel_tol=0.01), (full, ev["full_clocks"][:2])
