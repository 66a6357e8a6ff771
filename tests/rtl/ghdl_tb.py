# SPDX-License-Identifier: MIT
"""A stand-alone VHDL testbench (pl/sim/bt_tb_*.vhd) built and run with GHDL: for the entities tested alone
against a model of their contract (bt_merge_deferred, bt_linked_labels)."""
import subprocess
from pathlib import Path

from blobtrack.workspace import ROOT


def build(d: Path, files: list[str], entity: str) -> Path:
    """Analyse `files` (paths relative to the repository) into `d` and elaborate `entity`."""
    for f in files:
        subprocess.run(["ghdl", "-a", "--std=08", f"--workdir={d}", str(ROOT / f)], check=True, cwd=d)
    subprocess.run(["ghdl", "-e", "--std=08", f"--workdir={d}", entity], check=True, cwd=d)
    return d


def run(d: Path, entity: str, **generics) -> str:
    """Run the elaborated `entity` with `generics` (booleans as VHDL's true/false); its whole output. A
    failed assertion (a non-zero exit) fails the calling test with the output's end."""
    args = [f"-g{k.upper()}={str(v).lower() if isinstance(v, bool) else v}" for k, v in generics.items()]
    res = subprocess.run(["ghdl", "-r", "--std=08", f"--workdir={d}", entity, *args],
                         capture_output=True, text=True, cwd=d, check=False)
    out = res.stdout + res.stderr
    assert res.returncode == 0, out[-3000:]
    return out
