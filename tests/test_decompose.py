"""Decomposition on the leg lattice: exact cases worked by hand on hand-made free spaces (sweep
frame, legs horizontal), and the invariants on whole plans."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Polygon, box

import boustro
from boustro.decompose import _splinters, decompose, lattice, row_intervals
from conftest import rect, region

L_SHAPE = [(0, 0), (20, 0), (20, 10), (10, 10), (10, 30), (0, 30)]
U_NORTH = [(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)]


def comb(k: int) -> list[tuple[float, float]]:
    """Counter-clockwise comb: a base 10 m tall and k prongs 10 m wide reaching y = 40,
    10 m apart, opening north."""
    ring = [(0.0, 0.0), ((2 * k - 1) * 10.0, 0.0)]
    for i in reversed(range(k)):
        x0, x1 = 20.0 * i, 20.0 * i + 10.0
        ring += [(x1, 40.0), (x0, 40.0)]
        if i:
            ring += [(x0, 10.0), (x0 - 10.0, 10.0)]
    return ring


def odd_rows(top: float) -> np.ndarray:
    """Rows at y = 1, 3, 5, ... below ``top``: spacing 2 over a space from y = 0."""
    return np.arange(1.0, top, 2.0)


def cells_of(space, ys, spacing=2.0):
    d = decompose(space, ys, spacing)
    return len(d.raw), len(d.cells)


def test_rectangle_is_one_cell_with_a_leg_per_row():
    d = decompose(box(0, 0, 100, 40), np.array([5.0, 15, 25, 35]), 10.0)
    assert len(d.cells) == 1
    assert d.cells[0].rows.tolist() == [[5, 0, 100], [15, 0, 100], [25, 0, 100], [35, 0, 100]]


@pytest.mark.parametrize("transpose", [False, True])
def test_l_shape_is_one_cell(transpose):
    ring = [(y, x) for x, y in L_SHAPE][::-1] if transpose else L_SHAPE
    space = Polygon(ring)
    assert cells_of(space, odd_rows(space.bounds[3]))[1] == 1


def test_u_opening_north_three_chains_then_two_cells():
    # Rows 1..9 cross the base in one interval; rows 11..29 cross both prongs. The strip
    # between 9 and 11 splits: base, left prong, right prong; the base and the left prong stack.
    assert cells_of(Polygon(U_NORTH), odd_rows(30)) == (3, 2)


@pytest.mark.parametrize("k", [2, 3, 5])
def test_comb_of_k_prongs(k):
    ring = comb(k)
    assert Polygon(ring).is_valid
    assert Polygon(ring).area == pytest.approx((2 * k - 1) * 10 * 10 + k * 10 * 30)
    assert cells_of(Polygon(ring), odd_rows(40)) == (k + 1, k)


def test_square_with_square_zone():
    # Below, left, right, above the zone; the left column stacks onto the bottom, the top onto
    # the left column: two cells.
    space = box(0, 0, 100, 100).difference(box(40, 40, 60, 60))
    assert cells_of(space, odd_rows(100)) == (4, 2)


def test_a_pond_between_two_rows_makes_no_cell():
    # Rows at 5 and 15 (spacing 10); the pond spans y = 7..13: no row meets it.
    space = box(0, 0, 100, 20).difference(box(40, 7, 60, 13))
    d = decompose(space, np.array([5.0, 15.0]), 10.0)
    assert len(d.cells) == 1
    assert d.cells[0].rows.tolist() == [[5, 0, 100], [15, 0, 100]]


def test_a_wiggle_between_two_rows_cuts_no_leg():
    # A dent in the right wall between the rows: one cell, legs the whole width.
    ring = [(0, 0), (100, 0), (100, 8), (95, 10), (100, 12), (100, 20), (0, 20)]
    d = decompose(Polygon(ring), np.array([5.0, 15.0]), 10.0)
    assert [c.rows.tolist() for c in d.cells] == [[[5, 0, 100], [15, 0, 100]]]


def test_a_row_along_a_zone_edge_runs_along_it():
    # The zone's bottom edge is at y = 15: the closed free space holds the whole row there.
    space = box(0, 0, 100, 40).difference(box(40, 15, 60, 30))
    (iv15, iv25) = row_intervals(space, np.array([15.0, 25.0]), 1e-9)
    assert iv15.tolist() == [[0, 100]]
    assert iv25.tolist() == [[0, 40], [60, 100]]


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


def test_row_intervals_in_any_order_of_heights():
    space = Polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    assert [iv.tolist() for iv in row_intervals(space, np.array([7.0, 2.0]), 1e-9)] == [
        [[0, 10]], [[0, 10]]]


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


def test_a_splinter_beside_a_long_interval_is_not_a_leg():
    # A 2 m piece cut off the row's end by a narrow slot (x = 96..96.5, y >= 12): the row at
    # 15 keeps [0, 96]; the piece [96.5, 98.5] is no leg of its own.
    space = box(0, 0, 98.5, 20).difference(box(96, 12, 96.5, 30))
    d = decompose(space, np.array([5.0, 15.0]), 10.0)
    rows = sorted(r.tolist() for c in d.cells for r in c.rows)
    assert rows == [[5, 0, 98.5], [15, 0, 96]]


def test_splinters_are_judged_row_by_row():
    # Spacing 10. Row 0: [0, 50] and [55, 60] (5 m, 5 m from a long piece: a splinter).
    # Row 1: [62, 64] alone on its row (no splinter: a row's only piece is its leg), though it
    # lies 2 m from row 0's last piece. Row 2: [0, 1] (under a quarter spacing: a splinter)
    # and [30, 31] (also), far apart, and [40, 48] (8 m, 9 m from [30, 31], which is short:
    # not a splinter).
    iv = np.array([[0, 50], [55, 60], [62, 64], [0, 1], [30, 31], [40, 48]], float)
    row_of = np.array([0, 0, 1, 2, 2, 2])
    assert _splinters(iv, row_of, 10.0).tolist() == [False, True, False, True, True, False]
    assert _splinters(np.zeros((0, 2)), np.zeros(0, int), 10.0).tolist() == []


def test_lattice_centres_the_rows_and_counts_a_hair_as_nothing():
    # Height 112, spacing 10: 12 rows, 4 m of slack split on both sides.
    ys = lattice(box(0, 0, 50, 112), 10.0, 0.01)
    assert ys.tolist() == pytest.approx([1 + 10 * k for k in range(12)])
    ys = lattice(box(0, 0, 50, 110.005), 10.0, 0.01)
    assert len(ys) == 11


def test_lattice_drops_a_row_for_wiggle_tips():
    # A 400 x 80 field with 20 teeth 0.3 m tall along its top (80.3 m in all, so 9 rows by
    # height): 8 rows of 10 m reach 80; the teeth (20 x 20 x 0.3 / 2 = 60 m2, 0.19 % of the
    # area, under the 0.25 % allowed) are left to the swaths.
    top = [(400 - 20 * i - dx, 80 + h) for i in range(20) for dx, h in ((0, 0), (10, 0.3))]
    space = Polygon([(0, 0), (400, 0), *top, (0, 80)])
    assert len(lattice(space, 10.0, 0.01)) == 8


def test_decompose_empty():
    d = decompose(Polygon(), np.array([1.0]), 1.0)
    assert d.cells == ()


def every_line_meets_once(poly: Polygon, n: int = 200) -> bool:
    x0, y0, x1, y1 = poly.bounds
    for y in np.linspace(y0, y1, n + 2)[1:-1]:
        cut = poly.intersection(LineString([(x0 - 1, y), (x1 + 1, y)]))
        if len(getattr(cut, "geoms", [cut])) > 1:
            return False
    return True


def test_cells_of_a_plan_with_zones_cover_the_field():
    outer = rect(0, 0, 100, 60)
    zones = [rect(10, 20, 30, 40), rect(50, 20, 70, 30), rect(80, 30, 90, 50)]
    p = boustro.plan(region(outer, *zones), boustro.Settings(spacing=2, margin=0, angle=90))
    assert p.check.ok and p.check.coverage > 0.999
    cells = shapely.union_all([c.polygon for c in p.cells])
    assert cells.area <= p.free_space.area * (1 + 1e-9)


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
        _settle,
        row_graphs,
        rows_of,
        settled_or_bridged,
        snap_heights,
    )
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
