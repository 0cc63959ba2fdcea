"""Rows a wiggle cuts, settled or bridged (boustro.decompose.settle), worked by hand."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import Polygon, box

import boustro
from boustro.decompose import decompose


def test_a_spike_on_a_row_is_bridged_where_it_cuts():
    # The top edge has a V reaching down to y = 34.9, through the row at 35, where the V is
    # 0.2 / 5.1 m wide: x in (50 - 0.1 / 5.1, 50 + 0.1 / 5.1). Settling would move the whole
    # row down by a 32nd of the spacing; a bridge flies it in one leg too and leaves its row
    # only there: the smallest step, an eighth of BRIDGE (3/8 of 10 m), 0.46875 m, clears the
    # tip, with slopes 1 in 3 (1.40625 m long) starting two slope lengths before the cut.
    ring = [(0, 0), (100, 0), (100, 40), (51, 40), (50, 34.9), (49, 40), (0, 40)]
    d = decompose(Polygon(ring), np.array([5.0, 15, 25, 35]), 10.0)
    (cell,) = d.cells
    assert cell.rows[-1].tolist() == pytest.approx([35, 0, 100])
    b1, a2, step = 50 - 0.1 / 5.1, 50 + 0.1 / 5.1, 0.46875
    (via,) = [v for k, v in d.bridges.items() if k[0] == 35]
    assert via == pytest.approx(np.array([
        (b1 - 6 * step, 35), (b1 - 3 * step, 35 - step), (a2 + 3 * step, 35 - step),
        (a2 + 6 * step, 35)]))


def test_a_dip_across_a_row_is_flown_round_not_cut():
    # A notch 20 m wide down to y = 11 across the row at 12 (spacing 8): one leg, which steps
    # down past the notch's bottom edge (1 m: the third step of 3/8 m, 1.125 m) on slopes of
    # 1 in 3 (3.375 m) starting 6.75 m before it; the notch down to 8.5 (3.5 m, deeper than
    # 3/8 of the spacing) cuts the row into two legs.
    space = box(0, 0, 100, 16).difference(box(40, 11, 60, 17))
    d = decompose(space, np.array([4.0, 12.0]), 8.0)
    rows = sorted(r.tolist() for c in d.cells for r in c.rows)
    assert rows == [[4, 0, 100], [12, 0, 100]]
    assert d.bridges[(12.0, 0.0, 100.0)] == pytest.approx(
        np.array([(33.25, 12), (36.625, 10.875), (63.375, 10.875), (66.75, 12)]))
    # The notch 4 m from the row's start: the step leaves the row at the start itself, which
    # is the leg's own point, not the bridge's.
    near = box(0, 0, 100, 16).difference(box(4, 11, 60, 17))
    d = decompose(near, np.array([4.0, 12.0]), 8.0)
    assert d.bridges[(12.0, 0.0, 100.0)] == pytest.approx(
        np.array([(3.375, 10.875), (63.375, 10.875), (66.75, 12)]))
    deep = box(0, 0, 100, 16).difference(box(40, 8.5, 60, 17))
    d = decompose(deep, np.array([4.0, 12.0]), 8.0)
    assert sorted(r.tolist() for c in d.cells for r in c.rows if r[0] == 12) == [
        [12, 0, 40], [12, 60, 100]]
    assert not d.bridges


def test_dips_past_a_bridges_reach_are_flown_round_in_one_bypass():
    # Four notches down to y = 11 across the row at 12 (spacing 8), at x 40-42, 43-45, 46-48
    # and 51.4-53. A bridge reaches three intervals on: from 40 to the one at 48-51.4, which it
    # rejoins at 51.4 itself (slopes of 3.375 m at a step of 1.125 m), leaving no room on the
    # row to step off again for the last notch. That bridge and the next gap are then
    # bypassed in one, from 40 to 53: one leg, which leaves the row 6.75 m before 40 and
    # rejoins it 6.75 m past 53.
    space = box(0, 0, 100, 16)
    for x0, x1 in ((40, 42), (43, 45), (46, 48), (51.4, 53)):
        space = space.difference(box(x0, 11, x1, 17))
    d = decompose(space, np.array([4.0, 12.0]), 8.0)
    rows = sorted(r.tolist() for c in d.cells for r in c.rows)
    assert rows == [[4, 0, 100], [12, 0, 100]]
    assert d.bridges[(12.0, 0.0, 100.0)] == pytest.approx(
        np.array([(33.25, 12), (36.625, 10.875), (56.375, 10.875), (59.75, 12)]))


def test_a_bridge_over_a_hair_wide_free_space_does_not_crash():
    # Found by bench/fuzz.py: a notched field with a margin of 2e-26 m at 45 degrees, where
    # GEOS's rectangle clip of the free space round a candidate bridge gave a ring that the
    # overlay refused ("side location conflict"). The bridge is judged on the general
    # intersection instead, and the plan is made and checked.
    outer = [(0.0, 0.0), (50.13140829, 0.0), (50.13140829, 103.87129886),
             (41.00253762, 103.87129886), (41.00253762, 33.14857509),
             (35.00253762, 33.14857509), (35.00253762, 108.40528894), (0.0, 108.40528894)]
    p = boustro.plan(boustro.region_from_polygon(outer),
                     boustro.Settings(21.22182795126044, margin=2.2154375827898818e-26,
                                      angle=45.0))
    assert p.check.ok and p.legs
