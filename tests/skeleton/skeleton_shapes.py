"""Regions and checks the skeleton's tests share: random star regions with holes, the bounds an
offset must lie between, a needle notch."""

from __future__ import annotations

import math

from hypothesis import strategies as st
from shapely.geometry import Polygon, box

from boustro.skeleton import (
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


def needle_notch(depth: float = 60.0) -> Polygon:
    """A 100 m square with a notch 2 m wide at the top edge, ``depth`` deep: its tip turns
    the boundary by 180 - 2 atan(1 / depth) degrees (178 at 60 m)."""
    return Polygon([(0, 0), (100, 0), (100, 100), (51, 100), (50, 100 - depth), (49, 100),
                    (0, 100)])
