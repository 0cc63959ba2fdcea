"""Cells from the row graph (boustro.decompose.order): chains, adjacency, depth-first order and
merging, worked by hand on hand-made free spaces (sweep frame, legs horizontal), and the cells
of a whole plan."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from decompose_shapes import L_SHAPE, U_NORTH, cells_of, comb, every_line_meets_once, odd_rows  # noqa: F401
from shapely.geometry import Polygon, box

import boustro
from boustro.decompose import decompose
from conftest import rect, region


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


def test_decompose_empty():
    d = decompose(Polygon(), np.array([1.0]), 1.0)
    assert d.cells == ()


def test_cells_of_a_plan_with_zones_cover_the_field():
    outer = rect(0, 0, 100, 60)
    zones = [rect(10, 20, 30, 40), rect(50, 20, 70, 30), rect(80, 30, 90, 50)]
    p = boustro.plan(region(outer, *zones), boustro.Settings(spacing=2, margin=0, angle=90))
    assert p.check.ok and p.check.coverage > 0.999
    cells = shapely.union_all([c.polygon for c in p.cells])
    assert cells.area <= p.free_space.area * (1 + 1e-9)
