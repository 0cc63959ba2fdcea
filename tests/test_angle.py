"""The angle search (boustro.angle): the lattice estimate ranks angles, full plans decide;
the fast search against the exhaustive one (every candidate planned) on every shared case."""

from __future__ import annotations

import numpy as np
import pytest

import boustro
from boustro.angle import _end_shifts, choose_angle, estimate
from boustro.flight import launch_for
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


def test_end_shifts_of_overlapping_intervals_by_hand():
    # Row 0 [0, 10] overlaps row 1's [2, 5] and [7, 12]: a split, so both pairs count 0 (not
    # 3.5 and 4.5, the ends' mean moves). Row 1's [12.5, 14] overlaps nothing; row 2 is
    # empty; row 3's [11, 13] touches only an empty row. Touching ends ([10, 12] after
    # [0, 10]) are no overlap.
    rows = [np.array([[0.0, 10.0]]), np.array([[2.0, 5.0], [7.0, 12.0], [12.5, 14.0]]),
            np.zeros((0, 2)), np.array([[11.0, 13.0]])]
    assert _end_shifts(rows).tolist() == [0.0, 0.0]
    assert _end_shifts([np.array([[0.0, 10.0]]), np.array([[10.0, 12.0]])]).tolist() == []
    # One to one: [0, 10] then [2, 13] (ends move 2 and 3: 2.5), then [1, 13] (1 and 0: 0.5);
    # and a merge above: [1, 13] and [20, 30] both under [0, 40] count 0.
    rows = [np.array([[0.0, 10.0]]), np.array([[2.0, 13.0]]),
            np.array([[1.0, 13.0], [20.0, 30.0]]), np.array([[0.0, 40.0]])]
    assert _end_shifts(rows).tolist() == [2.5, 0.5, 0.0, 0.0]


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("wind, home", [(Wind(0, 0), False), (Wind(8, 45), False),
                                        (Wind(8, 45), True), (Wind(5, 200), True)],
                         ids=["calm", "8 m/s from NE", "8 m/s from NE, from home",
                              "5 m/s from SSW, from home"])
def test_fast_search_is_within_half_a_percent_of_the_exhaustive(name, wind, home):
    """The issue's bound: the fast search's choice costs at most 0.5 % more than the
    exhaustive search's (it is the same angle on most of these; the bound is what holds),
    also from a launch point 30 m off the field's south-west corner, where the home transits
    count in every plan's time."""
    reg, frame = prepare_region(read_rings(shared("cases", f"{name}.geojson")))
    north = north_of(reg, frame)
    s, veh = boustro.Settings(10, margin=5), Vehicle(15)
    x0, y0, _, _ = reg.outline.bounds
    launch = launch_for(reg, s, (x0 - 30, y0 - 30)) if home else None
    fast = choose_angle(reg, s, wind, veh, north=north, launch=launch)
    full = choose_angle(reg, s, wind, veh, north=north, exhaustive=True, launch=launch)
    assert fast.time.total <= 1.005 * full.time.total
    assert fast.evaluated < full.evaluated


def test_the_thorough_search_plans_every_refinement_angle():
    # a_L_2holes at 15 m in 6 m/s from 300 degrees (14 m/s): its plan time jumps between
    # angles half a degree apart (bench-search). Planning all four angles of each refinement
    # lands within half a percent of the exhaustive search, and never behind the fast
    # search. (Before flights without a launch point flew back to their start, the fast
    # search missed by over 5 % here; with the way back counted it is within 1 %.)
    reg, _ = prepare_region(read_rings(shared("cases", "a_L_2holes.local.geojson")))
    s, veh, wind = boustro.Settings(15, margin=5), Vehicle(14), Wind(6, 300)
    fast = choose_angle(reg, s, wind, veh)
    thorough = choose_angle(reg, s, wind, veh, mode="thorough")
    full = choose_angle(reg, s, wind, veh, exhaustive=True)
    assert thorough.time.total <= fast.time.total + 1e-6
    assert thorough.time.total <= 1.005 * full.time.total
    assert fast.evaluated < thorough.evaluated < full.evaluated


class _StubPool:
    """Stands in for the processes: records whether they were started."""

    def __init__(self) -> None:
        self.pool, self.started = None, False

    def start(self) -> bool:
        self.started, self.pool = True, object()
        return True

    def plans(self, angles):
        return [(a, None, 1.0) for a in angles]


@pytest.mark.parametrize(("took", "started"), [((0.05, 0.01), False), ((0.05, 0.06), True),
                                               ((0.05, 0.06, 0.03), False)])
def test_the_processes_start_once_every_plan_so_far_was_slow(took, started):
    from boustro.angle import SLOW_PLAN_S, _Candidates, _Survey

    assert 0.01 < SLOW_PLAN_S <= 0.05  # the premise of the cases: 10 ms quick, 50 ms slow
    survey = _Survey(None, None, None, 0.0, None, "auto", 0.0, None, Wind(0, 0), Vehicle())
    cands = _Candidates(survey, None, 8)
    cands.took = list(took)
    pool = _StubPool()
    cands.prefetcher(pool)([10.0, 20.0])
    assert pool.started == started
    assert sorted(cands.cache) == ([10.0, 20.0] if started else [])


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
