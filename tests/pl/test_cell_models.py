# SPDX-License-Identifier: MIT
"""The gate engine's behavioural RAMB18E1/RAMB36E1/DSP48E1 (pl/gates/) against Xilinx's unisim models, for
every parameter set the gate netlists of the test suite and the reference RAM shapes instantiate."""
import json
import shutil

import pytest
from blobtrack.rtl.cellcheck import CHECKED, cell_sets, check, reference_netlists
from blobtrack.rtl.gates import netlist_json

from tests.rtl.test_gates_engine import GATE_SIZE

pytestmark = pytest.mark.xdist_group("gates")  # the same worker as the gate engine's tests: one build


@pytest.fixture(scope="module")
def sets(tmp_path_factory):
    found = cell_sets(netlist_json(GATE_SIZE))
    for p in reference_netlists(tmp_path_factory.mktemp("refs")):
        found |= cell_sets(json.loads(p.read_text()))
    return found


def test_every_modelled_cell_type_is_in_the_checked_sets(sets):
    assert {s.type for s in sets} == set(CHECKED), "a cell type without a checked parameter set"
    modes = {(s.type, dict(s.params).get("RAM_MODE", "").strip()) for s in sets}
    assert {("RAMB36E1", "TDP"), ("RAMB36E1", "SDP"), ("RAMB18E1", "TDP"), ("RAMB18E1", "SDP")} <= modes


def test_each_parameter_set_matches_the_unisim_model(sets, tmp_path):
    bad = []
    for cs in sorted(sets, key=lambda c: c.name):
        rep = check(cs, cycles=800, work=tmp_path)
        assert rep["compared_bits"] > 1000, rep  # a check that compares (almost) nothing proves nothing
        if rep["mismatches"]:
            bad.append(rep)
    assert not bad, bad


def test_the_check_finds_a_wrong_model(sets, tmp_path, monkeypatch):
    """A model with READ_FIRST served as WRITE_FIRST (a classic block-RAM mistake) fails the check."""
    import blobtrack.rtl.cellcheck as cc

    root = tmp_path / "root"
    shutil.copytree(cc.ROOT / "pl" / "gates", root / "pl" / "gates")
    core = root / "pl" / "gates" / "bt_bram_core.v"
    src = core.read_text()
    assert 'else if (WRITE_MODE_A == "READ_FIRST") lat_a <= old_a;' in src
    core.write_text(src.replace('if (WRITE_MODE_A == "WRITE_FIRST" && RWA != 0)', 'if (RWA != 0)'))
    monkeypatch.setenv("BT_XILINX_UNISIMS", str(cc.unisims()))  # found from the real root first
    monkeypatch.setattr(cc, "ROOT", root)
    tdp = next(s for s in sets if s.type == "RAMB36E1" and dict(s.params)["RAM_MODE"].strip() == "TDP")
    rep = check(tdp, cycles=800, work=tmp_path)
    assert rep["mismatches"] > 0, rep
