# SPDX-License-Identifier: MIT
"""Runs the cocotb tests of bt_zed_pl (camera crossing, line width, PS7 window) on GHDL from pytest."""
import os
from pathlib import Path

import pytest
from blobtrack.rtl.files import RTL_FILES, TOP_FILES
from blobtrack.workspace import ROOT

SOURCES = [ROOT / f for f in RTL_FILES + TOP_FILES if "bt_zed_top" not in f]


def _run(tmp_path, cam_ns, tests, expected, parallel_w=0):
    from cocotb_tools.runner import get_results, get_runner

    env = {"BT_CAM_NS": str(cam_ns), "BT_PAR_W": str(parallel_w),
           "PYTHONPATH": os.pathsep.join([str(ROOT), str(Path(__file__).parent), os.environ.get("PYTHONPATH", "")])}
    runner = get_runner("ghdl")
    build = tmp_path / "sim_build"
    runner.build(sources=SOURCES, hdl_toplevel="bt_zed_pl", build_args=["--std=08"], build_dir=build, always=True)
    results = runner.test(hdl_toplevel="bt_zed_pl", test_module="tests.top.cocotb_zed_pl", test_args=["--std=08"],
                          parameters={"PARALLEL_W_G": parallel_w} if parallel_w else {},
                          build_dir=build, plusargs=["--ieee-asserts=disable"], extra_env=env, testcase=tests)
    total, failed = get_results(results)
    assert total == expected and failed == 0, f"{failed} of {total} cocotb tests failed (see {results})"


@pytest.mark.parametrize("tests", [["camera_752x480_through_the_crossing"],
                                   ["camera_1000x10_through_the_crossing",
                                    "the_register_window_is_the_ps7_address_and_nothing_else"]],
                         ids=["752x480", "1000x10-and-window"])
def test_zed_pl_camera_at_85mhz(tmp_path, tests):
    _run(tmp_path, 11.765, tests, len(tests))


def test_zed_pl_camera_faster_than_the_core_loses_words_counted(tmp_path):
    _run(tmp_path, 4.0, ["camera_fifo_overflow_is_counted", "pl_reset_while_the_camera_runs_clears_the_camera_side"],
         2)


PS7_TESTS = ["ps7_bursts_of_1_to_16_beats_are_served_beat_by_beat", "ps7_narrow_writes_change_only_their_bytes",
             "ps7_reads_and_writes_in_flight_together_get_their_own_ids",
             "ps7_burst_past_the_map_answers_every_beat_and_wraps", "a_write_burst_to_command_pops_once_per_beat"]


def test_zed_pl_serves_the_ps7_axi3_port(tmp_path):
    """The PS7's M_AXI_GP0 is AXI3 (IDs, bursts of 1..16 beats, narrow beats): tests/top/ps7_bfm.py."""
    _run(tmp_path, 11.765, PS7_TESTS, len(PS7_TESTS))


def test_zed_pl_takes_a_parallel_sensor(tmp_path):
    """The parallel sensor input (bt_parallel_in, PARALLEL_W_G) against the golden model (docs/camera.md):
    the MT9V034 (D[9:0], 26.66 MHz); the 12-bit packer alone in tests/video (the same entity)."""
    _run(tmp_path, 37.509, ["parallel_sensor_frames_match_the_golden_model"], 1, parallel_w=10)
