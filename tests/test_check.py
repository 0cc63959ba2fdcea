"""The independent self-check (boustro.check) on its own: paths made by hand, not by the
planner, that break one invariant each, and the failure names what and where."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import LineString

import boustro
from boustro.check import check_plan
from boustro.model import Leg, Piece
from boustro.planner import spaces_for
from conftest import rect

FIELD = rect(0, 0, 200, 100)
SHED = rect(90, 40, 110, 60)


def _region() -> boustro.Region:
    return boustro.region_from_polygon(FIELD, [SHED])


def _check(legs, pieces=(), margin=5.0):
    reg = _region()
    s = boustro.Settings(10, margin=margin)
    free = spaces_for(reg, s).free
    parts = [np.vstack([np.array([leg.start, leg.end]) for leg in legs])]
    return check_plan(reg, s, free, tuple(legs), tuple(pieces), tuple(parts))


def test_a_leg_through_the_zones_margin_is_named():
    # y = 37 passes 3 m below the shed (y = 40): inside its 5 m margin.
    report = _check([Leg((10.0, 37.0), (190.0, 37.0), 0, 0)])
    assert not report.ok
    assert any("exclusion zone hole 1" in f and "3.000 m" in f and "margin 5 m" in f
               for f in report.failures), report.failures
    assert report.min_zone_clearance == 3.0


def test_a_leg_outside_the_boundary_is_named():
    # 30 m past x = 200, less the check's 1 mm slack.
    report = _check([Leg((10.0, 20.0), (230.0, 20.0), 0, 0)])
    assert not report.ok
    assert any("leaves the boundary for 29.999 m near (200.00, 20.00)" in f
               for f in report.failures)


def test_a_leg_in_the_boundary_margin_is_named():
    report = _check([Leg((2.0, 20.0), (150.0, 20.0), 0, 0)])
    assert any("comes 2.000 m from the boundary" in f for f in report.failures)


def test_a_clean_leg_passes_and_its_clearances_are_exact():
    # y = 20: 20 m above the boundary's edge y = 0, 20 m below the shed.
    report = _check([Leg((10.0, 20.0), (190.0, 20.0), 0, 0)])
    assert report.ok and report.failures == ()
    assert report.min_zone_clearance == 20.0 and report.min_boundary_clearance == 10.0


def test_a_transition_through_the_zone_fails():
    legs = [Leg((10.0, 20.0), (190.0, 20.0), 0, 0), Leg((190.0, 80.0), (10.0, 80.0), 1, 1)]
    cut = Piece("transition", np.array([[190.0, 20.0], [100.0, 50.0], [190.0, 80.0]]))
    reg = _region()
    s = boustro.Settings(10, margin=5)
    free = spaces_for(reg, s).free
    path = np.array([[10, 20], [190, 20], [100, 50], [190, 80], [10, 80]], float)
    report = check_plan(reg, s, free, tuple(legs), (cut,), (path,))
    assert not report.ok
    assert any("exclusion zone" in f for f in report.failures)
    assert any("transitions leave the free space" in f for f in report.failures)
    assert LineString(path).distance(reg.zones[0].polygon) == 0


def test_coverage_counts_the_legs_not_the_connections_along_the_boundary():
    # A 100 x 50 field, margin 5: free space x 5..95, y 5..45 (3600 m^2). Spacing 10, two
    # legs at y = 10 and y = 40 cover y 5..15 and 35..45 of it: 2 * 90 * 10 = 1800 m^2, half.
    # The connection up the east wall (x = 95, y 10..40) flies with the camera off: counted,
    # it would add x 90..95, y 15..35 (100 m^2, 2.8 points).
    reg = boustro.region_from_polygon(rect(0, 0, 100, 50))
    s = boustro.Settings(10, margin=5)
    free = spaces_for(reg, s).free
    legs = (Leg((5.0, 10.0), (95.0, 10.0), 0, 0), Leg((95.0, 40.0), (5.0, 40.0), 0, 1))
    conn = Piece("connection", np.array([[95.0, 10.0], [95.0, 40.0]]))
    path = np.array([[5.0, 10.0], [95.0, 10.0], [95.0, 40.0], [5.0, 40.0]])
    report = check_plan(reg, s, free, legs, (conn,), (path,))
    assert report.ok
    assert report.covered_area == pytest.approx(1800.0, abs=0.5)
    assert report.coverage == pytest.approx(0.5, abs=2e-4)
