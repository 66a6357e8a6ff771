# SPDX-License-Identifier: MIT
"""The VHDL sources of pl/rtl/ in analysis order, grouped by what builds them.

`python -m blobtrack.rtl.files` prints every file, one per line (used by `make lint`).
"""
from __future__ import annotations

# the labelling core (bt_core_top), as the engines and the core's synthesis read it
RTL_FILES = [
    "pl/rtl/core/bt_core_pkg.vhd",
    "pl/rtl/common/bt_fifo.vhd",
    "pl/rtl/common/bt_ram_sdp.vhd",
    "pl/rtl/common/bt_ram_tdp.vhd",
    "pl/rtl/core/bt_preproc.vhd",
    "pl/rtl/core/bt_first_pass.vhd",
    "pl/rtl/core/bt_calc_features.vhd",
    "pl/rtl/core/bt_join_features.vhd",
    "pl/rtl/core/bt_track_regions.vhd",
    "pl/rtl/core/bt_linked_labels.vhd",
    "pl/rtl/core/bt_merge_features.vhd",
    "pl/rtl/core/bt_merge_deferred.vhd",
    "pl/rtl/core/bt_basic_filter.vhd",
    "pl/rtl/core/bt_core.vhd",
    "pl/rtl/core/bt_core_top.vhd",
]
# the AXI4-Lite wrapper on top of the core (with the camera line-width stage it instantiates)
AXI_FILES = ["pl/rtl/axi/bt_regs_pkg.vhd", "pl/rtl/video/bt_line_width.vhd", "pl/rtl/axi/bt_axi_blob.vhd",
             "pl/rtl/axi/bt_axi3_lite.vhd"]
# camera input: clock crossing, Bayer to grey, test pattern
VIDEO_FILES = ["pl/rtl/common/bt_reset_sync.vhd", "pl/rtl/video/bt_cdc_fifo.vhd", "pl/rtl/video/bt_bayer_grey.vhd", "pl/rtl/video/bt_test_pattern.vhd"]
# the ZedBoard top on top of all of them
TOP_FILES = [*AXI_FILES, *VIDEO_FILES, "pl/rtl/top/bt_zed_pl.vhd", "pl/rtl/top/bt_zed_top.vhd",
             "pl/rtl/top/bt_zed_top_open.vhd"]
ALL_FILES = [*RTL_FILES, *TOP_FILES]
# simulation only: the PS7 and the vendor buffers replaced by models (bt_zed_top's testbench)
PS7_SIM_FILES = ["pl/sim/ps7/bt_ps7_bfm_pkg.vhd", "pl/sim/ps7/PS7.vhd", "pl/sim/ps7/IOBUF.vhd", "pl/sim/ps7/BUFG.vhd",
                 "pl/sim/ps7/bt_zed_top_tb.vhd"]

if __name__ == "__main__":
    import argparse
    argparse.ArgumentParser(prog="python -m blobtrack.rtl.files",
                            description="Print the RTL source files in compile order, one a line.").parse_args()
    print("\n".join(ALL_FILES))
