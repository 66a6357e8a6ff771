# SPDX-License-Identifier: MIT
"""The command line: every command has --help, bad input gives one line and a non-zero exit."""
import json
import subprocess
import sys

import numpy as np
import pytest
from blobtrack.cli import main
from blobtrack.images import write_pgm
from blobtrack.model import Config, run_frame
from click.testing import CliRunner

from tests.conftest import assert_same_regions

COMMANDS = [[], ["images"], ["images", "generate"], ["model"], ["model", "run"], ["rtl"], ["rtl", "run"], ["demo"]]


@pytest.mark.parametrize("cmd", COMMANDS, ids=lambda c: " ".join(c) or "top")
def test_every_command_has_help(cmd):
    res = CliRunner().invoke(main, cmd + ["--help"])
    assert res.exit_code == 0 and "Usage:" in res.output


def test_console_script_is_installed():
    out = subprocess.run([sys.executable, "-m", "blobtrack.cli", "--version"], check=False, capture_output=True, text=True)
    assert out.returncode == 0 and "blobtrack" in out.stdout


def test_generate_then_model_run_writes_schema(tmp_path):
    r = CliRunner().invoke(main, ["images", "generate", "noise", "--width", "30", "--height", "20",
                                  "--seed", "3", "--count", "2", "--out", str(tmp_path)])
    assert r.exit_code == 0, r.output
    files = sorted(tmp_path.glob("*.pgm"))
    assert len(files) == 2
    out = tmp_path / "o.json"
    r = CliRunner().invoke(main, ["model", "run", *map(str, files), "-t", "100", "--weight", "offset",
                                  "--min-count", "2", "--roi", "0,0,15,19", "--json", str(out)])
    assert r.exit_code == 0, r.output
    data = json.loads(out.read_text())
    assert [f["image"] for f in data["frames"]] == [str(f) for f in files]
    from blobtrack.images import read_pgm
    for f in data["frames"]:
        assert (f["width"], f["height"], f["threshold"]) == (30, 20, 100)
        want = run_frame(read_pgm(f["image"]), Config(100, "offset", 2, None, (0, 0, 15, 19)))
        assert_same_regions(f["regions"], want.regions)
        assert f["status"]["dropped_by_filter"] == want.dropped


def test_model_run_prints_table(tmp_path):
    img = np.zeros((5, 6), np.uint8)
    img[1:3, 1:3] = 200
    write_pgm(tmp_path / "a.pgm", img)
    r = CliRunner().invoke(main, ["model", "run", str(tmp_path / "a.pgm")])
    assert r.exit_code == 0 and "1 regions" in r.output and "1.500" in r.output


@pytest.mark.parametrize("args,msg", [
    (["model", "run", "nope.pgm"], "cannot read"),
    (["model", "run", "IMG", "-t", "300"], "300"),
    (["model", "run", "IMG", "--roi", "1,2,3"], "x0,y0,x1,y1"),
    (["model", "run", "IMG", "--roi", "a,b,c,d"], "four integers"),
    (["model", "run", "IMG", "--roi", "5,0,2,3"], "x0 <= x1"),
    (["model", "run", "IMG", "--min-count", "5", "--max-count", "2"], "max_count"),
    (["model", "run", "BAD"], "not a binary PGM"),
    (["model", "run"], "Missing argument"),
    (["images", "generate", "bogus"], "bogus"),
])
def test_bad_input_gives_one_line_and_nonzero_exit(tmp_path, args, msg):
    write_pgm(tmp_path / "ok.pgm", np.zeros((2, 2), np.uint8))
    (tmp_path / "bad.pgm").write_text("hello")
    args = [str(tmp_path / "ok.pgm") if a == "IMG" else str(tmp_path / "bad.pgm") if a == "BAD" else a for a in args]
    res = subprocess.run([sys.executable, "-m", "blobtrack.cli", *args], check=False, capture_output=True, text=True,
                         cwd=tmp_path)
    assert res.returncode != 0
    assert msg in res.stderr
    assert "Traceback" not in res.stderr


def test_demo_prints_region_table_against_truth():
    res = subprocess.run([sys.executable, "-m", "blobtrack.cli", "demo", "--regions", "--frames", "1"], check=False,
                         capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr
    assert "truth_x" in res.stdout and "worst weighted-centre error" in res.stdout
    worst = float(res.stdout.strip().split()[-2])
    assert worst < 0.5


def test_rtl_run_gives_the_same_json_as_model_run(tmp_path):
    from blobtrack.images import adversarial, salt_pepper
    write_pgm(tmp_path / "a.pgm", salt_pepper(2, 40, 30).image)
    write_pgm(tmp_path / "b.pgm", adversarial("ladder").image)
    files = [str(tmp_path / "a.pgm"), str(tmp_path / "b.pgm")]
    common = ["-t", "90", "--weight", "offset", "--min-count", "2"]
    r1 = CliRunner().invoke(main, ["model", "run", *files, *common, "--json", str(tmp_path / "m.json")])
    r2 = CliRunner().invoke(main, ["rtl", "run", "--engine", "ghdl", *files, *common, "--stall-prob", "0.1",
                                   "--json", str(tmp_path / "r.json")])
    assert r1.exit_code == 0 and r2.exit_code == 0, r2.output
    m = json.loads((tmp_path / "m.json").read_text())["frames"]
    r = json.loads((tmp_path / "r.json").read_text())["frames"]
    for fm, fr in zip(m, r):
        assert (fm["image"], fm["width"], fm["height"]) == (fr["image"], fr["width"], fr["height"])
        assert_same_regions(fr["regions"], fm["regions"], fm["image"])
        assert fr["status"]["regions"] == fm["status"]["regions"]
        assert fr["status"]["dropped_by_filter"] == fm["status"]["dropped_by_filter"]
        assert fr["status"]["overflow"] is False


def test_demo_runs_the_whole_system_and_prints_its_summary(tmp_path):
    """The camera is the register-level MT9V034 on the firmware's I2C bus (docs/camera.md); the summary
    shows the sensor's f_ROI for its 98 x 98 windows ((98 + 4) x 690 + 4 clocks at 26.66 MHz: 378.8 Hz)."""
    res = subprocess.run([sys.executable, "-m", "blobtrack.cli", "demo", "--frames", "40", "--html",
                          "--out", str(tmp_path)], check=False, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    out = res.stdout
    assert "readout window) -> netlist of bt_axi_blob over AXI4-Lite -> firmware application -> CAN (virtual)" in out
    assert "40 of 40 on CAN" in out and "3 of 3 tracked; identities stable: True" in out
    assert "lost updates         0 (counter gaps), 0 flagged lost" in out
    f_roi = float(out.split("f_ROI")[1].split()[0])
    assert abs(f_roi - 378.8) < 4, out
    err = float(out.split("pose error")[1].split("max")[1].split()[0])
    assert err < 0.5
    for name in ("trajectories.png", "errors.png", "intervals.png", "report.html"):
        assert (tmp_path / name).stat().st_size > 1000 and f"wrote {tmp_path / name}" in out
    page = (tmp_path / "report.html").read_text()
    assert "pose error" in page and 'src="trajectories.png"' in page


def test_demo_with_a_camera_whose_window_cannot_be_set(tmp_path):
    """--fixed-camera: whole frames at the core's rate (1 + 480 x (251 + 8) + 200 clocks), the IP's ROI
    filter selects one robot's window a frame, so each of the three robots is updated every third frame."""
    res = subprocess.run([sys.executable, "-m", "blobtrack.cli", "demo", "--fixed-camera", "--frames", "12",
                          "--no-plots", "--out", str(tmp_path)], check=False, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    out = res.stdout
    assert "12 of 12 on CAN" in out and "3 of 3 tracked" in out and "f_ROI" not in out
    assert "lost updates         0 (counter gaps)" in out
    robot = out.split("robot 0 updates")[1].split("\n")[0]
    assert "interval 3735.6 us, jitter (std) 0.00 us" in robot, robot  # 3 x 124,521 clocks at 100 MHz




@pytest.mark.parametrize("cmd", [["stress", "--width", "126", "--height", "32", "--engine", "ghdl"],
                                 ["campaign", "--frames", "1", "--sizes", "126x128", "--objects", "0",
                                  "--search", "0"]], ids=["stress", "campaign"])
def test_one_copy_with_the_thesis_timing_is_a_usage_error(cmd, tmp_path):
    res = CliRunner().invoke(main, [*cmd, "--no-ds-rd-reg", "--one-copy"])
    assert res.exit_code == 2 and "--one-copy needs --ds-rd-reg" in res.output


@pytest.mark.parametrize("width, extra, hblank", [(96, [], 8), (96, ["--one-copy"], 8), (96, ["--two-copies"], 40)],
                         ids=["default", "one-copy", "two-copies"])
def test_stress_guarantee_takes_the_build_s_own_blanking(width, extra, hblank):
    # 96 wide (32 beats): the default build's guarantee is max(ceil(0.15 * 32 / 0.85), 8) = max(6, 8) = 8
    # clocks (its per-row need at narrow rows; from 126 wide on the ZedBoard's 15 % alone); the two-copy
    # build's 55 % idle, ceil(0.55 * 32 / 0.45) = 40 (docs/pl/core.md, "Throughput")
    res = CliRunner().invoke(main, ["stress", "--width", str(width), "--height", "16", "--family", "bricks",
                                    "--guarantee", *extra])
    assert res.exit_code == 0, res.output
    assert f"{hblank} clocks of line blanking" in res.output, res.output
