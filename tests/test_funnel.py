"""Shortest paths through a triangulated polygon (funnel.py): cases worked by hand, and the
visibility-graph oracle on random polygons."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon, box

from boustro.funnel import Mesh, pulled
from boustro.paths import path_length
from oracles import visibility_shortest
from strategies import star

# A U: two 10 m arms (x 0-10 and 20-30) rising from a 10 m base to y 30.
U = Polygon([(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)])
# A 30 m square with a 10 m hole in the middle.
HOLED = box(0, 0, 30, 30).difference(box(10, 10, 20, 20))


def _covered(area, path) -> bool:
    return area.buffer(1e-9).covers(shapely.linestrings(path))


def test_the_mesh_is_the_polygons_own_vertices_counter_clockwise():
    mesh = Mesh(U)
    assert len(mesh.triangles) == 8 - 2  # a simple polygon of n vertices: n - 2 triangles
    assert {tuple(p) for p in mesh.points} == set(U.exterior.coords[:-1])
    p = mesh.points[mesh.triangles]
    area2 = ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
             - (p[:, 1, 1] - p[:, 0, 1]) * (p[:, 2, 0] - p[:, 0, 0]))
    assert (area2 > 0).all()
    assert sum(shapely.area(Polygon(t)) for t in p) == pytest.approx(U.area)
    # Each inner edge is shared by two triangles, each naming the other across it.
    for t, row in enumerate(mesh.neighbours.tolist()):
        for u in row:
            assert u < 0 or t in mesh.neighbours[u]
    assert (mesh.neighbours >= 0).sum() == 2 * (len(mesh.triangles) - 1)


def test_the_path_up_and_over_the_u_bends_at_its_two_inner_corners():
    # From (5, 25) in the left arm to (25, 25) in the right: down to (10, 10), across to
    # (20, 10), up: 2 * sqrt(5**2 + 15**2) + 10.
    a, b = np.array([5.0, 25.0]), np.array([25.0, 25.0])
    path = Mesh(U).path(a, b)
    assert path.tolist() == [[5, 25], [10, 10], [20, 10], [25, 25]]
    assert path_length(path) == pytest.approx(2 * math.sqrt(250) + 10)


def test_ends_that_see_each_other_are_joined_straight():
    path = Mesh(U).path(np.array([2.0, 28.0]), np.array([8.0, 2.0]))
    assert path.tolist() == [[2, 28], [8, 2]]


def test_an_end_outside_the_polygon_has_no_path():
    assert Mesh(U).path(np.array([15.0, 25.0]), np.array([5.0, 5.0])) is None


def test_a_hole_is_passed_on_the_side_the_rough_path_takes():
    # Round the hole (x, y 10-20) from (5, 15) to (25, 15): over it, bending at (10, 20) and
    # (20, 20), or under it at (10, 10) and (20, 10); 10 + 2 * sqrt(5**2 + 5**2) either way.
    mesh = Mesh(HOLED)
    a, b = np.array([5.0, 15.0]), np.array([25.0, 15.0])
    over = mesh.path(a, b, np.array([a, (5, 28), (25, 28), b]))
    under = mesh.path(a, b, np.array([a, (15, 3), b]))
    assert over.tolist() == [[5, 15], [10, 20], [20, 20], [25, 15]]
    assert under.tolist() == [[5, 15], [10, 10], [20, 10], [25, 15]]
    assert path_length(over) == pytest.approx(10 + 2 * math.sqrt(50))


def test_a_rough_path_through_a_hole_gives_no_sleeve():
    mesh = Mesh(HOLED)
    assert mesh.sleeve_along(np.array([(5.0, 15.0), (25.0, 15.0)])) == []


def test_a_rough_path_that_touches_a_holes_corner_is_walked_past_it():
    # From (0, 0) to (3, 3) the straight line touches the corner (2, 2) of a hole (x -2-2,
    # y 2-6): the walk passes that vertex on the side away from the hole.
    area = box(-100, -100, 100, 100).difference(box(-2, 2, 2, 6))
    a, b = np.array([0.0, 0.0]), np.array([3.0, 3.0])
    path = Mesh(area).path(a, b, np.array([a, b]))
    assert path[0].tolist() == [0, 0] and path[-1].tolist() == [3, 3]
    assert path_length(path) == pytest.approx(3 * math.sqrt(2))  # (through the corner)
    assert _covered(area, path)


def test_portals_of_a_straight_corridor_pull_the_string_straight():
    # A corridor 2 m wide along y = 0, portals every metre: the string is the straight line.
    left = [(0.0, 0.0), *((x, 1.0) for x in range(1, 5)), (5.0, 0.0)]
    right = [(0.0, 0.0), *((x, -1.0) for x in range(1, 5)), (5.0, 0.0)]
    assert pulled(left, right).tolist() == [[0, 0], [5, 0]]
    # One portal's left end pushed below the line: the string bends round it.
    left[2] = (2.0, -0.5)
    assert pulled(left, right).tolist() == [[0, 0], [2, -0.5], [5, 0]]


@st.composite
def _inside_pair(draw, area):
    x0, y0, x1, y1 = area.bounds
    pts = []
    for _ in range(2):
        p = np.array([draw(st.floats(x0, x1)), draw(st.floats(y0, y1))])
        assume(area.contains(shapely.Point(p)))
        pts.append(p)
    assume(math.dist(*pts) > 1e-3)
    return pts


@st.composite
def _in_fan(draw, ring):
    """A point of a star-shaped ring's fan round the origin: in the triangle of the origin and
    two neighbouring vertices (inside the ring where their angle apart is under 180)."""
    i = draw(st.integers(0, len(ring) - 1))
    u, v = draw(st.floats(0.01, 0.98)), draw(st.floats(0.01, 0.98))
    if u + v >= 0.99:
        u, v = 0.99 - v, 0.99 - u
    return u * ring[i] + v * ring[(i + 1) % len(ring)]


@settings(max_examples=60, deadline=None)
@given(st.data(), star(n_min=5, n_max=30))
def test_the_funnel_path_in_a_simple_polygon_is_the_shortest(data, ring):
    # (not a ring that a centimetre's move folds: vertices 1e-300 m apart make a spike that
    # the oracle's micrometre of slack lets a path through)
    assume(np.hypot(*(np.roll(ring, -1, axis=0) - ring).T).min() > 0.01)
    area = Polygon(ring)
    assume(area.is_valid and shapely.minimum_clearance(area) > 0.01)
    a, b = data.draw(_in_fan(ring)), data.draw(_in_fan(ring))
    assume(area.contains(shapely.points([a, b])).all() and math.dist(a, b) > 1e-3)
    path = Mesh(area).path(a, b)
    assert path is not None
    assert path[0].tolist() == a.tolist() and path[-1].tolist() == b.tolist()
    assert _covered(area, path)
    assert path_length(path) == pytest.approx(visibility_shortest(area, a, b), abs=1e-6)


@settings(max_examples=40, deadline=None)
@given(st.data(), st.lists(st.tuples(st.floats(-60, 60), st.floats(-60, 60),
                                     st.floats(4, 20)), min_size=1, max_size=4))
def test_the_funnel_along_the_shortest_path_keeps_its_length(data, blocks):
    # Square blocks in a 200 m square: the oracle's shortest path as the rough path; the
    # funnel through its sleeve is no longer (it is the shortest that passes the blocks so).
    holes = shapely.union_all([box(x - w / 2, y - w / 2, x + w / 2, y + w / 2)
                               for x, y, w in blocks])
    area = box(-100, -100, 100, 100).difference(holes)
    assume(isinstance(area, Polygon) and area.is_valid)
    a, b = data.draw(_inside_pair(area))
    best = visibility_shortest(area, a, b)
    rough = np.array([a, *_detour(area, a, b), b])
    assume(_covered(area, rough))
    path = Mesh(area).path(a, b, rough)
    assert path is not None and _covered(area, path)
    assert best - 1e-6 <= path_length(path) <= path_length(rough) + 1e-9


def _detour(area, a, b):
    """A point from which ``a`` and ``b`` both show, when one of the area's far corners
    does (a rough path with one bend), else none."""
    for c in [(-99.0, -99.0), (99.0, -99.0), (99.0, 99.0), (-99.0, 99.0)]:
        if _covered(area, [a, c]) and _covered(area, [c, b]):
            return [c]
    return []
