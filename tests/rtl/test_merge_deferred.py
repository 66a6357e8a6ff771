# SPDX-License-Identifier: MIT
"""bt_merge_deferred, the one-copy build's merge side, alone against a model of its command contract
(pl/sim/bt_tb_merge_deferred.vhd: STORE_A/B, MERGE, ADD, SEND, MERGE_SEND, FRAME and the labels freed beside
them, with the join side writing port B in random clocks): every output and, at the end, every record in
the feature RAM as the model has it. The held record (the last MERGE's or ADD's result kept in a register,
written back by a MERGE into another label, dropped when its label is freed) is what this exercises; the
entity's own checks on the pool and the queue run beside. Mutations of the held record's logic (no
write-back, no drop on free, a read of it while an ADD's sum is formed, an ADD's STORE_B step that loads
nothing) each fail here."""
import re
import subprocess

import pytest
from blobtrack.workspace import ROOT

FILES = ["pl/rtl/core/bt_core_pkg.vhd", "pl/rtl/common/bt_fifo.vhd", "pl/rtl/common/bt_ram_tdp.vhd",
         "pl/rtl/core/bt_merge_deferred.vhd", "pl/sim/bt_tb_merge_deferred.vhd"]


@pytest.fixture(scope="module")
def tb(tmp_path_factory):
    d = tmp_path_factory.mktemp("merge_deferred")
    for f in FILES:
        subprocess.run(["ghdl", "-a", "--std=08", f"--workdir={d}", str(ROOT / f)], check=True, cwd=d)
    subprocess.run(["ghdl", "-e", "--std=08", f"--workdir={d}", "bt_tb_merge_deferred"], check=True, cwd=d)
    return d


def _run(d, **generics) -> str:
    args = [f"-g{k.upper()}={v}" for k, v in generics.items()]
    res = subprocess.run(["ghdl", "-r", "--std=08", f"--workdir={d}", "bt_tb_merge_deferred", *args],
                         capture_output=True, text=True, cwd=d, check=False)
    out = res.stdout + res.stderr
    assert res.returncode == 0, out[-3000:]
    return out


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_commands_match_the_model_under_random_traffic(tb, seed):
    out = _run(tb, seed=seed)
    m = re.search(r"bt_tb_merge_deferred: done, (\d+) commands \((\d+) ADD, (\d+) SEND\), (\d+) outputs", out)
    assert m, out[-2000:]
    commands, adds, sends, outputs = map(int, m.groups())
    assert commands == 4000 and adds > 1000 and sends > 200 and outputs > sends, m.group(0)


def test_commands_match_the_model_with_the_join_side_writing_almost_every_clock(tb):
    # the queue fills (back-pressure through Mc_Ready) and a command waits many clocks for port B
    out = _run(tb, seed=9, join_p=95, cmd_p=90, n_cmds=3000)
    assert "bt_tb_merge_deferred: done, 3000 commands" in out
