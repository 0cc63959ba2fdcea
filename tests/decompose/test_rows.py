"""The row graphs (boustro.decompose.rows): one per bridge limit, each what that limit
gives alone."""

from __future__ import annotations

import numpy as np
import pytest

import boustro
from boustro.decompose import lattice


@pytest.mark.parametrize("shape, sigma, angle", [("long_field_sheds", 0.0, 90.0),
                                                 ("l_two_zones", 1.0, 15.0)],
                         ids=["clean sheds", "digitised L"])
def test_row_graphs_are_each_limits_rows_of(shape, sigma, angle):
    """The graphs the planner compares (one per bridge limit, from ``BRIDGE`` down while the
    last one's bridges step farther than the next limit) are what :func:`rows_of` makes at
    each limit alone, though the rows are settled and the strips made once for all: also where
    bridging puts a settled row back on the lattice (the digitised L at 15 degrees, 1 m of
    noise: rows 7, 22 and 39), which must not move it back for the next graph."""
    from boustro.decompose import (
        BRIDGE,
        SHALLOWER,
        row_graphs,
        rows_of,
        settled_or_bridged,
        snap_heights,
    )
    from boustro.decompose.settle import _settle
    from boustro.frame import SweepFrame
    from boustro.planner import NOISE, SNAP, spaces_for
    from noisy import SHAPES, digitise

    outer, holes, spacing = SHAPES[shape]
    reg = (digitise(outer, holes, sigma=sigma) if sigma
           else boustro.region_from_polygon(outer, holes))
    free = spaces_for(reg, boustro.Settings(spacing, margin=5)).free
    free = snap_heights(SweepFrame(angle).geom_to_sweep(free), NOISE)
    ys = lattice(free, spacing, SNAP * spacing)
    if sigma:  # the case this test is for: settled rows that bridging puts back
        moved = _settle(free, ys, spacing)[0] != ys
        assert (moved & (settled_or_bridged(free, ys, spacing)[0] == ys)).any()
    graphs = row_graphs(free, ys, spacing)
    assert len(graphs) >= 2
    alone = [rows_of(free, ys, spacing, bridge=BRIDGE)]  # each limit on its own
    for limit in SHALLOWER:
        if alone[-1].deepest > limit * spacing + 1e-9:
            alone.append(rows_of(free, ys, spacing, bridge=limit))
    assert len(graphs) == len(alone)
    for g, a in zip(graphs, alone, strict=True):
        assert np.array_equal(g.ys, a.ys) and np.array_equal(g.intervals, a.intervals)
        assert (g.moved.keys(), g.gone) == (a.moved.keys(), a.gone)
        assert g.bridges.keys() == a.bridges.keys() and all(
            np.array_equal(g.bridges[k], a.bridges[k]) for k in g.bridges)
        assert [(s.below, s.above, s.k) for s in g.strips] == [
            (s.below, s.above, s.k) for s in a.strips]
        assert all(x.polygon.equals(y.polygon) for x, y in zip(g.strips, a.strips, strict=True))
