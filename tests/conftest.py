"""Shared fixtures: paths to the test regions (tests/data, and ../shared for the GPL-3
reference regions) and small region builders."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import boustro

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"
DATA = Path(__file__).resolve().parent / "data"


#: Shared folders copied into tests/data (see tests/data/PROVENANCE.md).
COPIED = {("cases",): DATA / "cases", ("reference", "fields"): DATA / "fields"}


def shared(*parts: str) -> Path:
    """A test region: from tests/data where it was copied, else from ../shared (the GPL-3
    reference regions), skipping the test when that is not there."""
    for prefix, folder in COPIED.items():
        if parts[: len(prefix)] == prefix:
            return folder.joinpath(*parts[len(prefix):])
    p = SHARED.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"the GPL-3 reference regions are not copied into tests/data; not found: {p}")
    return p


def rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], float)


def region(outer, *holes) -> boustro.Region:
    return boustro.region_from_polygon(outer, holes)
