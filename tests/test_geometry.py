"""Shared geometric primitives (boustro.geometry): the R-tree linework distance against
GEOS's own, on hand-made and random linework."""

from __future__ import annotations

import math

import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, MultiLineString, Polygon, box

from boustro.geometry import linework_distance, segments_of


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
