"""Legs and zig-zags: exact small cases worked by hand."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from shapely.geometry import LineString

import boustro
from boustro.decompose import SweepCell
from boustro.sweep import CellLegs, lattice_origin, place_legs, zigzag
from conftest import rect, region


def test_rectangle_east_west_legs():
    # 200 x 120 field, margin 5: free space 190 x 110; legs 10 m apart centred on the
    # height: y = 10, 20, ..., 110 (11 legs), each from x = 5 to x = 195.
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5, angle=90))
    ys = sorted(round(leg.start[1], 3) for leg in p.legs)
    assert ys == [float(y) for y in range(10, 111, 10)]
    for leg in p.legs:
        assert sorted([leg.start[0], leg.end[0]]) == pytest.approx([5, 195], abs=1e-3)
    # 11 legs of 190 m and 10 connections of 10 m along the wall.
    # (The free space is shrunk by 0.3 mm, hence the tolerance.)
    assert p.length == pytest.approx(11 * 190 + 10 * 10, abs=0.05)
    assert p.turns == 20
    assert p.check.coverage == pytest.approx(1.0, abs=1e-9)


def test_rectangle_north_south_legs():
    # Legs north-south: 19 legs at x = 10, 20, ..., 190, each 110 m, 18 connections of 10 m.
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5, angle=0))
    xs = sorted(round(leg.start[0], 3) for leg in p.legs)
    assert xs == [float(x) for x in range(10, 191, 10)]
    assert p.length == pytest.approx(19 * 110 + 18 * 10, abs=0.05)


def test_default_angle_is_fewest_legs():
    p = boustro.plan(region(rect(0, 0, 200, 120)), boustro.Settings(10, margin=5))
    assert p.angle == pytest.approx(90.0)
    assert len(p.legs) == 11


def test_directions_alternate():
    p = boustro.plan(region(rect(0, 0, 100, 50)), boustro.Settings(10, margin=0, angle=90))
    dx = [np.sign(leg.end[0] - leg.start[0]) for leg in p.legs]
    assert all(a == -b for a, b in itertools.pairwise(dx))


def test_lattice_origin_centres_the_lines():
    # Height 112, spacing 10: 12 lines, 4 m of slack split on both sides.
    y0 = lattice_origin(0.0, 112.0, 10.0)
    assert y0 == pytest.approx(-4.0)
    assert lattice_origin(0.0, 110.0, 10.0) == pytest.approx(0.0)


def test_cell_thinner_than_spacing_gets_a_leg():
    # A 4 m tall strip with spacing 10: no lattice line needs to hit it, one leg at mid-height.
    cell = SweepCell(np.array([[0, 0], [0, 4.0]]), np.array([[50, 0], [50, 4.0]]), 0.0, 4.0)
    (cl,) = place_legs((cell,), 10.0, y0=-2.0)  # lattice at 3, 13, ...: 3 hits
    assert len(cl.rows) == 1
    (cl,) = place_legs((cell,), 10.0, y0=10.0)  # lattice at 5, 15, ...: none inside
    assert cl.rows.tolist() == [[2.0, 0.0, 50.0]]


def test_connections_follow_the_wall_of_a_notched_cell():
    # A cell whose right wall steps in: the connection must walk the step, not cut it.
    left = np.array([[0, 0], [0, 20.0]])
    right = np.array([[30, 0], [30, 10], [20, 10], [20, 20.0]])
    cell = SweepCell(left, right, 0.0, 20.0)
    cl = CellLegs(cell, np.array([[5.0, 0, 30], [15.0, 0, 20]]))
    z = zigzag(cl, from_bottom=True, from_left=True)
    (conn,) = z.connections
    assert conn.tolist() == [[30, 5], [30, 10], [20, 10], [20, 15]]
    assert cell.polygon.buffer(1e-9).covers(LineString(conn))
