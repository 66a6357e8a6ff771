# SPDX-License-Identifier: MIT
"""The twin end to end (blobtrack.twin.demo), the board's code path: robots -> the register-level
MT9V034 (pl/sim/sensor) whose readout window the firmware sets through the sensor driver over the
model I2C bus -> netlist -> firmware application -> python-can bus -> host node, against the scene's
ground truth; a command from another bus node taking effect on the next frame; the same poses from
the GHDL simulation of the RTL as from the Verilator netlist; the closed loop of eq. 5.10; the
twin's idle stretches advanced at once give the very clocks and bytes of simulating every clock.

Tolerance (docs/twin.md): a pose is the mean of two LED centres; each centre's error is the bias of
a thresholded, pixel-sampled Gaussian spot (sigma 1.5 px, up to about 0.15 px with the subpixel
phase) plus noise (read and shot noise: about 0.01 px); the mean stays below 0.15 px, every pose
below 0.4 px."""
import math
import statistics

import pytest
from blobtrack.model import Config
from blobtrack.rtl import run_ghdl
from blobtrack.rtl.ghdl import CameraTiming as CoreTiming
from blobtrack.rtl.ghdl import CoreSize
from blobtrack.twin.demo import SENSORS, DemoConfig, evaluate, run
from blobtrack.verify import qemu

# one worker runs the module: its module-scoped fixture (the demo) is computed once, not on each worker
pytestmark = pytest.mark.xdist_group("twin_demo")

FRAMES, CMD_AT, BACK_AT = 240, 160, 170
MIN_COUNT_HIGH = bytes([2]) + (1000).to_bytes(4, "little")  # COMMAND 2: min_count 1000, above any LED spot
MIN_COUNT_BACK = bytes([2]) + (1).to_bytes(4, "little")
PIXCLK = 26_660_000  # MTV-8


@pytest.fixture(scope="module")
def demo():
    cfg = DemoConfig(frames=FRAMES, scene="mixed", can_commands=[(CMD_AT, 0x080, MIN_COUNT_HIGH),
                                                                 (BACK_AT, 0x080, MIN_COUNT_BACK)])
    res = run(cfg)
    return res, evaluate(res)


def test_poses_on_the_bus_match_the_ground_truth(demo):
    res, ev = demo
    assert len(res.status) == FRAMES and res.bus_errors == 0
    assert any(line.startswith("camera: MT9V034") for line in res.console)  # the sensor driver found it
    before = [r for r in res.poses if r.frame < CMD_AT and not r.pose.lost]
    # the first frame has the sensor's reset exposure (not tracked), the second initialises (three
    # poses), the third is the start's full window still in the sensor's pipeline (stale for the
    # tracker: no pose), then one pose a fast-tracking frame
    assert len(before) == 3 + (CMD_AT - 3)
    errs = []
    pitch = SENSORS[res.cfg.sensor][2]
    for r in before:
        t = res.frames[r.frame].t
        truth = res.scene.robots[res.truth[r.pose.robot]].pose(t)
        errs.append(math.dist(truth[:2], (r.pose.x_um / pitch, r.pose.y_um / pitch)))
        assert r.pose.corrected
    assert statistics.fmean(errs) < 0.15 and max(errs) < 0.4, (statistics.fmean(errs), max(errs))
    # without correction the lens would move them by more than the tolerance: the correction works
    assert max(ev["distortion"]) > 1.0


def test_identities_stay_through_the_crossing_and_no_update_is_lost(demo):
    res, ev = demo
    assert sorted(res.truth) == [0, 1, 2] and sorted(res.truth.values()) == [0, 1, 2]
    assert ev["swaps"] == 0  # no pose is nearer another robot than its own, also while robots 1 and 2 pass
    # robots 1 and 2 pass within 34 px (the fast-tracking window is 98 px): they did meet
    t_meet = min(res.frames[:CMD_AT], key=lambda f: math.dist(res.scene.robots[1].pose(f.t)[:2],
                                                              res.scene.robots[2].pose(f.t)[:2])).t
    assert math.dist(res.scene.robots[1].pose(t_meet)[:2], res.scene.robots[2].pose(t_meet)[:2]) < 40
    assert ev["lost"] == 0  # counter gaps


def test_the_sensor_reads_aligned_windows_at_its_own_frame_time(demo):
    """MTV-5: the tracker's 97 x 97 window read as 98 x 98 (even origin and size); MTV-6/MTV-8: the frame
    time of such a window, (98 + 4) rows x 690 clocks (the minimum row time) + 4 at 26.66 MHz, and of the
    full frame, (480 + 4) x (752 + 61) + 4, are what the twin streamed (within the rounding of its beats
    to 100 MHz clocks)."""
    res, ev = demo
    w, h, _ = SENSORS[res.cfg.sensor]
    assert res.frames[0].window == res.frames[1].window == res.frames[2].window == (0, 0, w - 1, h - 1)
    sizes = {(f.window[2] - f.window[0] + 1, f.window[3] - f.window[1] + 1) for f in res.frames[3:CMD_AT]}
    assert sizes == {(98, 98)}
    assert all(f.window[0] % 2 == 0 and f.window[1] % 2 == 0 for f in res.frames)
    want = ((98 + 4) * 690 + 4) / PIXCLK * 100e6
    fast = ev["fast_clocks"][:CMD_AT - 4]
    assert fast and all(math.isclose(c, want, rel_tol=0.01) for c in fast), (want, fast[:5])
    full = ((480 + 4) * (752 + 61) + 4) / PIXCLK * 100e6
    assert math.isclose(ev["full_clocks"][0], full, rel_tol=0.01), (full, ev["full_clocks"][:2])
    # most of a small window's frame is blanking: the twin advanced it at once
    assert res.skipped > 0.5 * res.clocks


def test_each_frame_is_integrated_with_the_exposure_the_sensor_latched(demo):
    """MTV-7/MTV-9: the shutter is whole rows of the row time and a write of it is integrated with from
    the frame after the next frame end. The first frame still has the reset's 480 rows (R0x0B), the
    second the firmware's default 1000 us (33 rows of the full frame's 813 clocks), then the demo's 50 us:
    2 rows of the full frame (61.0 us), then of a 98-wide window's 690 clocks (51.8 us)."""
    res, _ = demo
    full_row, fast_row = (752 + 61) / PIXCLK, 690 / PIXCLK
    assert math.isclose(res.frames[0].exposure_s, 480 * full_row, abs_tol=1e-9)  # the twin reports ns
    assert math.isclose(res.frames[1].exposure_s, round(1000e-6 / full_row) * full_row, abs_tol=1e-9)
    assert math.isclose(res.frames[2].exposure_s, 2 * full_row, abs_tol=1e-9)
    assert all(math.isclose(f.exposure_s, 2 * fast_row, abs_tol=1e-9) for f in res.frames[3:CMD_AT])


def test_a_command_from_another_node_takes_effect_on_the_next_frame(demo):
    res, _ = demo
    assert [(k, r) for k, r in res.replies] == [(CMD_AT, {"reply_cmd": 2, "result": 0, "value": 1000}),
                                                (BACK_AT, {"reply_cmd": 2, "result": 0, "value": 1})]
    regions = {s["frame"]: s["regions"] for s in res.status}
    assert regions[CMD_AT - 1] >= 2 and all(regions[k] == 0 for k in range(CMD_AT, BACK_AT))
    # min_count back: the robots are found again on a full frame and tracked to the end
    lost = [r for r in res.poses if r.pose.lost]
    assert lost and all(CMD_AT <= r.frame < BACK_AT + 4 for r in lost)
    assert any(r.pose.initialising for r in res.poses if r.frame >= BACK_AT)
    assert {r.pose.robot for r in res.poses if r.frame > FRAMES - 10} == {0, 1, 2}


def test_ghdl_and_verilator_give_the_same_poses():
    """A short run's windows through the GHDL simulation of the core (the RTL, its hazard checks on),
    its regions through the host build of the C library with the sensor's pipeline (a window read two
    frames after the frame it was asked for after): the poses the Verilator twin put on CAN. The first
    frame (the sensor's reset exposure, not tracked) and the third (the start's full window still in the
    sensor's pipeline, stale for the tracker: BT_TRACK_STALE) give no pose whatever their regions: GHDL
    skips them, the replay gets none (two 752 x 480 frames less)."""
    cfg = DemoConfig(frames=12, scene="mixed", keep_images=True)
    res = run(cfg)
    w, h, pitch = SENSORS[cfg.sensor]
    assert res.frames[2].window == (0, 0, w - 1, h - 1) and not any(r.frame in (0, 2) for r in res.poses)
    ghdl = run_ghdl([res.images[1], *res.images[3:]], Config(threshold=128), CoreTiming(hblank=8, vblank=200),
                    size=CoreSize(w, h, labels=w // 2, join_depth=w // 8))
    ghdl.insert(0, None)
    ghdl.insert(2, None)
    assert [f.status["regions"] for f in ghdl if f] == [s["regions"] for i, s in enumerate(res.status) if i not in (0, 2)]
    scene = res.scene
    asked: list = []
    want = qemu.expected_poses([f.regions if f else [] for f in ghdl], w, h, windows=asked,
                               sensor_origins=[f.window[:2] for f in res.frames], settings={
        "robots": cfg.robots, "pixel_pitch": pitch, "distortion_k": cfg.k,
        "distortion_c": (scene.lens.cx, scene.lens.cy),
        "led_spacing": (min(r.spacing for r in scene.robots) * 0.7, max(r.spacing for r in scene.robots) * 1.3)})
    # each frame was read with the aligned window that covers the one the tracker asked for two frames before
    for a, f in zip(asked, res.frames, strict=True):
        assert f.window[0] <= a[0] <= a[2] <= f.window[2] and f.window[1] <= a[1] <= a[3] <= f.window[3], (a, f)
        assert f.window[2] - f.window[0] <= a[2] - a[0] + 2
    got = [(r.frame, r.pose) for r in res.poses]
    assert len(got) == len(want) > 10
    for (frame, p), q in zip(got, want):
        assert (frame, p.robot, p.counter, p.lost, p.initialising) == (q["frame"], q["robot"], q["counter"],
                                                                        bool(q["lost"]), bool(q["initialising"]))
        assert abs(p.x_um - q["x_um"]) <= 0.125 + 1e-9 and abs(p.y_um - q["y_um"]) <= 0.125 + 1e-9  # 0.25 um LSB
        assert abs((p.angle - q["angle"] + 180) % 360 - 180) <= 0.05 + 1e-9


def test_idle_stretches_at_once_give_the_clocks_and_bytes_of_every_clock():
    """bt_twin.cpp step(): the same run simulated clock by clock (--exact) and with its idle stretches
    advanced at once put the same frames on CAN at the same clocks and read the same windows."""
    cfg = {"frames": 8, "scene": "mixed"}
    fast, exact = run(DemoConfig(**cfg)), run(DemoConfig(**cfg, exact=True))
    assert exact.skipped == 0 and fast.skipped > 0.2 * fast.clocks  # three full frames of 1.5 M clocks, then windows
    assert fast.clocks == exact.clocks
    assert [(f.window, f.clock) for f in fast.frames] == [(f.window, f.clock) for f in exact.frames]
    assert fast.status == exact.status and len(fast.status) == 8
    assert [(r.pose, r.clock) for r in fast.poses] == [(r.pose, r.clock) for r in exact.poses]
    assert fast.console == exact.console


def test_the_closed_loop_keeps_the_robots_on_their_squares():
    """Each robot is measured every 7.9 ms (three robots, a 98 x 98 window every 2.6 ms) and its pose
    arrives about 7.5 ms after the middle of its exposure. Eq. 5.10 adds the motion it commanded since
    then, but not the robot's drift (closed_loop.DrivenRobot: 36 px/s the controller does not know):
    36 px/s x 7.5 ms = 0.27 px of the trajectory error, whatever the speed (measured over 300 frames:
    mean 0.28 px at speed 0.1, 0.27 at 0.15, 0.29 at 0.25, 0.30 at 0.5). At the core-rate camera (a pose
    0.13 ms old) the same loop stayed under 0.2 px."""
    res = run(DemoConfig(frames=200, closed_loop=True, speed=0.4))
    ev = evaluate(res)
    assert ev["lost"] == 0 and res.closed_loop
    settled = [e for t, _, e in res.closed_loop if t > 0.1]
    # eq. 5.10 against a robot whose open loop moves 95 % of the command plus a drift: the drift's share
    assert statistics.fmean(settled) < 0.35 and max(settled) < 0.6, (statistics.fmean(settled), max(settled))
    # the robots did go round: each covered its square's edge length in x
    for rb in res.scene.robots:
        xs = [rb.pose(f.t)[0] for f in res.frames]
        assert max(xs) - min(xs) > 0.8 * 10 * 752 / 900
