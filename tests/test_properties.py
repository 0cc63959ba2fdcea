"""Property tests: random regions with random zones at random angles either plan and satisfy
every safety invariant (checked here with shapely, independently of the planner) or raise a
named error."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import HealthCheck, given, settings
from shapely.geometry import LineString, MultiLineString

import boustro
from boustro import InfeasiblePlan, InvalidRegion, RawRing, build_region
from strategies import survey


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(survey())
def test_random_regions_plan_safely_or_fail_by_name(case):
    outer, zs, spacing, margin, angle = case
    try:
        rings = [RawRing(outer, "outer")]
        rings += [RawRing(z, f"zone {i}", kind="exclusion", group=i + 1) for i, z in enumerate(zs)]
        rings[0] = RawRing(outer, "outer", kind="boundary", group=0)
        region = build_region(rings)
        p = boustro.plan(region, boustro.Settings(spacing, margin=margin, angle=angle))
    except (InvalidRegion, InfeasiblePlan):
        return
    assert p.check.ok
    path = MultiLineString([LineString(part) for part in p.parts])
    assert region.outline.buffer(1e-3).covers(path)
    for z in region.zones:
        assert shapely.distance(z.polygon, path) >= margin - 1e-3
    grown = p.free_space.buffer(1e-3)
    for leg in p.legs:
        assert grown.covers(leg.line)
    for piece in p.pieces:
        if piece.kind in ("connection", "transition"):
            assert grown.covers(piece.line)


def test_regression_comb_whose_prongs_vanish_in_the_margin():
    # Found by the fuzzer: the free space came out with a near-collinear step of 4e-16 m on
    # its top edge, which, after snapping heights, left a repeated vertex that broke the sweep.
    outer = np.array([[0, 0], [133.05629309, 0], [133.05629309, 17], [128.05629309, 17],
                      [128.05629309, 7], [88.65662039, 7], [88.65662039, 17], [83, 17],
                      [83, 7], [43, 7], [43, 17], [38, 17], [38, 7], [15, 7], [15, 17],
                      [10, 17], [10, 7], [5, 7], [5, 17], [0, 17]])
    region = build_region([RawRing(outer, "outer", kind="boundary", group=0)])
    p = boustro.plan(region, boustro.Settings(2.0, margin=3.375))
    assert p.check.ok and len(p.legs) >= 1
