# SPDX-License-Identifier: MIT
"""The VHDL sources of pl/rtl/ in analysis order, grouped by what builds them: read from
pl/rtl/sources.txt, the one list (Vivado's pl/vivado/build.tcl reads it too).

`python -m blobtrack.rtl.files` prints every file, one per line (used by `make lint`).
"""
from __future__ import annotations

from pathlib import Path

SOURCES = Path(__file__).resolve().parents[3] / "pl" / "rtl" / "sources.txt"


def _groups() -> dict[str, list[str]]:
    groups: dict[str, list[str]] = {}
    current = None
    for line in SOURCES.read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("[") and line.endswith("]"):
            current = groups.setdefault(line[1:-1], [])
        elif current is None:
            raise ValueError(f"{SOURCES}: {line} before the first [group]")
        else:
            current.append(line)
    return groups


_G = _groups()
# the labelling core (bt_core_top), as the engines and the core's synthesis read it
RTL_FILES = _G["core"]
# the AXI wrappers on top of the core (with the camera line-width stage it instantiates)
AXI_FILES = _G["axi"]
# resets and camera input: reset synchroniser, clock crossing, Bayer to grey, test pattern
VIDEO_FILES = _G["video"]
# the ZedBoard top on top of all of them
TOP_FILES = [*AXI_FILES, *VIDEO_FILES, *_G["top"]]
ALL_FILES = [*RTL_FILES, *TOP_FILES]
# simulation only: the PS7 and the vendor buffers replaced by models (bt_zed_top's testbench)
PS7_SIM_FILES = ["pl/sim/ps7/bt_ps7_bfm_pkg.vhd", "pl/sim/ps7/PS7.vhd", "pl/sim/ps7/IOBUF.vhd", "pl/sim/ps7/BUFG.vhd",
                 "pl/sim/ps7/bt_zed_top_tb.vhd"]

if __name__ == "__main__":
    import argparse
    argparse.ArgumentParser(prog="python -m blobtrack.rtl.files",
                            description="Print the RTL source files in compile order, one a line.").parse_args()
    print("\n".join(ALL_FILES))
