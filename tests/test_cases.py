"""The shared and reference regions: every plan keeps out of every zone's margin, stays inside
the boundary and covers at least 99 % of the free space. The oracle here is shapely directly,
not the planner's own check."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, MultiLineString

import boustro
from boustro.formats import read_rings
from boustro.geo import GeoFrame
from boustro.planner import north_of
from boustro.region import prepare_region
from conftest import SHARED, shared

CASES = ["a_L_2holes", "b_convex", "c_comb3", "d_5holes"]
# GPL-3, so read from ../shared and not copied (see tests/data/PROVENANCE.md).
REFERENCE = sorted(p.name for p in (SHARED / "reference" / "regions").glob("*.txt")) or [
    pytest.param(None, marks=pytest.mark.skip(
        reason="the GPL-3 reference regions are read from ../shared, which is not there"))]


def assert_safe(p: boustro.Plan, margin: float) -> None:
    path = MultiLineString([LineString(part) for part in p.parts])
    assert p.region.outline.buffer(1e-3).covers(path)
    for z in p.region.zones:
        m = margin if z.margin is None else z.margin
        assert shapely.distance(z.polygon, path) >= m - 1e-3, z.ring.label
    sweep = MultiLineString([leg.line for leg in p.legs]
                            + [pc.line for pc in p.pieces if pc.kind == "connection"])
    assert shapely.distance(p.region.outline.boundary, sweep) >= p.settings.inner_margin - 1e-3
    # Buffer segment by segment: GEOS's buffer of a long zig-zag line can come out invalid.
    segs = [LineString(part[i : i + 2]) for part in p.parts for i in range(len(part) - 1)]
    swath = shapely.union_all(shapely.buffer(segs, p.settings.spacing / 2))
    coverage = p.free_space.intersection(swath).area / p.free_space.area
    assert coverage >= 0.99


@pytest.mark.parametrize("angle", [0, 90, 37])
@pytest.mark.parametrize("name", [f"{c}{ext}" for c in CASES
                                  for ext in (".local.geojson", ".geojson")])
def test_shared_case(name, angle):
    region, frame = prepare_region(read_rings(shared("cases", name)))
    p = boustro.plan(region, boustro.Settings(10, margin=5, angle=angle),
                     north=north_of(region, frame))
    assert p.check.ok
    assert p.angle == pytest.approx(angle % 180, abs=1e-6)
    assert_safe(p, 5)


@pytest.mark.parametrize("name", REFERENCE)
def test_reference_region(name):
    region, _ = prepare_region(read_rings(shared("reference", "regions", name)))
    size = max(np.ptp(region.outline.exterior.coords if hasattr(region.outline, "exterior")
                      else np.vstack([g.exterior.coords for g in region.outline.geoms]), axis=0))
    spacing = 10.0 if size >= 100 else size / 20
    margin = spacing / 2 if size < 100 else 2.0
    for angle in (0, 90, 37):
        p = boustro.plan(region, boustro.Settings(spacing, margin=margin, angle=angle))
        assert_safe(p, margin)


@pytest.mark.parametrize("angle", [0, 90, 37])
def test_real_field_with_three_holes_from_lonlat(angle):
    region, frame = prepare_region(read_rings(shared("reference", "fields", "ee_field_130.wkt")))
    assert len(region.zones) == 3
    assert region.outline.area == pytest.approx(19600, rel=0.02)  # 1.96 ha per its README
    p = boustro.plan(region, boustro.Settings(10, margin=5, angle=angle),
                     north=north_of(region, frame))
    assert_safe(p, 5)


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("angle", [0, 37])
def test_lonlat_and_local_files_give_the_same_plan(name, angle):
    """The lon/lat file and the local-metre file of a case plan the same legs within 1 cm."""
    local_rings = read_rings(shared("cases", f"{name}.local.geojson"))
    r_loc, f_loc = prepare_region(local_rings)
    r_ll, f_ll = prepare_region(read_rings(shared("cases", f"{name}.geojson")))
    s = boustro.Settings(10, margin=5, angle=angle)
    p_loc = boustro.plan(r_loc, s, north=north_of(r_loc, f_loc))
    p_ll = boustro.plan(r_ll, s, north=north_of(r_ll, f_ll))
    assert len(p_ll.legs) == len(p_loc.legs)
    to_case = GeoFrame("EPSG:4326", local_rings.crs)
    a = np.array([[leg.start, leg.end] for leg in p_ll.legs]).reshape(-1, 2)
    a = to_case.to_local(f_ll.to_source(a))
    b = np.array([[leg.start, leg.end] for leg in p_loc.legs]).reshape(-1, 2)
    # Compare legs as unordered segments (ties in the route may fly one the other way).
    a, b = a.reshape(-1, 2, 2), b.reshape(-1, 2, 2)
    for seg in a:
        fwd = np.hypot(*(b - seg).transpose(2, 0, 1)).max(axis=1)
        rev = np.hypot(*(b - seg[::-1]).transpose(2, 0, 1)).max(axis=1)
        assert min(fwd.min(), rev.min()) < 0.01
