# SPDX-License-Identifier: MIT
"""The camera-clock FIFO with unrelated clocks, and the Bayer path against numpy (cocotb on GHDL)."""
import pytest
from blobtrack.workspace import ROOT


def run(tmp_path, top, sources, params, env, test):
    from cocotb_tools.runner import get_results, get_runner

    runner = get_runner("ghdl")
    build = tmp_path / top
    runner.build(sources=sources, hdl_toplevel=top, build_args=["--std=08"], build_dir=build, always=True)
    res = runner.test(hdl_toplevel=top, test_module="tests.video.cocotb_video", test_args=["--std=08"],
                      parameters=params, build_dir=build, extra_env=env, testcase=test)
    total, failed = get_results(res)
    assert total >= 1 and failed == 0


@pytest.mark.parametrize("cam_ns,core_ns,dv_prob", [
    (11.765, 10.0, 1.0),    # 85 MHz camera, 100 MHz core, no pause in a line
    (50.0, 10.0, 0.8),      # 20 MHz camera
    (11.765, 20.0, 0.45),   # camera clock faster than the core (85 vs 50 MHz), data every other clock or so
], ids=["85MHz-into-100MHz", "20MHz-into-100MHz", "85MHz-into-50MHz"])
def test_cdc_fifo_delivers_every_pixel_once(tmp_path, cam_ns, core_ns, dv_prob):
    run(tmp_path, "bt_cdc_fifo", [ROOT / "pl/rtl/video/bt_cdc_fifo.vhd"], {},
        {"BT_CAM_NS": str(cam_ns), "BT_CORE_NS": str(core_ns), "BT_DV_PROB": str(dv_prob)},
        "cdc_delivers_every_pixel_exactly_once")


def test_bayer_grey_matches_numpy(tmp_path):
    run(tmp_path, "bt_bayer_grey", [ROOT / "pl/rtl/video/bt_bayer_grey.vhd"], {"MAX_W_G": 12},
        {"BT_BAYER": "1"}, "bayer_grey_matches_numpy")


def test_test_pattern_matches_python(tmp_path):
    run(tmp_path, "bt_test_pattern", [ROOT / "pl/rtl/video/bt_test_pattern.vhd"],
        {"WIDTH_G": 40, "HEIGHT_G": 30, "SPOTS_G": 3, "SIZE_G": 5, "FRAME_GAP_G": 10},
        {"BT_PATTERN": "1", "BT_W": "40", "BT_H": "30"}, "test_pattern_frames_match_python")


@pytest.mark.parametrize("width", [10, 12], ids=["mt9v034-d10", "mt9p031-d12"])
def test_parallel_sensor_pixels_become_beats(tmp_path, width):
    run(tmp_path, "bt_parallel_in", [ROOT / "pl/rtl/video/bt_parallel_in.vhd"], {"DATA_W_G": width},
        {"BT_PAR_W": str(width)}, "parallel_pixels_become_beats")
