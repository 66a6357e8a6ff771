# SPDX-License-Identifier: MIT
"""Runs the cocotb tests of bt_zed_top with the PS7 bus-functional model (pl/sim/ps7/) on GHDL."""
import os
from pathlib import Path

from blobtrack.rtl.files import ALL_FILES, PS7_SIM_FILES
from blobtrack.workspace import ROOT

TESTS = ["ps7_bursts_reach_the_ip_with_ids_and_rlast", "i2c_pads_follow_the_emio_tristate_polarity",
         "interrupt_lines_reach_irq_f2p_0_and_1", "gpio_0_and_1_pull_the_i2c_lines_for_bus_recovery"]


def test_zed_top_with_the_ps7_model(tmp_path):
    from cocotb_tools.runner import get_results, get_runner

    sources = [ROOT / f for f in ALL_FILES + PS7_SIM_FILES if not f.endswith("bt_zed_top_open.vhd")]
    env = {"PYTHONPATH": os.pathsep.join([str(ROOT), str(Path(__file__).parent), os.environ.get("PYTHONPATH", "")])}
    runner = get_runner("ghdl")
    build = tmp_path / "sim_build"
    runner.build(sources=sources, hdl_toplevel="bt_zed_top_tb", build_args=["--std=08"], build_dir=build,
                 always=True)
    results = runner.test(hdl_toplevel="bt_zed_top_tb", test_module="tests.top.cocotb_zed_top",
                          test_args=["--std=08"], build_dir=build, plusargs=["--ieee-asserts=disable"],
                          extra_env=env, testcase=TESTS)
    total, failed = get_results(results)
    assert total == len(TESTS) and failed == 0, f"{failed} of {total} cocotb tests failed (see {results})"
