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

import pytest

from tests.rtl import ghdl_tb

FILES = ["pl/rtl/core/bt_core_pkg.vhd", "pl/rtl/common/bt_fifo.vhd", "pl/rtl/common/bt_ram_tdp.vhd",
         "pl/rtl/core/bt_merge_deferred.vhd", "pl/sim/bt_tb_merge_deferred.vhd"]


@pytest.fixture(scope="module")
def tb(tmp_path_factory):
    return ghdl_tb.build(tmp_path_factory.mktemp("merge_deferred"), FILES, "bt_tb_merge_deferred")


def _run(d, **generics) -> str:
    return ghdl_tb.run(d, "bt_tb_merge_deferred", **generics)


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
