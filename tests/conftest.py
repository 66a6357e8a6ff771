# SPDX-License-Identifier: MIT
import collections
import os

import numpy as np
import pytest
from blobtrack.model import RAW_FEATURES, region_key
from hypothesis import settings

# CI runs the property tests with a fixed seed (a submission's result must not depend on the draw);
# local runs draw new examples each time, so they keep finding new edge cases
settings.register_profile("ci", derandomize=True, deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else "default")


def multiset(regions) -> collections.Counter:
    return collections.Counter(region_key(r) for r in regions)


def assert_same_regions(got, want, context: str = "") -> None:
    """Compare region lists as multisets of raw-feature tuples, with a readable difference."""
    g, w = multiset(got), multiset(want)
    if g == w:
        return
    extra, missing = list((g - w).elements())[:5], list((w - g).elements())[:5]
    lines = [f"{context}: {len(got)} regions, expected {len(want)}"]
    for t in missing:
        lines.append("  missing  " + str(dict(zip(RAW_FEATURES, t))))
    for t in extra:
        lines.append("  extra    " + str(dict(zip(RAW_FEATURES, t))))
    pytest.fail("\n".join(lines))


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


# The longest tests first (measured, docs/measurements.md): with two xdist workers a long test that
# starts last is the run's tail while the other worker idles; started first, it overlaps the rest.
LONG_FIRST = (
    "tests/pl/test_synth_report.py::test_synth_smoke_report_is_complete",
    "tests/rtl/test_core_corpora.py::test_salt_pepper_1023x1024",
    "tests/rtl/test_core_corpora.py::test_random_objects_1023x1024",
)


def pytest_collection_modifyitems(config, items):
    rank = {name: i for i, name in enumerate(LONG_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid, len(rank)))  # stable: the rest keeps its order
