# SPDX-License-Identifier: MIT
import collections

import pytest
from blobtrack.model import Config, run_frame
from blobtrack.rtl import run_ghdl

from tests.conftest import assert_same_regions


def check_exact(images, cfg: Config, names=None, **kw):
    """Run images back to back through the GHDL core; each frame must equal the golden model."""
    results = run_ghdl(images, cfg, **kw)
    for i, (img, res) in enumerate(zip(images, results)):
        name = names[i] if names else f"frame {i}"
        assert not res.status["overflow"], f"{name}: unexpected overflow {res.status}"
        want = run_frame(img, cfg)
        assert_same_regions(res.regions, want.regions, name)
        assert res.status["regions"] == len(want.regions), name
        assert res.status["dropped_by_filter"] == want.dropped, name
    return results


@pytest.fixture(scope="session")
def counter():
    return collections.Counter()
