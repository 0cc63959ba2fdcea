"""Shared fixtures: paths to the shared test regions and small region builders."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import boustro

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"
DATA = Path(__file__).resolve().parent / "data"


def shared(*parts: str) -> Path:
    p = SHARED.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"shared data not found: {p}")
    return p


def rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], float)


def region(outer, *holes) -> boustro.Region:
    return boustro.region_from_polygon(outer, holes)
