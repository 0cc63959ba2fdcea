"""The straight skeleton (boustro.skeleton.wavefront): exact shapes worked by hand, culled split
candidates, and (where compas_cgal is installed) CGAL's areas on random regions."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import Polygon, box
from skeleton_shapes import area_at, between_mitre_and_round, needle_notch, regions  # noqa: F401

from boustro.skeleton import (
    straight_skeleton,
    wavefront_area,
)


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


@given(regions(), st.floats(0.5, 20))
def test_culled_split_candidates_give_the_same_offset(poly, d):
    """Culling (an R-tree of the lines each reflex vertex can reach by ``d``) changes how
    the split candidates are found, not the wavefront: same offset as trying every line."""
    culled = straight_skeleton(poly, until=d, cull=True)
    full = straight_skeleton(poly, until=d, cull=False)
    a, b = wavefront_area(culled, d), wavefront_area(full, d)
    assert a.symmetric_difference(b).area <= 1e-7 * max(poly.area, 1.0)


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
