# SPDX-License-Identifier: MIT
"""Simulation engines of the core: the same images, options and JSON through GHDL (the RTL with every
assertion), Verilator (the GHDL-synthesized netlist) or gates (what synth_xilinx maps, in Verilator with
checked cell models). Imports the golden model, the corpora and the
shared leaves."""
from blobtrack.rtl.gates import run_gates
from blobtrack.rtl.ghdl import CameraTiming, CoreSize, run_ghdl
from blobtrack.rtl.verilator import run_verilator
from blobtrack.workspace import SimulationError

__all__ = ["CameraTiming", "CoreSize", "SimulationError", "run_gates", "run_ghdl", "run_verilator"]
