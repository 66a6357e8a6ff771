# SPDX-License-Identifier: MIT
"""bt_linked_labels alone on the ordering contract between its queues (pl/sim/bt_tb_linked_labels.vhd): a
finished label may go before new-label notices at the join queue's head (the sixteenth session: that is
what lets a removal chain write the notices of the next row beside it), but never before a join queued
before its finish. The join waits in a head register (2 notices ahead) or in the queue behind the four
head registers (8 ahead); the expected commands follow from the label rule (one region, a's subset {a, f};
no SEND of f alone). Mutations of the unit's check each fail one of the two cases: without the count of
joins queued before the last finished-queue push (8), without the marks on the head registers (2 and 8)."""
import re

import pytest

from tests.rtl import ghdl_tb

FILES = ["pl/rtl/core/bt_core_pkg.vhd", "pl/rtl/common/bt_fifo.vhd", "pl/rtl/common/bt_ram_tdp.vhd",
         "pl/rtl/core/bt_linked_labels.vhd", "pl/sim/bt_tb_linked_labels.vhd"]


@pytest.fixture(scope="module")
def tb(tmp_path_factory):
    return ghdl_tb.build(tmp_path_factory.mktemp("linked_labels"), FILES, "bt_tb_linked_labels")


@pytest.mark.parametrize("notices, stall", [(2, True), (8, True), (8, False)])
def test_a_finish_waits_for_the_join_queued_before_it_behind_notices(tb, notices, stall):
    # stall: the queues fill while the command queue is reported full (else the unit takes them at its pace)
    out = ghdl_tb.run(tb, "bt_tb_linked_labels", n_notices=notices, stall=stall)
    assert "sent as a region of its own" not in out, out[-3000:]
    m = re.search(r"bt_tb_linked_labels: done, (\d+) notices, 1 region \(a = (\d+), f = (\d+)\)", out)
    assert m and int(m.group(1)) == notices, out[-2000:]
    assert m.group(2) != m.group(3)
