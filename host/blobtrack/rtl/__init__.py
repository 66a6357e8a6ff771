# SPDX-License-Identifier: MIT
"""Runners that stream images through the simulated RTL core."""
from .ghdl import CameraTiming, CoreSize, SimulationError, run_ghdl
from .verilator import run_verilator

__all__ = ["CameraTiming", "CoreSize", "SimulationError", "run_ghdl", "run_verilator"]
