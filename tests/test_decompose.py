"""Boustrophedon decomposition: exact cell counts worked by hand, and the cell invariants."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Polygon

import boustro
from boustro.decompose import decompose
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


def cells_of(outer, angle, *holes):
    """(cells before merging, cells after) of the plan at ``angle`` with no margin."""
    p = boustro.plan(region(outer, *holes), boustro.Settings(spacing=2, margin=0, angle=angle))
    return p.cells_before_merge, len(p.cells)


def every_line_meets_once(poly: Polygon, n: int = 200) -> bool:
    x0, y0, x1, y1 = poly.bounds
    for y in np.linspace(y0, y1, n + 2)[1:-1]:
        cut = poly.intersection(LineString([(x0 - 1, y), (x1 + 1, y)]))
        if len(getattr(cut, "geoms", [cut])) > 1:
            return False
    return True


@pytest.mark.parametrize("angle", [0, 90])
def test_l_shape_is_one_cell(angle):
    assert cells_of(L_SHAPE, angle)[1] == 1


def test_u_opening_north_is_one_cell_for_north_south_legs():
    assert cells_of(U_NORTH, 0)[1] == 1


def test_u_opening_north_east_west_legs_three_cells_then_two():
    assert cells_of(U_NORTH, 90) == (3, 2)


@pytest.mark.parametrize("k", [2, 3, 5])
def test_comb_of_k_prongs(k):
    ring = comb(k)
    assert Polygon(ring).is_valid
    assert Polygon(ring).area == pytest.approx((2 * k - 1) * 10 * 10 + k * 10 * 30)
    assert cells_of(ring, 90) == (k + 1, k)


def test_square_with_square_zone():
    # Below, left, right, above the zone; the left column stacks into one cell.
    assert cells_of(rect(0, 0, 100, 100), 90, rect(40, 40, 60, 60)) == (4, 2)


def test_vertex_exactly_on_a_cut_and_shared_heights():
    # Two zones whose bottoms share a height, a third whose bottom corner lies exactly on
    # the cut through the second's top: by hand, cuts at y = 20 (split, two zones), y = 30
    # (merge of z2's top, and z3's bottom on the same line), y = 40 and y = 50.
    outer = rect(0, 0, 100, 60)
    zones = [rect(10, 20, 30, 40), rect(50, 20, 70, 30), rect(80, 30, 90, 50)]
    p = boustro.plan(region(outer, *zones), boustro.Settings(spacing=2, margin=0, angle=90))
    assert p.check.ok and p.check.coverage > 0.999
    for c in p.cells:
        assert every_line_meets_once(c.polygon)
    assert sum(c.polygon.area for c in p.cells) == pytest.approx(p.free_space.area, rel=1e-9)


def test_diamond_zone_split_and_merge():
    diamond = [(50, 20), (70, 50), (50, 80), (30, 50)]
    assert cells_of(rect(0, 0, 100, 100), 90, diamond) == (4, 2)


@pytest.mark.parametrize("angle", [0, 17, 45, 90, 123])
def test_cells_tile_the_free_space_and_are_monotone(angle):
    outer = [(0, 0), (120, 0), (120, 80), (70, 80), (70, 40), (50, 40), (50, 80), (0, 80)]
    zones = [rect(10, 10, 30, 25), [(90, 20), (110, 30), (95, 60)]]
    p = boustro.plan(region(outer, *zones), boustro.Settings(spacing=5, margin=2, angle=angle))
    from boustro.frame import SweepFrame

    frame = SweepFrame(p.angle)
    polys = [frame.geom_to_sweep(c.polygon) for c in p.cells]
    union = shapely.union_all(polys)
    free = frame.geom_to_sweep(p.free_space)
    assert union.symmetric_difference(free).area < 1e-6 * free.area
    assert sum(q.area for q in polys) == pytest.approx(free.area, rel=1e-9)
    for q in polys:
        assert every_line_meets_once(q)


def test_decompose_empty():
    d = decompose(Polygon())
    assert d.cells == ()
