# SPDX-License-Identifier: MIT
"""Runners that stream images through the simulated RTL core."""
from .ghdl import CameraTiming, CoreSize, SimulationError, run_ghdl

__all__ = ["CameraTiming", "CoreSize", "SimulationError", "run_ghdl"]
