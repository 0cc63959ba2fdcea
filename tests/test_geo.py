"""Projection to local metres and back."""

from __future__ import annotations

import math

import numpy as np
import pytest

from boustro.errors import InvalidRegion
from boustro.geo import check_lonlat, lonlat_frame


@pytest.mark.parametrize(("lon", "lat"), [(23.8, 61.5), (-90.1, 41.5), (179.9, -16.0),
                                          (10.0, 88.5), (0.0, 0.0), (-70.0, -75.0)])
def test_round_trip_within_a_millimetre_over_50_km(lon, lat):
    # A 50 km square around (lon, lat): 0.45 deg of latitude, scaled longitude.
    dlat = 0.45 / 2
    dlon = dlat / max(math.cos(math.radians(lat)), 0.05)
    g = np.linspace(-1, 1, 21)
    pts = np.array([(lon + a * dlon, lat + b * dlat) for a in g for b in g])
    pts[:, 0] = (pts[:, 0] + 180) % 360 - 180
    frame = lonlat_frame(pts)
    back = frame.to_source(frame.to_local(pts))
    dlon_m = (back[:, 0] - pts[:, 0]) * 111_320 * np.cos(np.radians(pts[:, 1]))
    dlat_m = (back[:, 1] - pts[:, 1]) * 110_540
    assert np.max(np.hypot(dlon_m, dlat_m)) < 1e-3


def test_distances_are_true_metres_not_web_mercator():
    # 0.001 deg of longitude at 61.5 N is 111320 * cos(61.5) * 0.001 = 53.2 m (Web Mercator
    # would say 111.3 m).
    pts = np.array([(23.800, 61.5), (23.801, 61.5)])
    xy = lonlat_frame(pts).to_local(pts)
    assert np.hypot(*(xy[1] - xy[0])) == pytest.approx(53.25, abs=0.1)


def test_antimeridian_region_is_contiguous():
    pts = np.array([(179.99, 10.0), (-179.99, 10.0), (-179.99, 10.01), (179.99, 10.01)])
    frame = lonlat_frame(pts)
    xy = frame.to_local(pts)
    assert np.ptp(xy[:, 0]) < 3000  # about 2.2 km, not the whole world
    assert np.allclose(frame.to_source(xy), pts, atol=1e-9)


def test_grid_north_is_zero_at_the_centre_of_the_frame():
    pts = np.array([(23.8, 61.5), (23.9, 61.6)])
    frame = lonlat_frame(pts)
    c = frame.to_local(np.array([[23.85, 61.55]]))[0]
    assert abs(frame.grid_north(*c)) < 1e-6


def test_latitude_out_of_range_hints_at_swapped_axes():
    with pytest.raises(InvalidRegion, match="swapped") as e:
        check_lonlat([("feature 0, ring 0 (outer)", np.array([(61.5, 23.8), (61.6, 123.8),
                                                              (61.7, 23.9)]))])
    assert e.value.vertex == 1
