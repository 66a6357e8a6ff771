# SPDX-License-Identifier: MIT
"""The C tracker (bt_track) on synthetic robot scenes, and the distortion correction against numpy."""
import itertools
import math

import numpy as np
import pytest
from blobtrack.board import clib

ffi, lib = clib.ffi_lib()
W, H, SPACING = 752, 480, 20.0


class Scene:
    """Robots with two LEDs each; positions as functions of time; optional LED dropouts."""

    def __init__(self, paths, sizes=None):
        self.paths, self.sizes = paths, sizes or [(10, 10)] * len(paths)
        self.dropout: dict[tuple[int, int], int] = {}  # (robot, frame) -> LED index missing

    def truth(self, i, t):
        return self.paths[i](t)  # x, y, phi

    def leds(self, t, frame):
        pts = []
        for i in range(len(self.paths)):
            x, y, phi = self.truth(i, t)
            for k, s in ((0, -1), (1, 1)):
                if self.dropout.get((i, frame)) == k:
                    continue
                px, py = x + s * SPACING / 2 * math.cos(phi), y + s * SPACING / 2 * math.sin(phi)
                if 0 <= px < W and 0 <= py < H:
                    pts.append((px, py, self.sizes[i][k]))
        return pts


def tracker(robots, **kw):
    cfg = ffi.new("bt_track_config *", {"robots": robots, "spacing_min": 15, "spacing_max": 25, "lost_limit": 3,
                                        "roi_half": 40, "width": W, "height": H, "size_ratio": kw.get("ratio", 0)})
    t = ffi.new("bt_tracker *")
    assert lib.bt_track_init(t, cfg) == 0
    return t


def run(t, scene, frames, dt=1.0, on_frame=None):
    """Each frame covers the window the tracker asked for; the points inside it (the IP's ROI) go in."""
    out = ffi.new("bt_track_out *")
    w = ffi.new("bt_window *")
    log = []
    for f in range(frames):
        if on_frame:
            on_frame(f, t)
        lib.bt_track_window(t, w)
        pts = [p for p in scene.leds(f * dt, f) if w.x0 <= p[0] <= w.x1 and w.y0 <= p[1] <= w.y1]
        arr = ffi.new("bt_track_point[]", [{"x": x, "y": y, "size": s} for x, y, s in pts] or 1)
        assert lib.bt_track_frame(t, w, arr, len(pts), out) == 0
        for k in range(out.n_poses):
            p = out.pose[k]
            log.append({"frame": f, "robot": p.robot, "x": p.x, "y": p.y, "phi": p.phi, "status": p.status, "counter": p.counter,
                            "window": w.target, "t": f * dt})
    return log


def identity(log, scene):
    """The ground-truth robot each tracker id follows (from its first pose), checked on every good pose."""
    ids = {}
    for e in log:
        if e["status"] & 1:  # lost: a repeated last pose
            continue
        d = [math.hypot(e["x"] - scene.truth(i, e["t"])[0], e["y"] - scene.truth(i, e["t"])[1])
             for i in range(len(scene.paths))]
        best = int(np.argmin(d))
        ids.setdefault(e["robot"], best)
        assert ids[e["robot"]] == best, f"robot {e['robot']} jumped to ground truth {best} at frame {e['frame']}"
        assert d[best] < 1e-6
    return ids


def circle(cx, cy, r, w, phase=0.0):
    return lambda t: (cx + r * math.cos(w * t + phase), cy + r * math.sin(w * t + phase), w * t + phase + math.pi / 2)


def line(x0, y0, vx, vy):
    return lambda t: (x0 + vx * t, y0 + vy * t, math.atan2(vy, vx))


def test_three_robots_initialise_then_round_robin_at_f_roi_over_c_r():
    scene = Scene([circle(200, 200, 60, 0.01), circle(500, 250, 80, -0.008), line(100, 400, 0.5, -0.1)])
    t = tracker(3)
    log = run(t, scene, 301)
    assert [e["robot"] for e in log[:3]] == [0, 1, 2] and all(e["status"] == 2 for e in log[:3])  # the full frame
    fast = log[3:]
    assert [e["robot"] for e in fast] == [0, 1, 2] * 100  # one ROI per frame, round robin: f_ROI / c_r each
    assert all(e["status"] == 0 and e["window"] == e["robot"] for e in fast)
    assert sorted(identity(log, scene).values()) == [0, 1, 2]
    # counters count each robot's messages
    assert [e["counter"] for e in log if e["robot"] == 1][:5] == [0, 1, 2, 3, 4]
    assert t.reinits == 0


def test_identities_stay_through_a_close_crossing():
    # two robots on lines that cross at (376, 240) at t = 100, their LEDs within 30 px for a while
    scene = Scene([line(176, 240, 2.0, 0.0), line(376, 40, 0.0, 2.0), circle(600, 100, 30, 0.02)])
    log = run(tracker(3), scene, 200)  # (both have left the image by frame 220)
    ids = identity(log, scene)
    assert sorted(ids.values()) == [0, 1, 2]
    # the close pass did happen (their midpoints meet), and nobody was lost on the way
    d = [math.dist(scene.truth(0, f)[:2], scene.truth(1, f)[:2]) for f in range(200)]
    assert min(d) < 5 and not any(e["status"] & 1 for e in log)


def test_led_dropout_is_flagged_then_the_robot_continues():
    scene = Scene([circle(200, 200, 60, 0.01), circle(500, 250, 80, -0.008)])
    for f in (22, 24):  # robot 1's ROI frames (after the initialisation frame 0: robot 0 odd, robot 1 even)
        scene.dropout[(1, f)] = 1
    t = tracker(2)
    log = run(t, scene, 60)
    lost = [(e["frame"], e["robot"]) for e in log if e["status"] & 1]
    assert lost == [(22, 1), (24, 1)]  # two misses, below lost_limit: no re-initialisation
    assert t.reinits == 0 and log[-1]["status"] == 0
    identity(log, scene)


def test_a_robot_leaving_triggers_reinitialisation_and_is_found_again():
    out_and_back = lambda t: (700 + 1.5 * t, 300, 0.0) if t < 60 else (790 - 1.5 * (t - 60), 300, math.pi)
    scene = Scene([circle(200, 200, 60, 0.01), circle(400, 250, 50, -0.01), out_and_back])
    t = tracker(3)
    reinit_at = {}

    def command(f, tr):  # a "reinit" command once the robot is back in view
        if f == 150:
            lib.bt_track_reinit(tr)
            reinit_at["f"] = f

    log = run(t, scene, 220, on_frame=command)
    lost = [e for e in log if e["robot"] == 2 and e["status"] & 1]
    assert lost, "the robot leaving the image must be reported lost"
    assert t.reinits >= 2  # the loss, then the command
    ids = identity(log, scene)
    assert sorted(ids.values()) == [0, 1, 2] and ids[0] != ids[1]
    back = [e for e in log if e["robot"] == 2 and e["frame"] > 150 and not e["status"] & 1]
    assert back and ids[2] == 2


def test_angle_is_continuous_while_turning_and_led_size_fixes_360_degrees():
    spin = lambda t: (300, 200, 0.05 * t)
    log = run(tracker(1), Scene([spin]), 400)
    phis = [e["phi"] for e in log]
    steps = [abs(math.remainder(b - a, 2 * math.pi)) for a, b in itertools.pairwise(phis)]
    assert max(steps) < math.pi / 2  # never a flip by pi
    # with LEDs of different sizes the larger one is first: the angle is the true one, every time
    log = run(tracker(1, ratio=1.5), Scene([spin], sizes=[(20, 10)]), 400)
    for e in log:
        true = 0.05 * e["t"] + math.pi  # from the larger LED (index 0, at -spacing/2) to the smaller one
        assert abs(math.remainder(e["phi"] - (true + math.pi), 2 * math.pi)) < 1e-9


def test_unpaired_regions_are_reported_not_guessed():
    scene = Scene([circle(200, 200, 60, 0.01)])
    out = ffi.new("bt_track_out *")
    t = tracker(2)
    w = ffi.new("bt_window *")
    lib.bt_track_window(t, w)
    pts = [*scene.leds(0, 0), (600, 100, 5), (30, 400, 5)]  # two lone regions far apart
    arr = ffi.new("bt_track_point[]", [{"x": x, "y": y, "size": s} for x, y, s in pts])
    lib.bt_track_frame(t, w, arr, len(pts), out)
    assert out.n_poses == 1 and out.unpaired == 2
    assert {(out.unpaired_at[i].x, out.unpaired_at[i].y) for i in range(2)} == {(600, 100), (30, 400)}


def test_roi_size_follows_speed_and_update_rate():
    # spacing 20 px, 3 robots at f_ROI = 205 Hz (thesis), 2000 px/s: 10 + 2000 * 3 / 205 + 2 px
    assert lib.bt_track_roi_half(20, 2000, 205, 3, 2) == math.ceil(10 + 2000 * 3 / 205 + 2)


def test_bad_configuration_is_refused():
    cfg = ffi.new("bt_track_config *", {"robots": 17, "spacing_min": 1, "spacing_max": 2, "lost_limit": 1,
                                        "roi_half": 4, "width": 10, "height": 10})
    assert lib.bt_track_init(ffi.new("bt_tracker *"), cfg) == -1


def undistort_numpy(p, c, k):
    """Thesis eq. 5.8 written with numpy: p_u = (p_d - c)(1 + k r_d^2) + c."""
    d = p - c
    return d * (1 + k * np.sum(d * d, axis=1, keepdims=True)) + c


@pytest.mark.parametrize("k", [0.0, 1e-7, -3e-7, 1e-5])
def test_distortion_correction_is_equation_5_8(k):
    rng = np.random.default_rng(1)
    pts = rng.uniform(0, [2592, 1944], (500, 2))
    c = np.array([1296.5, 971.25])
    o = ffi.new("bt_optics *", {"cx": c[0], "cy": c[1], "k": k, "pitch_um": 2.2})
    xu, yu = ffi.new("double *"), ffi.new("double *")
    got = []
    for x, y in pts:
        lib.bt_optics_undistort(o, x, y, xu, yu)
        got.append((xu[0], yu[0]))
    assert np.allclose(got, undistort_numpy(pts, c, k), rtol=0, atol=1e-9)
    assert lib.bt_optics_um(o, 100.0) == pytest.approx(220.0)


def test_the_instruction_benchmark_runs_and_counts():
    """`blobtrack bench` prints these numbers; here only that the counting works (no timing)."""
    from blobtrack.verify.bench import lib_instructions

    r = lib_instructions(robots=2, frames=50)
    assert r["calls"]["frames"] == 50 and r["calls"]["poses"] >= 50
    assert r["region"] > 100 and r["undistort"] > 0 and r["track_frame"] > 100


def test_a_window_asked_for_before_the_last_initialisation_is_stale():
    """A camera that takes windows with a latency (an image sensor, docs/camera.md) delivers frames read with
    windows the tracker asked for before it (re-)initialised: such a frame emits nothing (BT_TRACK_STALE,
    -3), whatever its regions; the windows asked for after the initialisation are used."""
    cfg = ffi.new("bt_track_config *", {"robots": 1, "spacing_min": 5, "spacing_max": 20, "lost_limit": 3,
                                        "roi_half": 20, "width": 200, "height": 200, "size_ratio": 0})
    t, out = ffi.new("bt_tracker *"), ffi.new("bt_track_out *")
    assert lib.bt_track_init(t, cfg) == 0
    first, again = ffi.new("bt_window *"), ffi.new("bt_window *")
    lib.bt_track_window(t, first)  # the full frame
    lib.bt_track_window(t, again)  # asked for again before any frame arrived (in flight)
    pts = ffi.new("bt_track_point[]", [{"x": 100, "y": 100, "size": 5}, {"x": 110, "y": 100, "size": 5}])
    assert lib.bt_track_frame(t, first, pts, 2, out) == 0 and out.n_poses == 1  # initialises
    fast = ffi.new("bt_window *")
    lib.bt_track_window(t, fast)
    assert fast.target == 0
    assert lib.bt_track_frame(t, again, pts, 2, out) == -3 and out.n_poses == 0 and t.stale == 1
    assert t.reinits == 0  # not taken as a second initialisation
    assert lib.bt_track_frame(t, fast, pts, 2, out) == 0 and out.n_poses == 1 and not out.pose[0].status & 1


def test_round_robin_stays_even_when_windows_are_read_a_frame_late():
    """An image sensor reads the window asked for after frame f - 2 in frame f (it latches at a frame's
    end, bt_sensor.h): the round robin goes on from the robot asked for last, not from the robot of the
    frame just handled, so each robot is still read every third frame (f_ROI / c_r, no jitter) instead of
    two frames in a row and then none for four."""
    scene = Scene([circle(200, 200, 60, 0.003), circle(500, 250, 80, -0.002), line(100, 400, 0.1, -0.02)])
    t, out = tracker(3), ffi.new("bt_track_out *")
    asked = []
    targets = []
    for f in range(62):
        w = ffi.new("bt_window *")
        lib.bt_track_window(t, w)
        asked.append(w)
        used = asked[max(0, f - 1)]  # asked[j]: asked after frame j - 1, read in frame j + 1
        pts = [p for p in scene.leds(f, f) if used.x0 <= p[0] <= used.x1 and used.y0 <= p[1] <= used.y1]
        arr = ffi.new("bt_track_point[]", [{"x": x, "y": y, "size": s} for x, y, s in pts] or 1)
        rc = lib.bt_track_frame(t, used, arr, len(pts), out)
        targets.append(used.target if rc == 0 else None)
        assert rc in (0, -3) and all(not out.pose[k].status & 1 for k in range(out.n_poses))
    assert targets[:2] == [-1, None]  # the full frame, then the start's window again: stale
    fast = targets[3:]
    assert fast == [fast[0], (fast[0] + 1) % 3, (fast[0] + 2) % 3] * 19 + fast[:2]
