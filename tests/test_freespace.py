"""The free space's simplified copy of a digitised region (:func:`boustro.freespace.
within_region`): fewer vertices, and spaces that keep the margins of the region as given."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

import boustro
from boustro.freespace import SIMPLIFY_FROM, within_region
from boustro.planner import spaces_for
from noisy import digitise, rect


def _vertices(region: boustro.Region) -> int:
    return sum(len(b.coords) for b in region.boundaries) + sum(len(z.ring.coords)
                                                               for z in region.zones)


def _keeps_margins(region: boustro.Region, free, margin: float) -> None:
    """``free`` lies at least ``margin`` inside every boundary and outside every zone of
    ``region``, by shapely's round erosion and distances (1 mm slack)."""
    eroded = region.outline.buffer(-margin + 1e-3)
    assert eroded.covers(free)
    for z in region.zones:
        assert shapely.distance(z.polygon, free) >= margin - 1e-3


def test_a_clean_region_is_used_as_it_is():
    region = boustro.region_from_polygon(rect(0, 0, 300, 200), [rect(100, 50, 150, 90)])
    assert within_region(region, boustro.Settings(10, margin=5)) is region


def test_a_gnss_walk_simplifies_to_its_corners_and_keeps_its_margins():
    # An L of 400 x 300 m with a 40 m shed, walked with a vertex every 0.2 m and 3 cm of
    # noise: 7,700 vertices. Within 0.25 m (5 % of the 5 m margin) the copy keeps its corners
    # and few more; the free space built on it keeps 5 m from the rings as walked.
    outer = np.array([(0, 0), (400, 0), (400, 150), (200, 150), (200, 300), (0, 300)], float)
    region = digitise(outer, [rect(80, 60, 120, 100)], sigma=0.03, step=0.2, seed=1)
    settings = boustro.Settings(10, margin=5)
    work = within_region(region, settings)
    assert _vertices(region) > 7000
    assert _vertices(work) < 0.02 * _vertices(region)
    assert region.outline.buffer(1e-9).covers(work.outline)
    zones = shapely.union_all([z.polygon for z in work.zones])
    assert all(zones.buffer(1e-9).covers(z.polygon) for z in region.zones)
    _keeps_margins(region, spaces_for(region, settings).free, 5.0)


def test_a_zone_with_an_island_is_kept():
    # A pond (a zone) with an island to survey in it, both densely digitised: the pond keeps
    # its rings (its island's edge is a boundary of the survey area inside the zone).
    pond = digitise(rect(0, 0, 100, 80), [], sigma=0.02, step=0.2).boundaries[0].coords
    island = rect(30, 30, 60, 50)
    raw = [boustro.RawRing(rect(-100, -100, 200, 180), "field", kind="boundary", group=0),
           boustro.RawRing(pond, "pond", kind="exclusion", group=1),
           boustro.RawRing(island, "island", kind="exclusion", group=1, hole=True)]
    region = boustro.build_region(raw)
    assert region.zones[0].islands and len(region.zones[0].ring.coords) > SIMPLIFY_FROM
    work = within_region(region, boustro.Settings(10, margin=5))
    assert work.zones[0] is region.zones[0]


@settings(max_examples=15, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000), sigma=st.floats(0.005, 0.1), step=st.floats(0.2, 1.0),
       margin=st.floats(1.0, 8.0))
def test_the_free_space_of_a_digitised_region_keeps_the_margins_of_the_rings_given(
        seed, sigma, step, margin):
    outer = np.array([(0, 0), (240, 0), (240, 90), (120, 90), (120, 180), (0, 180)], float)
    zones = [rect(40, 40, 70, 70), np.array([(160, 20), (200, 30), (180, 60)], float)]
    try:
        region = digitise(outer, zones, sigma=sigma, step=step, seed=seed)
    except ValueError:  # (the noise kept making a ring cross itself)
        return
    settings_ = boustro.Settings(10, margin=margin)
    work = within_region(region, settings_)
    assert _vertices(work) <= _vertices(region)
    spaces = spaces_for(region, settings_)
    assert not spaces.free.is_empty and math.isfinite(spaces.free.area)
    _keeps_margins(region, spaces.free, margin)
    _inside_and_clear(region, spaces.transit, margin)


def _inside_and_clear(region: boustro.Region, transit, margin: float) -> None:
    """``transit`` lies inside ``region``'s boundaries and ``margin`` clear of its zones."""
    assert region.outline.buffer(1e-6).covers(transit)
    for z in region.zones:
        assert shapely.distance(z.polygon, transit) >= margin - 1e-3


@pytest.mark.parametrize(("sigma", "share"), [(0.5, 0.3), (1.0, 0.6), (2.0, 0.9)])
def test_the_transit_space_of_a_digitised_wall_is_simplified(sigma, share):
    # One vertex every 2 m, sigma 0.5-2 m: within 0.25 m the outer ring keeps over half of its
    # 420 vertices (the free space is built on it as it is); within the transit space's 1 m
    # it keeps under a third, under 0.6 and under 0.9 of them, and the transit space,
    # simplified, still lies in the field and clear of the zone's margin.
    outer = np.array([(0, 0), (240, 0), (240, 90), (120, 90), (120, 180), (0, 180)], float)
    region = digitise(outer, [rect(40, 40, 70, 70)], sigma=sigma, seed=3)
    settings_ = boustro.Settings(10, margin=5)
    assert within_region(region, settings_) is region
    spaces = spaces_for(region, settings_)
    (transit,) = spaces.transit.geoms
    assert len(transit.exterior.coords) < share * len(region.boundaries[0].coords)
    _inside_and_clear(region, spaces.transit, 5.0)
