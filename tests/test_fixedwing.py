"""Fixed-wing surveys: straight lines, turns of the radius, the curvature check, take-off and
landing items (parsed by pymavlink and MAVSDK)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString

import boustro
from boustro.check import CHORD, CURVATURE_ALLOWANCE, sharpest_stretch
from boustro.fixedwing import Line, ordered_lines
from boustro.main import main
from boustro.turns import STEP, dubins_lengths, dubins_paths
from boustro.wind import Vehicle, Wind, flight_time
from conftest import shared, tightest_radius


def test_a_right_angle_in_no_length_turns_a_quarter_too_much():
    # Worked by hand: two 10 m segments meeting at 90 degrees; the stretch through the one
    # vertex has no length, so it turns pi/2 beyond what any radius allows.
    excess, _, _ = sharpest_stretch(np.array([[0, 0], [10, 0], [10, 10]], float), 25.0)
    assert excess == pytest.approx(math.pi / 2)


def test_a_turn_of_the_radius_scores_at_most_one_step():
    _, pts = dubins_paths((0, 0), 0.0, (0, 60), math.pi, 25.0)[0]
    excess, _, _ = sharpest_stretch(pts, 25.0 * CHORD)
    assert excess <= STEP + 1e-9
    # The same arc judged for a radius twice as large fails: it turns too fast for it.
    assert sharpest_stretch(pts, 50.0 * CHORD)[0] > CURVATURE_ALLOWANCE


@settings(max_examples=200, deadline=None)
@given(st.floats(-200, 200), st.floats(-200, 200), st.floats(-4, 4), st.floats(-4, 4),
       st.floats(5, 60))
def test_vectorised_dubins_lengths_are_the_shortest_word(x, y, h0, h1, r):
    words = dubins_paths((0, 0), h0, (x, y), h1, r)
    assert float(dubins_lengths(np.zeros(2), h0, np.array([x, y]), h1, r)) == pytest.approx(
        words[0][0], rel=1e-9, abs=1e-9)


def test_racetrack_lines_closer_than_two_radii_fly_alternately():
    # Ten parallel lines 10 m apart, open at both ends, R = 25: turning onto the next line
    # (an omega, ~2.6 R loops) is longer than onto one five lines over (a half circle), so
    # the order skips lines, and no two lines flown in a row are neighbours.
    lines = [Line((0.0, 10.0 * k), (300.0, 10.0 * k), True, True, 0) for k in range(10)]
    order = ordered_lines(lines, 25.0, 30.0)
    ys = [line.start[1] for line in order]
    gaps = np.abs(np.diff(ys))
    assert sorted(ys) == [10.0 * k for k in range(10)]
    assert (gaps >= 20.0 - 1e-9).sum() >= len(gaps) - 1  # at most one neighbour step


def _plan(name: str, vehicle: str, **extra):
    region = boustro.prepare_region(boustro.read_rings(shared("cases", f"{name}.local.geojson")))[0]
    veh = Vehicle(15.0, vehicle, turn_radius=25.0 if vehicle == "fixed-wing" else None)
    p = boustro.plan(region, boustro.Settings(10, margin=5, angle=extra.get("angle", 75.0)),
                     turn_radius=25.0 if vehicle == "fixed-wing" else None,
                     turnaround=30.0 if vehicle == "fixed-wing" else 0.0, vehicle=veh)
    return p, flight_time(p, Wind(), veh).total


def test_convex_field_fully_covered_by_straight_lines_within_one_and_a_half_multirotors():
    fw, t_fw = _plan("b_convex", "fixed-wing")
    _, t_mr = _plan("b_convex", "multirotor")
    assert fw.check.coverage >= 0.999
    assert all(not leg.via for leg in fw.legs)  # straight: no step off the line
    assert t_fw <= 1.5 * t_mr
    for path in fw.parts:
        assert tightest_radius(path) >= 25 - 0.01
        assert sharpest_stretch(path, 0.9 * 25 * CHORD)[0] <= STEP + 1e-9


def _survey(name: str, **options):
    from boustro.app import SurveyOptions, SurveyRequest, plan_survey

    rings = boustro.read_rings(shared("cases", f"{name}.local.geojson"))
    result = plan_survey(SurveyRequest(rings, SurveyOptions(spacing=10, margin=5, speed=15,
                                                            **options)))
    return result.plan, result.report["estimated_time_s"]


def test_five_zones_field_at_radius_25_the_issues_must_show():
    """d_5holes, --spacing 10 --margin 5 --vehicle fixed-wing --turn-radius 25 --speed 15
    (the automatic angle): 95 % of the free space seen by camera-on legs, every stretch
    flyable at 0.9 R, no margin entered, inside the fence, at most 2.5 multirotor times."""
    p, t_fw = _survey("d_5holes", vehicle="fixed-wing", turn_radius=25.0)
    _, t_mr = _survey("d_5holes")
    assert p.check.coverage >= 0.95
    assert t_fw <= 2.5 * t_mr
    zones = [z.polygon for z in p.region.zones]
    for path in p.parts:
        line = LineString(path)
        assert min(line.distance(z) for z in zones) >= 5 - 1e-3
        assert sharpest_stretch(path, 0.9 * 25 * CHORD)[0] <= STEP + 1e-9
        assert p.fence.buffer(1e-3).covers(line.buffer(p.settings.fence_margin - 1e-3))
    assert all(not leg.via for leg in p.legs)


def _mission(tmp_path: Path, vehicle: str, *extra: str):
    out = tmp_path / "m.waypoints"
    assert main(["plan", str(shared("cases", "b_convex.local.geojson")), "-o", str(out),
                 "-o", str(tmp_path / "m.plan"), "--spacing", "10", "--altitude", "80",
                 "--vehicle", vehicle, "--turn-radius", "25", "--speed", "15", "-q",
                 *extra]) == 0
    return out


@pytest.mark.parametrize(("vehicle", "up", "down"), [("fixed-wing", 22, 21), ("vtol", 84, 85)])
def test_take_off_and_landing_items_load_in_pymavlink_and_mavsdk(tmp_path, mavsdk_system,
                                                                 vehicle, up, down):
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw
    from pymavlink import mavwp

    out = _mission(tmp_path, vehicle, "--home=0,0", "--wind-speed", "5", "--wind-from", "200")
    loader = mavwp.MAVWPLoader()
    loader.load(str(out))
    items = [loader.wp(i) for i in range(loader.count())]
    cmds = [w.command for w in items]
    assert cmds[1] == up and cmds[-1] == down
    assert cmds[-3] == 189 and cmds[-2] == 16  # the landing sequence, the approach's start
    approach, land = items[-2], items[-1]
    assert (items[1].x, items[1].y) == pytest.approx((land.x, land.y), abs=1e-7)
    # The approach comes in from downwind: from home, the wind (from 200 degrees) blows
    # from the south-south-west, so the approach's start lies to the north-north-east.
    north = (approach.x - land.x) * 111_320
    east = (approach.y - land.y) * 111_320 * math.cos(math.radians(land.x))
    bearing = math.degrees(math.atan2(east, north)) % 360
    assert bearing == pytest.approx(20.0, abs=1.0)
    assert math.hypot(north, east) == pytest.approx(200.0, rel=0.01)
    if vehicle == "fixed-wing":
        assert items[1].param1 == 15.0 and approach.z == pytest.approx(20.0)
    data = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(tmp_path / "m.plan"))
    assert [m.command for m in data.mission_items][-3:] == [189, 16, down]
    plan = json.loads((tmp_path / "m.plan").read_text())
    assert plan["mission"]["vehicleType"] == (1 if vehicle == "fixed-wing" else 20)


def test_landing_without_a_launch_point_comes_back_to_the_take_off(tmp_path):
    out = _mission(tmp_path, "fixed-wing")
    rows = [r.split("\t") for r in out.read_text().splitlines()[1:]]
    cmds = [int(r[3]) for r in rows]
    assert cmds[1] == 22 and cmds[-1] == 21 and 20 not in cmds
    assert rows[1][8:10] == rows[-1][8:10]


def test_a_fixed_wing_mission_over_the_autopilots_items_is_refused_by_name(tmp_path, capsys):
    out = tmp_path / "m.plan"
    assert main(["plan", str(shared("cases", "b_convex.local.geojson")), "-o", str(out),
                 "--spacing", "10", "--altitude", "80", "--vehicle", "fixed-wing",
                 "--turn-radius", "25", "--speed", "15", "--max-items", "100", "-q"]) == 2
    err = capsys.readouterr().err
    assert "--max-items" in err and "over the 100 allowed" in err and "--endurance" not in err
    assert not out.exists()


def test_a_short_or_crosswind_final_approach_is_said():
    # Worked by hand: the flight's last segment runs 50 m due north into home; 200 m were
    # asked, and the wind blows from the east (90): a short approach, 90 degrees off the wind.
    from boustro.planner import _approach_warnings, _Flown

    path = np.array([[0.0, -300.0], [100.0, -100.0], [0.0, -50.0], [0.0, 0.0]])
    flown = _Flown((), (), (path,), ())
    said = _approach_warnings(flown, 200.0, 90.0, 0.0)
    assert len(said) == 2
    assert "50 m straight, not the 200 m" in said[0]
    assert "heads 0 degrees, 90 degrees off the wind (from 90)" in said[1]
    assert _approach_warnings(flown, 50.0, 0.0, 0.0) == []  # as asked, into the wind
    # From a launch point the first segment is the climb-out: 223.6 m towards 26.6 degrees.
    climb = _approach_warnings(flown, 200.0, 0.0, 0.0, climbs=True)
    assert len(climb) == 2 and "50 m straight" in climb[0]
    assert "take-off heads 27 degrees, 27 degrees off the wind" in climb[1]
