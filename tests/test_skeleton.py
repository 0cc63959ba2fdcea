"""Straight skeleton and its offsets: exact cases worked by hand, properties on random
regions, and (where compas_cgal is installed) CGAL's areas."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from shapely.geometry import MultiPolygon, Polygon, box

from boustro.skeleton import (
    TRIM_DEPTH,
    keeps_distance,
    offset,
    outward,
    straight_skeleton,
    wavefront_area,
)


def between_mitre_and_round(result, area, d: float) -> bool:
    """The skeleton offset contains the unlimited-mitre offset and lies in the round erosion
    (up to a tolerance relative to the size): the property the tests hold it to."""
    if not result.is_valid:
        return False
    size = max(1.0, math.sqrt(max(area.area, 1e-12)))
    tol = 1e-6 * size
    mitre = area.buffer(-d, join_style="mitre", mitre_limit=1e4)
    rnd = area.buffer(-d, quad_segs=16)
    slack = tol * max(area.length, 1.0)
    if mitre.difference(result.buffer(tol, join_style="mitre")).area > slack:
        return False
    return result.difference(rnd.buffer(tol + d * 2e-3, join_style="mitre")).area <= slack



def area_at(poly, d):
    return wavefront_area(straight_skeleton(poly), d).area


def test_square():
    # Side 10: at d the square has side 10 - 2d, and vanishes at d = 5 (all four edge events
    # at the centre at once).
    sk = straight_skeleton(box(0, 0, 10, 10))
    assert wavefront_area(sk, 1).area == pytest.approx(64.0)
    assert wavefront_area(sk, 4.9).area == pytest.approx(0.04)
    assert wavefront_area(sk, 5.0).is_empty
    assert sk.node_times.max() == pytest.approx(5.0)


def test_rectangle_simultaneous_edge_events():
    # 20 x 10: (20 - 2d)(10 - 2d); both short edges collapse at d = 5 together.
    sk = straight_skeleton(box(0, 0, 20, 10))
    assert wavefront_area(sk, 2).area == pytest.approx(16 * 6)
    assert wavefront_area(sk, 5.0).is_empty
    assert sk.node_times.max() == pytest.approx(5.0)


def test_equilateral_triangle_all_events_at_one_point():
    s = 10.0
    tri = Polygon([(0, 0), (s, 0), (s / 2, s * math.sqrt(3) / 2)])
    r = s / (2 * math.sqrt(3))  # inradius: every event at the incentre at t = r
    sk = straight_skeleton(tri)
    assert sk.node_times.max() == pytest.approx(r)
    # Offset triangle has inradius r - d: area 3 sqrt(3) (r - d)^2.
    assert wavefront_area(sk, 1.0).area == pytest.approx(3 * math.sqrt(3) * (r - 1) ** 2)
    assert wavefront_area(sk, r + 1e-6).is_empty


def test_each_hole_goes_to_the_smallest_outer_ring_that_holds_it():
    # A 100 m frame round a 80 m hole, and in the hole an island of 40 m round a 10 m pond
    # (MultiPolygon). At 2 m: the frame 96 round a hole of 84, the island 36 round one of 14:
    # 96^2 - 84^2 + 36^2 - 14^2 = 2160 + 1100. The pond's ring lies inside both outer rings;
    # it belongs to the island's.
    frame = Polygon(box(0, 0, 100, 100).exterior.coords, [box(10, 10, 90, 90).exterior.coords])
    island = Polygon(box(30, 30, 70, 70).exterior.coords, [box(45, 45, 55, 55).exterior.coords])
    off = wavefront_area(straight_skeleton(MultiPolygon([frame, island])), 2)
    assert off.is_valid and len(off.geoms) == 2
    assert off.area == pytest.approx(2160 + 1100)
    small = min(off.geoms, key=lambda g: g.area)
    assert len(small.interiors) == 1 and Polygon(small.interiors[0]).area == pytest.approx(196)


def test_l_shape_keeps_the_reflex_corner_sharp():
    L = Polygon([(0, 0), (20, 0), (20, 10), (10, 10), (10, 30), (0, 30)])
    off = wavefront_area(straight_skeleton(L), 3)
    # By hand: L of arm widths 4, outer corners at 3: (3,3)-(17,3)-(17,7)-(7,7)-(7,27)-(3,27).
    expect = Polygon([(3, 3), (17, 3), (17, 7), (7, 7), (7, 27), (3, 27)])
    assert off.symmetric_difference(expect).area < 1e-9
    assert off.area == pytest.approx(14 * 4 + 4 * 20)


def test_square_with_square_hole():
    sq = box(0, 0, 100, 100).difference(box(40, 40, 60, 60))
    sk = straight_skeleton(sq)
    # Outer side 100 - 2d, hole side 20 + 2d.
    for d in (5, 15, 19):
        assert wavefront_area(sk, d).area == pytest.approx((100 - 2 * d) ** 2 - (20 + 2 * d) ** 2)
    assert wavefront_area(sk, 20.0 + 1e-6).is_empty


def test_region_that_splits_into_two():
    # Two 20 x 20 squares joined by a 6 m wide bridge: at d = 4 the bridge is gone.
    shape = shapely.union_all([box(0, 0, 20, 20), box(20, 7, 40, 13), box(40, 0, 60, 20)])
    off = wavefront_area(straight_skeleton(shape), 4)
    assert len(off.geoms) == 2
    assert off.area == pytest.approx(2 * 12 * 12)


def test_region_that_vanishes():
    assert offset(box(0, 0, 10, 4), 2.5).is_empty


def test_regular_64_gon():
    r = 50.0
    ring = [(r * math.cos(a), r * math.sin(a))
            for a in np.linspace(0, 2 * math.pi, 64, endpoint=False)]
    poly = Polygon(ring)
    apothem = r * math.cos(math.pi / 64)
    for d in (10, 40):
        # A regular 64-gon of apothem (apothem - d): area 64 a^2 tan(pi/64).
        a = apothem - d
        assert area_at(poly, d) == pytest.approx(64 * a * a * math.tan(math.pi / 64))


def test_two_parallel_edges_that_meet():
    # A 4 m wide strip with a 30 x 30 block: the strip's long edges meet at d = 2 and the
    # strip retracts at once; the block goes on.
    shape = shapely.union_all([box(0, 0, 30, 30), box(30, 13, 80, 17)])
    sk = straight_skeleton(shape)
    assert wavefront_area(sk, 2.5).area == pytest.approx(25 * 25)
    assert wavefront_area(sk, 1.0).area == pytest.approx(28 * 28 + 50 * 2, rel=1e-9)


def test_hole_whose_offset_merges_with_the_boundary():
    # Hole 4 m from the boundary: at d = 3 the two wavefronts have met (split events join the
    # hole's ring to the outer ring).
    shape = box(0, 0, 100, 100).difference(box(4, 40, 30, 60))
    sk = straight_skeleton(shape)
    off = wavefront_area(sk, 3)
    expect = shape.buffer(-3, join_style="mitre")
    assert off.symmetric_difference(expect).area < 1e-6
    assert len(off.interiors) == 0 if off.geom_type == "Polygon" else True


def test_outward_offset_of_a_zone():
    z = box(0, 0, 10, 10)
    grown = outward(z, 2)
    assert grown.symmetric_difference(box(-2, -2, 12, 12)).area < 1e-6
    concave = Polygon([(0, 0), (10, 0), (10, 10), (5, 4), (0, 10)])
    g = outward(concave, 1.5)
    # Between the round dilation and the mitre dilation.
    assert g.buffer(1e-9).contains(concave.buffer(1.5))
    assert concave.buffer(1.5, join_style="mitre", mitre_limit=1e4).buffer(1e-9).contains(g)


def test_arcs_and_node_times_are_exposed():
    sk = straight_skeleton(box(0, 0, 20, 10))
    arcs = sk.arcs
    assert len(arcs) >= 4
    corner = next(a for a in arcs if a.start == (0.0, 0.0))
    assert corner.end == pytest.approx((5.0, 5.0)) and corner.t_end == pytest.approx(5.0)


@st.composite
def regions(draw):
    """Star polygons (angles on a 0.5 degree grid, so vertices are distinct) with up to three
    quadrilateral holes."""
    n = draw(st.integers(4, 40))
    steps = sorted(draw(st.lists(st.integers(0, 719), min_size=n, max_size=n, unique=True)))
    ang = [k * math.pi / 360 for k in steps]
    rad = draw(st.lists(st.floats(30, 100), min_size=n, max_size=n))
    poly = Polygon([(r * math.cos(a), r * math.sin(a)) for a, r in zip(ang, rad, strict=True)])
    if not poly.is_valid or poly.area < 100:
        poly = box(-50, -50, 50, 50)
    for _ in range(draw(st.integers(0, 3))):
        cx, cy = draw(st.floats(-20, 20)), draw(st.floats(-20, 20))
        w = draw(st.floats(1, 8))
        hole = Polygon([(cx - w, cy - w), (cx + w, cy - 0.6 * w), (cx + 0.8 * w, cy + w),
                        (cx - w, cy + w)])
        if poly.contains(hole.buffer(0.5)):
            poly = poly.difference(hole)
    return poly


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
    from boustro.skeleton import _convex_outward, _framed_outward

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


@given(regions(), st.floats(0.5, 20))
def test_culled_split_candidates_give_the_same_offset(poly, d):
    """Culling (an R-tree of the lines each reflex vertex can reach by ``d``) changes how
    the split candidates are found, not the wavefront: same offset as trying every line."""
    culled = straight_skeleton(poly, until=d, cull=True)
    full = straight_skeleton(poly, until=d, cull=False)
    a, b = wavefront_area(culled, d), wavefront_area(full, d)
    assert a.symmetric_difference(b).area <= 1e-7 * max(poly.area, 1.0)


def needle_notch(depth: float = 60.0) -> Polygon:
    """A 100 m square with a notch 2 m wide at the top edge, ``depth`` deep: its tip turns
    the boundary by 180 - 2 atan(1 / depth) degrees (178 at 60 m)."""
    return Polygon([(0, 0), (100, 0), (100, 100), (51, 100), (50, 100 - depth), (49, 100),
                    (0, 100)])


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


def test_agrees_with_cgal_on_random_regions():
    cgal = pytest.importorskip("compas_cgal.straight_skeleton_2")
    rng = np.random.default_rng(11)
    checked = 0
    for _ in range(200):
        n = int(rng.integers(5, 40))
        ang = np.sort(rng.uniform(0, 2 * math.pi, n))
        rad = rng.uniform(30, 100, n)
        outer = np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
        poly = Polygon(outer)
        if not poly.is_valid:
            continue
        holes = []
        for _ in range(int(rng.integers(0, 3))):
            c = rng.uniform(-15, 15, 2)
            w = float(rng.uniform(2, 6))
            hole = np.array([(c[0] - w, c[1] - w), (c[0] - w, c[1] + w), (c[0] + 0.8 * w,
                             c[1] + w), (c[0] + w, c[1] - 0.6 * w)])  # clockwise
            if poly.contains(Polygon(hole).buffer(0.5)) and not any(
                    Polygon(hole).buffer(0.5).intersects(Polygon(h)) for h in holes):
                holes.append(hole)
        region = Polygon(outer, holes)
        d = float(rng.uniform(1, 20))
        mine = wavefront_area(straight_skeleton(region), d).area
        to3 = lambda a: [(float(x), float(y), 0.0) for x, y in a]  # noqa: E731
        theirs = cgal.offset_polygon_with_holes(to3(outer), [to3(h) for h in holes], d)
        area = sum(Polygon([p[:2] for p in o.points]).area
                   - sum(Polygon([p[:2] for p in h.points]).area for h in hs) for o, hs in theirs)
        assert mine == pytest.approx(area, rel=1e-6, abs=1e-6)
        checked += 1
    assert checked >= 150


def test_an_empty_offset_is_confirmed_by_the_round_then_the_mitre_offset(monkeypatch):
    import boustro.skeleton as sk

    # A 100 x 100 square at 60 m: the round offset is empty, so an empty skeleton offset is
    # right; at 10 m the mitre offset is the 80 x 80 square, so an empty one lost an event.
    square = box(0, 0, 100, 100)
    assert not sk._lost_event(square, 60.0)
    assert sk._lost_event(square, 10.0)
    # Above the vertex limit GEOS is not asked for the mitre offset: the empty result stands.
    monkeypatch.setattr(sk, "MITRE_CONFIRM_VERTICES", 4)
    assert not sk._lost_event(square, 10.0)
