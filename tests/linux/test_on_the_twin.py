# SPDX-License-Identifier: MIT
"""libblobuio's simulation backend: the digital twin (bt_twin --serve) as the UIO device. blobtrackd
runs the firmware's application on it and publishes UDP datagrams: exactly the CAN frames the
twin's built-in application sends for the same frames. The Python binding reads registers with
their hardware semantics (reset values, clamping, W1C, the result stream) through the netlist."""
import socket
import subprocess
import threading

import cantools
import pytest
from blobtrack import regs
from blobtrack.board.uio import Uio, UioError
from blobtrack.twin.scene import default_robots, render
from blobtrack.twin.system import CameraTiming, Twin
from blobtrack.workspace import ROOT, build_dir

DBC = cantools.database.load_file(str(ROOT / "ps_baremetal/lib/proto/blobtrack.dbc"))
W, H, FRAMES = 752, 480, 8
TIMING = CameraTiming()  # blobtrackd's platform has no camera window: the IP's ROI selects


def frames():
    robots = default_robots(W, H, 3)
    return [render(robots, k, W, H, seed=k) for k in range(FRAMES)]


@pytest.fixture(scope="module")
def daemon_build():
    out = build_dir() / "linux"
    subprocess.run(["make", "-s", "-C", str(ROOT / "linux_driver"), f"OUT={out}"], check=True, capture_output=True)
    return out / "native/blobtrackd"


def test_blobtrackd_on_the_twin_sends_what_the_firmware_sends(daemon_build, tmp_path):
    images = frames()
    with Twin(camera=TIMING) as ref:  # the built-in application: the firmware's reference
        for img in images:
            ref.capture(img)
        ref.run(3000)
        want = list(ref.can)
    sock = tmp_path / "twin.sock"
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.bind(("127.0.0.1", 0))
    udp.settimeout(10)
    port = udp.getsockname()[1]
    with Twin(camera=TIMING, serve=sock) as twin:
        proc = subprocess.Popen([str(daemon_build), "--sim", str(sock), "--udp", f"127.0.0.1:{port}", "--console",
                                 str(tmp_path / "console.sock")], stderr=subprocess.PIPE, text=True)
        try:
            for _ in range(200):  # the daemon has configured the IP and enabled its interrupt
                if "running" in (line := proc.stderr.readline()) or proc.poll() is not None:
                    break
            assert proc.poll() is None, line
            for img in images:
                twin.capture(img)
            twin.run(3000)
            got = []
            while len(got) < len(want):
                data, _ = udp.recvfrom(64)
                assert len(data) == 13
                got.append((int.from_bytes(data[:4], "little"), bytes(data[5:5 + data[4]])))
            assert got == want and twin.bus_errors == 0
            status = [DBC.decode_message(i, d) for i, d in got if i == 0x120]
            assert [s["frame"] for s in status] == list(range(FRAMES))
            assert status[0]["regions"] == 6 and all(s["regions"] == 2 for s in status[1:])
        finally:
            proc.terminate()
            assert proc.wait(timeout=10) == 0


def test_python_binding_on_the_twin_register_semantics_and_the_result_stream(tmp_path):
    sock = tmp_path / "twin.sock"
    with Twin(camera=TIMING, serve=sock) as twin:
        got: list = []
        with Uio(sim=sock) as dev:
            assert dev.read("id") == regs.IP_ID and dev.read("threshold") == 128  # reset value
            dev.write("threshold", 0x1FF)
            assert dev.read("threshold") == 0xFF  # only the field's 8 bits exist
            dev.write("max_count", 50)
            dev.write("min_count", 80)
            assert dev.read("min_count") == 50  # clamped to max_count by the IP
            dev.write("max_count", 0xFFFFFFFF)
            dev.write("min_count", 1)
            dev.write("threshold", 100)
            dev.write("control", 1 | 2)  # enable, irq_region

            def handler():
                while len([k for k, _ in got if k == "frame"]) < 2:
                    try:
                        dev.wait(5000)
                    except UioError:
                        return
                    got.extend(dev.items())
                    dev.irq_enable()

            t = threading.Thread(target=handler)
            t.start()
            robots = default_robots(W, H, 3)
            for k in range(2):
                twin.capture(render(robots, k, W, H, seed=k))
            twin.run(3000)
            t.join(timeout=30)
            assert not t.is_alive()
            assert dev.events >= 2 and dev.missed == 0
            assert dev.read("frame_counter") == 2
            assert regs.field(dev.read("irq_status"), "irq_status", "frame_done") == 1  # sticky
            dev.write("irq_status", 1 << regs.REGISTERS["irq_status"]["fields"]["frame_done"][0])  # write 1 to clear
            assert regs.field(dev.read("irq_status"), "irq_status", "frame_done") == 0
        kinds = [k for k, _ in got]
        assert kinds == ["region"] * 6 + ["frame"] + ["region"] * 6 + ["frame"]
        frame_word = regs.REGION_FRAME_WORD
        assert [w[frame_word] for k, w in got if k == "region"] == [0] * 6 + [1] * 6
        assert all(w[0] >= 5 for k, w in got if k == "region")  # LED spots of several pixels
    with pytest.raises(UioError) as e:
        Uio(sim=tmp_path / "nothing.sock")
    assert e.value.name == "no_device"
