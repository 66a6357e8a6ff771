# SPDX-License-Identifier: MIT
"""The twin's core (pl/verilator/bt_twin.cpp): the firmware application on the Verilator netlist of
bt_axi_blob, a 752 x 480 robot scene frame by frame; poses decoded from its CAN frames with the DBC
against the scene's ground truth; configuration over the console and over CAN."""
import math

import cantools
import pytest
from blobtrack.twin.scene import default_robots, render
from blobtrack.twin.system import CameraTiming, Twin
from blobtrack.workspace import ROOT

DBC = cantools.database.load_file(str(ROOT / "ps_baremetal/lib/proto/blobtrack.dbc"))
W, H, FRAMES, PITCH_UM = 752, 480, 13, 6.0


@pytest.fixture(scope="module")
def run():
    robots = default_robots(W, H, 3)
    with Twin(camera=CameraTiming()) as twin:
        boot = list(twin.console)
        for k in range(FRAMES):
            if k == FRAMES - 1:
                twin.uart("stream regions on")
                n_console = len(twin.console)
            twin.capture(render(robots, k, W, H, seed=k))
        twin.run(2000)
        before = [ln for ln in twin.console[n_console:] if ln.startswith("R ")]
        frames = list(twin.can)
        reply = twin.uart("get threshold")
        twin.can_send(0x080, DBC.encode_message("COMMAND", {"cmd": 1, "threshold": 90}))
        twin.can_send(0x080, bytes([8]))  # request status (a command without data)
        after_can = twin.can[len(frames):]
        console_after = twin.uart("get threshold")
        bad = twin.uart("set threshold 300")
        n_console = len(twin.console)
        twin.capture(render(robots, FRAMES, W, H, seed=FRAMES))
        twin.run(2000)
        after = [ln for ln in twin.console[n_console:] if ln.startswith("R ")]
        last = twin.can[len(frames) + len(after_can):]
        return {"robots": robots, "boot": boot, "can": frames, "reply": reply, "after_can": after_can,
                    "console_after": console_after, "bad": bad, "last": last, "bus_errors": twin.bus_errors,
                    "regions_before": before, "regions_after": after,
                    "clocks": twin.clocks}


def test_the_application_finds_the_ip_over_the_bus(run):
    assert run["boot"] == ["blobtrack 0.2.0 ready"] and run["bus_errors"] == 0
    assert run["reply"] == ["threshold 128", "OK"]


def test_poses_on_can_match_the_ground_truth(run):
    status = [DBC.decode_message(i, d) for i, d in run["can"] if i == 0x120]
    assert [s["frame"] for s in status] == list(range(FRAMES)) and not any(s["flags"] for s in status)
    assert status[0]["regions"] == 6 and all(s["regions"] == 2 for s in status[1:])  # the IP's ROI: one robot
    poses = [(i - 0x100, DBC.decode_message(i, d)) for i, d in run["can"] if 0x100 <= i < 0x110]
    assert [r for r, _ in poses] == [0, 1, 2] + [0, 1, 2] * ((FRAMES - 1) // 3)
    frame_of = [0, 0, 0, *range(1, FRAMES)]
    ids = {}
    for (robot, p), k in zip(poses, frame_of):
        x, y = p["x"] / PITCH_UM, p["y"] / PITCH_UM
        d = [math.hypot(x - r.pose(k)[0], y - r.pose(k)[1]) for r in run["robots"]]
        best = min(range(3), key=d.__getitem__)
        assert ids.setdefault(robot, best) == best, "identity changed"
        assert d[best] < 0.25, (robot, k, d[best])  # pixels: LED spots with read noise
        true_deg = math.degrees(run["robots"][best].pose(k)[2]) % 180  # two equal LEDs: modulo 180
        assert abs((p["angle"] % 180 - true_deg + 90) % 180 - 90) < 1.0
        assert not p["lost"]
    # no lost update: each robot's counter counts on
    for r in range(3):
        assert [p["counter"] for rr, p in poses if rr == r] == list(range(len([1 for rr, _ in poses if rr == r])))


def test_configuration_over_can_and_the_console(run):
    replies = [DBC.decode_message(i, d) for i, d in run["after_can"] if i == 0x081]
    assert replies == [{"reply_cmd": 1, "result": 0, "value": 90}, {"reply_cmd": 8, "result": 0, "value": 0}]
    ids = [i for i, _ in run["after_can"]]
    assert ids == [0x081, 0x081, 0x120, 0x121, 0x122]  # the status request: its reply, then the three status messages
    tracker = DBC.decode_message(0x121, run["after_can"][3][1])
    assert tracker["tx_dropped"] == 0 and tracker["can_state"] == 1 and tracker["can_up"] == 1  # the twin's bus
    link = DBC.decode_message(0x122, run["after_can"][4][1])
    assert link["unknown"] == 0 and link["console_dropped"] == 0
    assert run["console_after"] == ["threshold 90", "OK"]
    assert run["bad"][-1].startswith("ERR 2")
    # the next frame ran with the new threshold in the IP: the same LED spots have more pixels above 90
    status = [DBC.decode_message(i, d) for i, d in run["last"] if i == 0x120]
    assert status and status[0]["frame"] == FRAMES and status[0]["regions"] == 2
    count = lambda lines: sum(int(ln.split()[2]) for ln in lines) / len(lines)
    assert len(run["regions_before"]) == 2 and len(run["regions_after"]) == 2
    assert count(run["regions_after"]) > 1.3 * count(run["regions_before"])
