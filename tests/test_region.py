"""Rings to region: nesting parity, orientation, cleaning, located errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from boustro import InvalidRegion, RawRing, build_region
from boustro.geometry import signed_area
from conftest import rect


def raw(coords, label="r", **kw) -> RawRing:
    return RawRing(np.asarray(coords, float), label, **kw)


def test_nesting_depth_0_to_3_with_mixed_orientation():
    # Depth 0 boundary (clockwise as given), depth 1 zone (counter-clockwise as given),
    # depth 2 island (clockwise), depth 3 zone inside the island; given in shuffled order.
    b = rect(0, 0, 100, 100)[::-1]
    z = rect(10, 10, 90, 90)
    island = rect(20, 20, 80, 80)[::-1]
    z2 = rect(40, 40, 60, 60)
    region = build_region([raw(z2, "z2"), raw(island, "island"), raw(b, "b"), raw(z, "z")])
    assert [r.label for r in region.boundaries] == ["b"]
    assert sorted(zn.ring.label for zn in region.zones) == ["z", "z2"]
    zone = next(zn for zn in region.zones if zn.ring.label == "z")
    assert [i.label for i in zone.islands] == ["island"]
    # Orientation: boundaries counter-clockwise, zones clockwise, islands counter-clockwise.
    assert signed_area(region.boundaries[0].coords) > 0
    assert all(signed_area(zn.ring.coords) < 0 for zn in region.zones)
    assert signed_area(zone.islands[0].coords) > 0
    # Area worked by hand: 100^2 - (80^2 - 60^2) - 20^2 = 10000 - 2800 - 400.
    assert region.survey_area.area == pytest.approx(6800.0)


def test_open_linestring_rings_are_closed():
    b = rect(0, 0, 10, 10)
    region = build_region([raw(b, "open")])  # no closing point
    assert region.survey_area.area == pytest.approx(100.0)


def test_repeated_and_collinear_vertices_are_dropped():
    ring = [(0, 0), (0, 0), (5, 0), (10, 0), (10, 10), (10, 10), (0, 10), (0, 0)]
    region = build_region([raw(ring)])
    assert len(region.boundaries[0].coords) == 4


def test_zero_width_spike_is_dropped():
    ring = [(0, 0), (10, 0), (10, 5), (20, 5), (10, 5), (10, 10), (0, 10)]
    region = build_region([raw(ring)])
    assert region.survey_area.area == pytest.approx(100.0)
    assert len(region.boundaries[0].coords) == 4


def test_self_intersection_names_ring_vertex_and_crossing_point():
    bowtie = [(0, 0), (10, 10), (10, 0), (0, 10)]
    with pytest.raises(InvalidRegion) as e:
        build_region([raw(bowtie, "feature 3, ring 0 (outer)")])
    msg = str(e.value)
    assert "feature 3, ring 0 (outer)" in msg
    assert "crosses itself at (5, 5)" in msg
    assert e.value.vertex in (0, 2)


def test_fewer_than_three_distinct_points():
    with pytest.raises(InvalidRegion, match="fewer than 3 distinct points"):
        build_region([raw([(0, 0), (1, 1), (0, 0), (1, 1)], "two")])


def test_zero_area_ring():
    with pytest.raises(InvalidRegion, match="zero area"):
        build_region([raw([(0, 0), (1, 1), (2, 2), (3, 3)], "flat")])


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nan_and_infinite_coordinates(bad):
    with pytest.raises(InvalidRegion, match="NaN or infinite") as e:
        build_region([raw([(0, 0), (10, 0), (10, bad), (0, 10)], "r")])
    assert e.value.vertex == 2


def test_unlabelled_rings_that_cross_are_refused():
    a = rect(0, 0, 10, 10)
    b = rect(5, 5, 15, 15)
    with pytest.raises(InvalidRegion, match="crosses b"):
        build_region([raw(a, "a"), raw(b, "b")])


def test_rings_touching_at_a_point_are_accepted():
    b = rect(0, 0, 10, 10)
    z = [(0, 5), (3, 4), (3, 6)]  # touches the boundary at (0, 5)
    region = build_region([raw(b, "b"), raw(z, "z")])
    assert len(region.zones) == 1
    assert region.survey_area.area == pytest.approx(100.0 - 3.0)


def test_overlapping_zones_are_merged_with_a_warning():
    b = rect(0, 0, 100, 100)
    z1 = rect(10, 10, 40, 40)
    z2 = rect(30, 30, 60, 60)
    rings = [raw(b, "b", kind="boundary", group=0), raw(z1, "z1", kind="exclusion", group=1),
             raw(z2, "z2", kind="exclusion", group=2)]
    region = build_region(rings)
    assert len(region.zones) == 1
    assert any("merged" in w for w in region.warnings)
    assert region.survey_area.area == pytest.approx(10000 - (900 + 900 - 100))


def test_zone_outside_every_boundary_is_kept_clear_of_with_a_warning():
    # It takes nothing from the field, but its margin still counts (for a home transit, or a
    # leg near the boundary).
    b = rect(0, 0, 10, 10)
    z = rect(20, 20, 30, 30)
    region = build_region([raw(b, "b", kind="boundary", group=0),
                           raw(z, "far", kind="exclusion", group=1)])
    assert [zz.ring.label for zz in region.zones] == ["far"]
    assert region.survey_area.area == pytest.approx(100)
    assert any("far" in w and "outside" in w for w in region.warnings)


def test_zone_crossing_the_boundary_cuts_a_notch():
    b = rect(0, 0, 100, 100)
    z = rect(80, 40, 120, 60)
    region = build_region([raw(b, "b", kind="boundary", group=0),
                           raw(z, "notch", kind="exclusion", group=1)])
    assert region.survey_area.area == pytest.approx(10000 - 20 * 20)
    assert any("notch" in w for w in region.warnings)


def test_zone_with_its_own_margin_keeps_it():
    b = rect(0, 0, 100, 100)
    z = rect(40, 40, 60, 60)
    region = build_region([raw(b, "b", kind="boundary", group=0),
                           raw(z, "z", kind="exclusion", group=1, margin=12.5)])
    assert region.zones[0].margin == 12.5


def test_unknown_kind_is_named():
    with pytest.raises(InvalidRegion, match='unknown kind "lake"'):
        build_region([raw(rect(0, 0, 1, 1), "f", kind="lake", group=0)])


def test_everything_excluded_is_refused():
    b = rect(0, 0, 10, 10)
    z = rect(-1, -1, 11, 11)
    with pytest.raises(InvalidRegion, match="nothing left to survey"):
        build_region([raw(b, "b", kind="boundary", group=0),
                      raw(z, "z", kind="exclusion", group=1)])
