"""Offsets read off the skeleton (boustro.skeleton.offsets): valid, keeping the distance,
between the mitre and round offsets; zones grown outward; bevels; an empty offset confirmed."""

from __future__ import annotations

import math

import shapely
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon, box
from skeleton_shapes import area_at, between_mitre_and_round, needle_notch, regions  # noqa: F401

from boustro.skeleton import (
    TRIM_DEPTH,
    keeps_distance,
    offset,
    outward,
    straight_skeleton,
    wavefront_area,
)


def test_region_that_vanishes():
    assert offset(box(0, 0, 10, 4), 2.5).is_empty


def test_outward_offset_of_a_zone():
    z = box(0, 0, 10, 10)
    grown = outward(z, 2)
    assert grown.symmetric_difference(box(-2, -2, 12, 12)).area < 1e-6
    concave = Polygon([(0, 0), (10, 0), (10, 10), (5, 4), (0, 10)])
    g = outward(concave, 1.5)
    # Between the round dilation and the mitre dilation.
    assert g.buffer(1e-9).contains(concave.buffer(1.5))
    assert concave.buffer(1.5, join_style="mitre", mitre_limit=1e4).buffer(1e-9).contains(g)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(regions(), st.lists(st.floats(0.2, 30), min_size=1, max_size=4))
def test_random_offsets_are_valid_safe_and_between_mitre_and_round(poly, ds):
    sk = straight_skeleton(poly)
    assert sk.ok
    prev = None
    for d in sorted(ds):
        off = wavefront_area(sk, d)
        assert off.is_valid
        assert keeps_distance(off, poly, d)
        assert between_mitre_and_round(off, poly, d)
        if prev is not None:  # offsets shrink monotonically
            assert off.difference(prev.buffer(1e-6, join_style="mitre")).area < 1e-6
        prev = off


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
# Subnormal coordinates (below 2.2e-308) left out: with them GEOS's convex hull came out not
# convex.
@given(st.lists(st.tuples(st.floats(-50, 50, allow_subnormal=False),
                          st.floats(-50, 50, allow_subnormal=False)), min_size=3, max_size=12),
       st.floats(0.2, 15), st.booleans())
@example([(0.0, 0.0), (0.0, 2.23330801877928e-147), (1.0, -4.0), (2.0, -5.0)], 1.0, False)
def test_convex_zones_grow_as_the_framed_wavefront_does(points, d, bevel):
    """A convex zone's outward offset, read off its bisectors with no event queue, is the
    framed skeleton's (the general path; bevelled, as the planner grows zones: unbevelled, a
    needle's mitre reaches past the frame), and lies between GEOS's round and mitre growth."""
    from boustro.skeleton.offsets import _convex_outward, _framed_outward

    # Edges of a micrometre or less dropped: GEOS bevels such a corner, the skeleton does not
    # (simplify keeps a ring's fourth vertex however close: an edge of 2e-147 m was seen).
    hull = shapely.MultiPoint(points).convex_hull.simplify(1e-6)
    if not isinstance(hull, Polygon) or hull.area < 1.0:
        return
    hull = shapely.remove_repeated_points(hull, 1e-6)
    fast = _convex_outward(hull, d, bevel)
    if fast is None:  # a corner that is bevelled: the general path only
        assert bevel
        return
    assert fast.is_valid
    tol = 1e-7 * max(fast.area, 1.0)

    def within(a, b) -> bool:
        # b grown by a nanometre per metre of size: GEOS's overlay of two polygons with the
        # same vertices can come out as nearly all of one (seen: 1,985 m2 for a 2,000 m2 zone).
        return a.difference(b.buffer(1e-9 * math.sqrt(max(b.area, 1.0)))).area <= tol

    if bevel:
        framed = _framed_outward(hull, d, bevel)
        assert within(fast, framed) and within(framed, fast)
    assert within(hull.buffer(d, quad_segs=32), fast)
    assert within(fast, hull.buffer(d, join_style="mitre", mitre_limit=1e4))


def test_a_needle_notch_is_bevelled_not_mitred():
    # Unbevelled, the tip's mitre would reach d / sin(atan(1 / 60)) = 300 m at d = 5: the
    # tip runs into the bottom edge and the offset falls in two. Bevelled, it is one piece
    # within 8.2 % of d of the round offset.
    poly, d = needle_notch(), 5.0
    bevelled = offset(poly, d, bevel=True)
    rnd = poly.buffer(-d, quad_segs=32)
    assert keeps_distance(bevelled, poly, d)
    assert rnd.difference(bevelled.buffer(0.082 * d + 1e-6, join_style="mitre")).area < 1e-6
    assert len(bevelled.geoms) == 1
    assert len(offset(poly, d, bevel=False).geoms) == 2


def test_a_right_angle_notch_keeps_its_mitre_when_bevelled():
    # An L-shape's inner corner (25, 25) (a 90 degree turn, long edges) stays sharp: the
    # offset's corner is at (25 - 5, 25 - 5) exactly, as without bevels.
    L = Polygon([(0, 0), (50, 0), (50, 25), (25, 25), (25, 50), (0, 50)])
    off = offset(L, 5.0, bevel=True)
    assert (20.0, 20.0) in [tuple(map(float, c)) for c in off.geoms[0].exterior.coords]


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(regions(), st.floats(0.5, 20))
def test_bevelled_offsets_keep_the_distance_and_hold_the_mitre_offset(poly, d):
    off = offset(poly, d, bevel=True)
    assert off.is_valid and keeps_distance(off, poly, d)
    # Bevels only add to the mitre offset; trimmed teeth may take a band of TRIM_DEPTH * d.
    mitre = poly.buffer(-d, join_style="mitre", mitre_limit=1e4)
    # GEOS's mitre buffer of a valid polygon can cross itself (seen on a star at d = 13.3):
    # made valid before the difference.
    grown = shapely.make_valid(off.buffer(TRIM_DEPTH * d + 1e-6, join_style="mitre"))
    lost = mitre.difference(grown)
    assert lost.area <= 1e-6 * max(poly.area, 1.0)


def test_an_empty_offset_is_confirmed_by_the_round_then_the_mitre_offset(monkeypatch):
    import boustro.skeleton.offsets as sk

    # A 100 x 100 square at 60 m: the round offset is empty, so an empty skeleton offset is
    # right; at 10 m the mitre offset is the 80 x 80 square, so an empty one lost an event.
    square = box(0, 0, 100, 100)
    assert not sk._lost_event(square, 60.0)
    assert sk._lost_event(square, 10.0)
    # Above the vertex limit GEOS is not asked for the mitre offset: the empty result stands.
    monkeypatch.setattr(sk, "MITRE_CONFIRM_VERTICES", 4)
    assert not sk._lost_event(square, 10.0)
