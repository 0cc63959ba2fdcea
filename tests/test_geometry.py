"""Shared geometric primitives (boustro.geometry): the R-tree linework distance against
GEOS's own, on hand-made and random linework; coverage of a zig-zag by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, MultiLineString, Polygon, box

from boustro.geometry import coverage, linework_distance, segments_of, simplified_ring


def test_segments_of_a_polygon_are_its_rings_edges():
    square = box(0, 0, 2, 2).difference(box(0.5, 0.5, 1, 1))
    assert len(segments_of(square)) == 8


def test_linework_distance_of_a_polygon_is_to_its_boundary():
    # A point-like line inside a 10 m square, 3 m from the nearest side: 3, where the
    # distance to the polygon itself would be 0.
    sq = box(0, 0, 10, 10)
    assert linework_distance(sq, LineString([(3, 4), (3, 6)])) == pytest.approx(3)
    assert shapely.distance(sq, LineString([(3, 4), (3, 6)])) == 0


def test_linework_distance_of_nothing_is_infinite():
    assert linework_distance(MultiLineString(), box(0, 0, 1, 1)) == math.inf


coord = st.integers(-10_000, 10_000).map(lambda k: k / 100)  # centimetres
points = st.lists(st.tuples(coord, coord), min_size=2, max_size=30)


@settings(max_examples=60, deadline=None)
@given(points, points, st.booleans())
def test_linework_distance_equals_geos(a, b, polygon):
    g = Polygon(a) if polygon and len(a) >= 3 else LineString(a)
    if not g.is_valid or g.is_empty:
        g = LineString(a)
    h = LineString(b)
    line_a = g.boundary if g.geom_type == "Polygon" else g
    exact = float(shapely.distance(line_a, h))
    assert linework_distance(g, h) == pytest.approx(exact, abs=1e-9)
    # Bounded: the distance where it is below the bound, the bound itself where it is not.
    for within in (0.5, 5.0, 50.0):
        assert linework_distance(g, h, within) == pytest.approx(min(exact, within), abs=1e-9)


def test_a_bounded_linework_distance_by_hand():
    # A segment 3 m above a 10 m square's top side, 4 m long: 3 m from its boundary.
    sq, seg = box(0, 0, 10, 10), LineString([(2, 13), (6, 13)])
    assert linework_distance(sq, seg, within=5.0) == pytest.approx(3.0)
    assert linework_distance(sq, seg, within=3.0) == pytest.approx(3.0)
    assert linework_distance(sq, seg, within=2.0) == 2.0


@pytest.mark.filterwarnings("ignore:divide by zero:RuntimeWarning")
def test_subnormal_coordinates_are_measured_by_geos():
    # The R-tree cannot hold an envelope this small: every pair is measured instead.
    tiny = 5e-324
    seg = LineString([(0, tiny), (tiny, 2 * tiny)])
    far = LineString([(0, 1), (1, 1)])
    assert linework_distance(seg, far) == pytest.approx(1.0)
    assert linework_distance(seg, far, within=10.0) == pytest.approx(1.0)
    assert linework_distance(seg, far, within=0.5) == 0.5


def test_a_zigzag_one_spacing_apart_covers_its_rectangle_whole():
    # Legs at y = 5, 15, 25, 35 across a 100 x 40 rectangle, joined at x = 0 and 100: every
    # point lies within 5 m of a leg, and the swaths of neighbouring legs meet exactly (their
    # offset curves coincide, the case the swath's nudge is for). In a rectangle 70 m tall
    # the 30 m above y = 40 is one gap, 100 x 30.
    zz = np.array([(0, 5), (100, 5), (100, 15), (0, 15), (0, 25), (100, 25), (100, 35),
                   (0, 35)], float)
    covered, gaps = coverage(box(0, 0, 100, 40), [zz], 5.0)
    assert covered == pytest.approx(4000.0, abs=1e-4) and not gaps
    covered, gaps = coverage(box(0, 0, 100, 70), [zz], 5.0)
    assert covered == pytest.approx(4000.0, abs=1e-4) and len(gaps) == 1
    assert gaps[0].area == pytest.approx(3000.0, abs=1e-4)


def test_a_simplified_ring_by_hand():
    # A 10 m square digitised with a vertex 0.1 m below its bottom edge's middle and one
    # 0.2 m above its top's: within 0.25 m both go, and the farther one, 0.2 m from the top
    # edge that replaced it, is the deviation. Within 0.05 m nothing goes.
    ring = np.array([(0, 0), (5, -0.1), (10, 0), (10, 10), (5, 10.2), (0, 10)], float)
    simple, d = simplified_ring(ring, 0.25)
    assert simple.tolist() == [[0, 0], [10, 0], [10, 10], [0, 10]]
    assert d == pytest.approx(0.2)
    same, d0 = simplified_ring(ring, 0.05)
    assert same is ring and d0 == 0.0


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10_000), st.floats(0.02, 0.6), st.floats(0.05, 1.0))
def test_a_simplified_ring_eroded_by_its_deviation_lies_inside_the_ring(seed, sigma, tol):
    # A circle digitised every 0.5 m with normal noise: the simplified copy shrunk by its
    # deviation is inside the ring, and grown by it holds the ring (what within_region
    # builds the free space on).
    rng = np.random.default_rng(seed)
    a = np.linspace(0, 2 * math.pi, 600, endpoint=False)
    r = 50 + sigma * rng.standard_normal(len(a))
    ring = np.column_stack([r * np.cos(a), r * np.sin(a)])
    simple, d = simplified_ring(ring, tol)
    assert d < 2 * tol  # (measured: GEOS's topology-keeping simplifier may pass tol a little)
    if d == 0.0:
        return
    assert len(simple) < len(ring)
    raw, copy = Polygon(ring), Polygon(simple)
    assert raw.buffer(1e-9).covers(copy.buffer(-d, join_style="round"))
    assert copy.buffer(d + 1e-9, join_style="round").covers(raw)
