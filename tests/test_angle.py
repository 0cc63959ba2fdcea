"""The angle search (boustro.angle): the lattice estimate ranks angles, full plans decide;
the fast search against the exhaustive one (every candidate planned) on every shared case."""

from __future__ import annotations

import pytest

import boustro
from boustro.angle import choose_angle, estimate
from boustro.formats import read_rings
from boustro.frame import SweepFrame
from boustro.planner import north_of, spaces_for
from boustro.region import prepare_region
from boustro.wind import Vehicle, Wind
from conftest import rect, region, shared

CASES = ["a_L_2holes", "b_convex", "c_comb3", "d_5holes"]


def test_estimate_of_a_rectangle_by_hand():
    # 200 x 100 m, margin 0, spacing 10, east-west legs (90 deg): 10 rows of 200 m (less the
    # free space's 0.3 mm shrink) at 10 m/s is 200 s; 9 leg changes, each 10 m of connection
    # (1 s) and two right-angle corners (v / (2 a) = 10 / 5 = 2 s): 27 s.
    reg = region(rect(0, 0, 200, 100))
    s = boustro.Settings(10, margin=0)
    free = spaces_for(reg, s).free
    frame = SweepFrame(90.0)
    t = estimate(frame.geom_to_sweep(free), 10, frame, Wind(0, 0), Vehicle(10, acceleration=2.5))
    assert t == pytest.approx(200 + 27, abs=0.05)


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("wind", [Wind(0, 0), Wind(8, 45)], ids=["calm", "8 m/s from NE"])
def test_fast_search_is_within_half_a_percent_of_the_exhaustive(name, wind):
    """The issue's bound: the fast search's choice costs at most 0.5 % more than the
    exhaustive search's (it is the same angle on most of these; the bound is what holds)."""
    reg, frame = prepare_region(read_rings(shared("cases", f"{name}.geojson")))
    north = north_of(reg, frame)
    s, veh = boustro.Settings(10, margin=5), Vehicle(15)
    fast = choose_angle(reg, s, wind, veh, north=north)
    full = choose_angle(reg, s, wind, veh, north=north, exhaustive=True)
    assert fast.time.total <= 1.005 * full.time.total
    assert fast.evaluated < full.evaluated


def test_candidates_planned_on_two_processes_give_the_same_choice():
    import threading

    if threading.active_count() > 1:
        pytest.skip("other threads in this process: the search plans one after another")
    reg, frame = prepare_region(read_rings(shared("cases", "d_5holes.geojson")))
    north = north_of(reg, frame)
    s, veh = boustro.Settings(10, margin=5), Vehicle(15)
    one = choose_angle(reg, s, Wind(0, 0), veh, north=north, workers=1)
    two = choose_angle(reg, s, Wind(0, 0), veh, north=north, workers=2)
    assert two.rows[0].angle == one.rows[0].angle
    assert two.time.total == pytest.approx(one.time.total)
    assert two.plan.check.ok
