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

from boustro.geometry import coverage, linework_distance, segments_of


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
    assert linework_distance(g, h) == pytest.approx(float(shapely.distance(line_a, h)),
                                                    abs=1e-9)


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
