# SPDX-License-Identifier: MIT
"""The host tools (blobtrack config / listen / plot) against the QEMU firmware over pyserial's
socket:// (as against the board's USB-UART), against the digital twin's CAN bus from other
processes (python-can's udp_multicast), and their error paths with distinct exit codes."""
import json
import os
import random
import socket
import subprocess
import sys
import threading
import time

import can
import pytest
from blobtrack.board.links import Exit
from blobtrack.cli import main
from blobtrack.flows import firmware
from blobtrack.model import Config
from blobtrack.twin.scene import default_robots, render
from blobtrack.verify import qemu
from click.testing import CliRunner

W, H, FRAMES = 320, 192, 40


def cli(*args, env=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "blobtrack.cli", *args], capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, **(env or {})}, check=False)


@pytest.fixture(scope="module")
def elfs():
    return firmware.build()


def test_every_host_tool_has_help():
    for args in (["config", "--help"], ["config", "set", "--help"], ["config", "save", "--help"], ["listen", "--help"],
                 ["plot", "--help"], ["demo", "--help"]):
        r = CliRunner().invoke(main, args)
        assert r.exit_code == 0 and "Usage:" in r.output, args


def test_config_and_listen_over_the_uart_of_the_qemu_firmware(elfs, tmp_path):
    images = [render(default_robots(W, H, 3), t, W, H, seed=t) for t in range(FRAMES)]
    replay = tmp_path / "scene.rpl"
    regions = qemu.write_replay(replay, images, Config(threshold=100), period_us=100000)
    want = {(p["robot"], p["counter"]): p for p in qemu.expected_poses(regions, W, H)}
    with qemu.boot(elfs["qemu"], replay, icount=False, connect=False) as url:  # real time: 100 ms a frame
        # the first console line (listen's resynchronisation) starts the replay, a frame every 100 ms
        r = cli("listen", "--uart", url, "--count", "12", "--format", "jsonl", "--timeout", "10")
        assert r.returncode == 0, r.stderr
        got = [json.loads(ln) for ln in r.stdout.splitlines()]
        assert len(got) == 12
        for g in got:  # the host build's pose with the same robot and counter; the console prints 2 decimals
            w = want[(g["robot"], g["counter"])]
            assert (g["lost"], g["initialising"]) == (w["lost"], w["initialising"])
            assert abs(g["x_um"] - w["x_um"]) <= 0.005 + 1e-9 and abs(g["y_um"] - w["y_um"]) <= 0.005 + 1e-9
        assert "robot 0: 4 updates, 0 lost" in r.stderr
        r = cli("config", "--uart", url, "get", "threshold")
        assert (r.returncode, r.stdout) == (0, "threshold 128\n"), r.stderr
        r = cli("config", "--uart", url, "set", "roi", "10", "20", "300", "180")
        assert (r.returncode, r.stdout) == (0, "roi 10 20 300 180\n"), r.stderr
        r = cli("config", "--uart", url, "set", "threshold", "300")
        assert r.returncode == Exit.REFUSED and "ERR 2" in r.stderr
        r = cli("config", "--uart", url, "status")
        assert r.returncode == 0 and "uart_errors 0" in r.stdout and "console_errors 1" in r.stdout
        saved = tmp_path / "tracker.cfg"
        assert cli("config", "--uart", url, "save", str(saved)).returncode == 0
        lines = saved.read_text().splitlines()
        assert "set roi 10 20 300 180" in lines and len([ln for ln in lines if ln.startswith("set ")]) == 17  # every parameter (docs/protocol.md)
        assert cli("config", "--uart", url, "set", "roi", "0", "0", "319", "191").returncode == 0
        r = cli("config", "--uart", url, "load", str(saved))
        assert r.returncode == 0, r.stderr
        assert cli("config", "--uart", url, "get", "roi").stdout == "roi 10 20 300 180\n"
        bad = tmp_path / "bad.cfg"
        bad.write_text("set threshold 100\nfrobnicate\n")
        r = cli("config", "--uart", url, "load", str(bad))
        assert r.returncode == 2 and "line 2" in r.stderr  # checked before anything is sent
        assert cli("config", "--uart", url, "get", "threshold").stdout == "threshold 128\n"


def test_a_wrong_port_and_a_silent_device_have_their_own_exit_codes():
    r = cli("config", "--uart", "/dev/ttyNONEXISTENT", "get")
    assert r.returncode == Exit.PORT and "serial port" in r.stderr
    with socket.socket() as srv:  # a device that never answers
        srv.bind(("127.0.0.1", 0))
        srv.listen(1)
        port = srv.getsockname()[1]
        r = cli("config", "--uart", f"socket://127.0.0.1:{port}", "--timeout", "0.5", "get")
    assert r.returncode == Exit.TIMEOUT and "no answer" in r.stderr
    r = cli("config", "--can", "nosuchinterface", "get")
    assert r.returncode == Exit.INTERFACE and "nosuchinterface" in r.stderr
    r = cli("config", "--uart", "socket://127.0.0.1:1", "--can", "virtual", "get")
    assert r.returncode == 2  # a broken command line
    r = cli("listen", "--can", "virtual", "--record", "x.mp3")
    assert r.returncode == 2 and ".asc" in r.stderr


def test_listen_reports_a_frame_the_dbc_does_not_describe():
    channel = f"bad-{random.random()}"

    def send():
        time.sleep(0.5)
        with can.Bus(interface="virtual", channel=channel) as bus:
            bus.send(can.Message(arbitration_id=0x100, data=b"\x01\x02\x03", is_extended_id=False))
    threading.Thread(target=send, daemon=True).start()
    r = CliRunner().invoke(main, ["listen", "--can", "virtual", "--channel", channel, "--duration", "5"])
    assert r.exit_code == Exit.DBC and "not a pose of the DBC" in r.output


@pytest.fixture(scope="module")
def twin_bus():
    """The demo on udp_multicast in another process; yields its multicast group once it answers."""
    group = f"239.74.{random.randint(1, 254)}.{random.randint(1, 254)}"
    proc = subprocess.Popen([sys.executable, "-m", "blobtrack.cli", "demo", "--can", "udp_multicast", "--channel",
                             group, "--frames", "200000", "--no-plots"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        for _ in range(300):  # the first run builds the model
            if cli("config", "--can", "udp_multicast", "--channel", group, "--timeout", "0.5", "get",
                   "threshold").returncode == 0:
                break
            assert proc.poll() is None, "the demo stopped"
        else:
            pytest.fail("the twin did not answer on its bus")
        yield group
    finally:
        proc.kill()
        proc.wait(timeout=30)


def test_listen_and_config_on_the_twins_bus_from_other_processes(twin_bus, tmp_path):
    # the twin answers between frames, and a full 752 x 480 sensor frame (after a parameter that restarts
    # the tracker) is about 3 s of wall time (docs/twin.md): a longer timeout than a board needs
    can_args = ["--can", "udp_multicast", "--channel", twin_bus, "--timeout", "15"]
    rec = tmp_path / "poses.log"
    r = cli("listen", *can_args, "--count", "90", "--format", "csv", "--record", str(rec))
    assert r.returncode == 0, r.stderr
    rows = r.stdout.splitlines()
    assert rows[0].startswith("time,robot,x_um") and len(rows) == 91
    assert {int(row.split(",")[1]) for row in rows[1:]} == {0, 1, 2}
    # the DBC's resolution, as text: x and y in 0.25 um steps (2 places), the angle in 0.1 degree steps
    for row in rows[1:]:
        _, _, x, y, angle, *_ = row.split(",")
        assert len(x.split(".")[1]) == 2 and len(y.split(".")[1]) == 2 and len(angle.split(".")[1]) == 1, row
        assert float(x) * 4 == round(float(x) * 4)
    assert all(f"robot {i}: " in r.stderr and "0 lost (counter gaps)" in r.stderr for i in range(3))
    # parameters over CAN, also from python-can's environment variables instead of options
    env = {"CAN_INTERFACE": "udp_multicast", "CAN_CHANNEL": twin_bus}
    r = cli("config", "--timeout", "15", "set", "threshold", "100", env=env)
    assert (r.returncode, r.stdout) == (0, "threshold 100\n"), r.stderr
    assert cli("config", *can_args, "get", "threshold").stdout == "threshold 100\n"
    r = cli("config", *can_args, "set", "max_count", "4000000000")  # an integer parameter: exact
    assert r.stdout == "max_count 4000000000\n"
    r = cli("config", *can_args, "set", "distortion_k", "1.5e-7")
    assert r.returncode == 0 and r.stdout == "distortion_k 1.5e-07\n"
    r = cli("config", *can_args, "set", "led_spacing", "30", "40")  # min above the old max: the other order
    assert r.stdout == "led_spacing 30 40\n", r.stderr
    assert cli("config", *can_args, "set", "led_spacing", "14", "26").returncode == 0
    r = cli("config", *can_args, "set", "robots", "40")
    assert r.returncode == Exit.REFUSED and "out of range" in r.stderr
    r = cli("config", *can_args, "status")
    assert r.returncode == 0 and "link_unknown 0" in r.stdout and "tracker_can_state 1" in r.stdout and "frame_flags 0" in r.stdout
    r = cli("config", *can_args, "get")
    assert len(r.stdout.splitlines()) == 17 and "max_count 4000000000" in r.stdout
    # the recording opens in python-can and in blobtrack plot
    assert sum(1 for _ in can.LogReader(str(rec))) >= 90
    r = cli("plot", str(rec), "--out", str(tmp_path / "plot"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "plot" / "trajectories.png").stat().st_size > 1000
    assert (tmp_path / "plot" / "intervals.png").stat().st_size > 1000


def test_a_socketcand_client_joins_the_twins_bus():
    proc = subprocess.Popen([sys.executable, "-m", "blobtrack.cli", "demo", "--frames", "200000", "--no-plots",
                             "--socketcand", "0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        line = ""
        for _ in range(5):
            if (line := proc.stdout.readline()).startswith("socketcand server on 127.0.0.1:"):
                break
        assert line.startswith("socketcand server on 127.0.0.1:"), line
        port = int(line.split(":")[1].split()[0])
        # python-can's own socketcand client
        with can.Bus(interface="socketcand", host="127.0.0.1", port=port, channel="can0") as bus:
            ids = set()
            deadline = time.monotonic() + 120  # the first run builds the model
            while not (0x120 in ids and any(0x100 <= i < 0x110 for i in ids)) and time.monotonic() < deadline:
                m = bus.recv(timeout=1.0)
                if m is not None:
                    ids.add(m.arbitration_id)
            assert 0x120 in ids and any(0x100 <= i < 0x110 for i in ids), ids  # frame status and poses
            get = bytes([11, 0, 0])  # PARAM_GET threshold, value 0
            bus.send(can.Message(arbitration_id=0x080, data=get, is_extended_id=False))
            deadline = time.monotonic() + 10
            reply = None
            while reply is None and time.monotonic() < deadline:
                m = bus.recv(timeout=1.0)
                if m is not None and m.arbitration_id == 0x082:
                    reply = bytes(m.data)
            assert reply is not None and reply[0] == 11 and reply[1] == 0
            assert int.from_bytes(reply[4:8], "little") == 128  # threshold, an integer parameter
    finally:
        proc.kill()
        proc.wait(timeout=30)
