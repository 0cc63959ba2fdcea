"""Sorties: the survey cut into battery-sized flights and mission-item budgets.

Hand-worked cuts on a rectangle (times by hand), a field with zones that needs exactly three
batteries, written and read back by json and MAVSDK, an item budget that forces a cut, and
the invariants: every sortie starts and ends at home, keeps every margin (shapely on the
flown polyline), and together they fly the single plan's legs.
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, example, given, settings
from shapely.geometry import LineString, MultiLineString

import boustro
from boustro.errors import InfeasiblePlan, InvalidSettings
from boustro.flight import launch_for
from boustro.main import main
from boustro.sorties import Battery, Budget, fewest_sorties, split_sorties
from boustro.wind import Vehicle, Wind
from conftest import shared
from strategies import survey
from test_flight import _case, _flown

CALM = Wind(0, 0)
#: 10 m/s and (nearly) no time lost speeding up, slowing down or in corners (its ramps take
#: 0.2 ms): the times below are lengths / 10.
FAST = Vehicle(10.0, acceleration=1e6, jerk=1e9, jerk_time=0.0)


def _rectangle(home=(0.0, 5.0)) -> boustro.Plan:
    """100 m x 40 m, spacing 10, no margin, legs east-west: four legs of 100 m at y = 5, 15,
    25, 35, flown from home at (0, 5): east, west, east, west."""
    reg = boustro.region_from_polygon([(0, 0), (100, 0), (100, 40), (0, 40)])
    s = boustro.Settings(10, margin=0, angle=90)
    return boustro.plan(reg, s, launch=launch_for(reg, s, home))


def _battery(usable_s: float, vertical: float = 10.0, model_error: float = 0.0) -> Battery:
    """A battery whose usable time is ``usable_s`` (20 % reserve); climb and descent to
    10 m at 10 m/s take 1 s each (no slow final metres, no time to reach the climb rate, no
    hold), and sorties are cut to the usable time less ``model_error``."""
    return Battery(usable_s / 60 / 0.8, 0.2, vertical, vertical, land_speed=vertical,
                   slow_alt=0.0, climb_accel=1e9, hold=0.0, model_error=model_error)


def test_the_cut_leaves_room_for_the_time_models_error():
    """28.5 s usable on the rectangle below: legs 0-1 (24 s) and 2-3 (28 s) fit. With 2 %
    for the model's error, sorties are cut to 28.5 / 1.02 = 27.94 s: 2-3 no longer fits,
    and no other two sorties do (test_rectangle_worked_by_hand), so legs 2 and 3 fly alone
    (24.2 s and 25.44 s)."""
    cut = [(s["first_leg"], s["last_leg"]) for s in dict(split_sorties(
        _rectangle(), CALM, FAST, battery=_battery(28.5), altitude=10).info)["sorties"]]
    assert cut == [(0, 1), (2, 3)]
    q = split_sorties(_rectangle(), CALM, FAST, battery=_battery(28.5, model_error=0.02),
                      altitude=10)
    assert [(s["first_leg"], s["last_leg"]) for s in dict(q.info)["sorties"]] == [
        (0, 1), (2, 2), (3, 3)]


def test_vertical_motion_by_hand():
    """ArduCopter's defaults from 40 m: climb 40 / 2.5 + 2.5 / 1 = 18.5 s, hold 2.2 s, descent
    to 10 m 30 / 1.5 + 1.5 / 2 = 20.75 s, the last 10 m at 0.5 m/s 20 s: 61.45 s."""
    assert Battery(8).vertical_s(40) == pytest.approx(61.45)
    assert Battery(8).planned_s == pytest.approx(8 * 60 * 0.8 / 1.02)


def test_rectangle_worked_by_hand():
    p = _rectangle()
    assert [(round(leg.start[1]), round(leg.end[1])) for leg in p.legs] == [
        (5, 5), (15, 15), (25, 25), (35, 35)]
    # Legs 10 s each, connections 1 s, climb + descent 2 s. Home to the leg starts: 0, 10.05,
    # 2, 10.44 s; leg ends home: 10, 1, 10.2, 3 s. With 40 s usable, one sortie (2 + 43 + 3 =
    # 48 s) is too long; cutting after leg 2 gives 2 + 21 + 1 = 24 s and 2 + 2 + 21 + 3 = 28
    # s (52 s); after leg 1, the second would need 2 + 10.05 + 32 + 3 = 47.05 s; after leg 3,
    # the first 2 + 32 + 10.2 = 44.2 s.
    q = split_sorties(p, CALM, FAST, battery=_battery(40), altitude=10)
    table = dict(q.info)["sorties"]
    assert [(s["first_leg"], s["last_leg"]) for s in table] == [(0, 1), (2, 3)]
    assert [s["time_s"] for s in table] == pytest.approx([24.0, 28.0], abs=0.01)
    assert [s["distance_m"] for s in table] == pytest.approx([220.0, 260.0], abs=0.01)
    assert dict(q.info)["estimated_time_s"] == pytest.approx(52.0, abs=0.01)


def test_one_sortie_fewer_is_priced_by_hand():
    """26 s usable on the rectangle above: legs 0-1 (24 s), leg 2 alone (2 + 2 + 10 + 10.2 =
    24.2 s) and leg 3 alone (2 + 10.44 + 10 + 3 = 25.44 s), as no two of legs 1-3 fit. Two
    sorties at best: after leg 0 the second needs 47.05 s, after leg 1 the longer 28 s, after
    leg 2 the first 44.2 s; so 28 s usable, 28 / 60 / 0.8 = 0.58 min of battery."""
    q = split_sorties(_rectangle(), CALM, FAST, battery=_battery(26), altitude=10)
    assert [(s["first_leg"], s["last_leg"]) for s in dict(q.info)["sorties"]] == [
        (0, 1), (2, 2), (3, 3)]
    assert dict(q.info)["one_sortie_fewer"] == {"longest_s": 28.0, "endurance_min": 0.58}
    one = split_sorties(_rectangle(), CALM, FAST, battery=_battery(600), altitude=10)
    assert "one_sortie_fewer" not in dict(one.info)


def test_the_fewest_possible_sorties_worked_by_hand():
    """The rectangle's legs lie 0, 10, 20 and 30 m across from home, 10 s each; climb and
    descent 2 s. Farthest first, 26 s usable: the first sortie has 26 - 2 - 6 = 18 s for
    legs (the leg at 30 m, 8 s of the one at 20), the second 26 - 2 - 4 = 20 s (2 s of it, the
    leg at 10, 8 s of the one at 0), a third the last 2 s: 3, as the cut uses. 40 s: 32 s
    in the first (three legs and 2 s of the fourth) and a second: 2, as the cut uses."""
    for usable, least in ((26, 3), (40, 2)):
        q = split_sorties(_rectangle(), CALM, FAST, battery=_battery(usable), altitude=10)
        assert dict(q.info)["fewest_possible_sorties"] == least == len(q.parts)
    # 21 s: the first sortie holds 13 s of legs, the second 15 s, a third the last 12 s.
    p = _rectangle()
    assert fewest_sorties(p.legs, np.array([0.0, 5.0]), p.angle, 21.0, 2.0, FAST, CALM) == 3
    # Wind makes any ground speed at most 10 + 5 m/s: the legs 40 / 15 s, the reach 2 r / 15.
    assert fewest_sorties(p.legs, np.array([0.0, 5.0]), p.angle, 12.0, 2.0, FAST,
                          Wind(5, 0)) == 4
    # A leg farther than the battery can reach and come back from.
    assert fewest_sorties(p.legs, np.array([0.0, 5.0]), p.angle, 7.0, 2.0, FAST, CALM) is None


def test_every_sortie_starts_and_ends_at_home_and_flies_whole_legs():
    p = _rectangle()
    q = split_sorties(p, CALM, FAST, battery=_battery(30), altitude=10)
    assert len(q.parts) == len(dict(q.info)["sorties"]) >= 2
    for path in q.parts:
        assert path[0].tolist() == [0, 5] and path[-1].tolist() == [0, 5]
    # Split at leg ends: the same legs, in the same order, none cut.
    assert [(leg.start, leg.end) for leg in q.legs] == [(leg.start, leg.end) for leg in p.legs]
    assert all(t["time_s"] <= 30 + 1e-6 for t in dict(q.info)["sorties"])


def test_a_battery_just_as_long_as_the_flight_flies_it_in_one_sortie():
    """The cut prices a sortie as the flight-time model prices its polyline, corners where
    the transits meet the legs included (10 m/s, 2.5 m/s^2: each costs up to 4 s), so a
    battery a micro-second longer than the whole flight needs one sortie, and one 0.1 s
    shorter two. The L with two zones from a launch point west of it."""
    from boustro.wind import path_time

    reg = boustro.region_from_polygon(
        [(0, 0), (120, 0), (120, 40), (40, 40), (40, 100), (0, 100)],
        [[(10, 10), (20, 10), (20, 20), (10, 20)], [(15, 60), (25, 60), (25, 70), (15, 70)]])
    s = boustro.Settings(8, margin=3, angle=90)
    p = boustro.plan(reg, s, launch=launch_for(reg, s, (-20.0, 50.0)))
    veh = Vehicle(10.0)
    whole = split_sorties(p, CALM, veh, battery=_battery(1e5), altitude=10)
    assert len(whole.parts) == 1
    need = path_time(whole.parts[0], CALM, veh) + 2.0
    assert len(split_sorties(p, CALM, veh, battery=_battery(need + 1e-6),
                             altitude=10).parts) == 1
    assert len(split_sorties(p, CALM, veh, battery=_battery(need - 0.1),
                             altitude=10).parts) == 2


def test_a_large_battery_flies_one_sortie():
    q = split_sorties(_rectangle(), CALM, FAST, battery=_battery(600), altitude=10)
    assert len(q.parts) == 1


def test_overlap_flies_the_last_legs_again():
    p = _rectangle()
    # 45 s: all four legs need 48 s; legs 0-2 take 44.2 s and, with leg 2 again, 2-3 take 28.
    q = split_sorties(p, CALM, FAST, battery=_battery(45), altitude=10, overlap=1)
    table = dict(q.info)["sorties"]
    assert [(t["first_leg"], t["last_leg"]) for t in table] == [(0, 2), (2, 3)]
    for before, after in itertools.pairwise(table):
        assert after["first_leg"] == before["last_leg"]  # one leg again
    assert {leg.start for leg in q.legs} == {leg.start for leg in p.legs}


def test_a_leg_longer_than_a_battery_is_named():
    with pytest.raises(InfeasiblePlan, match=r"leg 0 with its transits needs .* min"):
        split_sorties(_rectangle(), CALM, FAST, battery=_battery(15), altitude=10)


def test_an_item_budget_cuts_without_a_battery():
    # Each leg costs 2 items here; a sortie is take-off, speed, landing and the waypoints of
    # its transits, legs and connections: 10 items at most cuts the four legs in two or more.
    p = _rectangle()

    def count(plan: boustro.Plan) -> list[int]:
        from boustro.mission import MissionSettings, mission_items

        return [len(x) for x in mission_items(plan, MissionSettings(altitude=10))]

    whole = count(p)[0]
    q = split_sorties(p, CALM, FAST, battery=None, budget=Budget(10, 2, count), altitude=10)
    assert whole == 12  # take-off, speed, 4 x 2 leg ends, the waypoint over home, land
    assert len(q.parts) >= 2 and max(count(q)) <= 10


def test_without_a_home_the_first_leg_start_is_home_and_said():
    reg = boustro.region_from_polygon([(0, 0), (100, 0), (100, 40), (0, 40)])
    p = boustro.plan(reg, boustro.Settings(10, margin=0, angle=90))
    q = split_sorties(p, CALM, FAST, battery=_battery(40), altitude=10)
    start = p.legs[0].start
    assert all(np.allclose(path[0], start) and np.allclose(path[-1], start) for path in q.parts)
    assert any("no launch point given" in w for w in q.warnings)


@pytest.mark.parametrize(("bad", "option"), [
    (dict(endurance=0), "endurance"), (dict(endurance=8, reserve=1.0), "reserve"),
    (dict(endurance=8, climb_rate=0), "climb_rate")])
def test_battery_settings_are_checked_by_name(bad, option):
    with pytest.raises(InvalidSettings, match=option):
        Battery(**bad)


def test_three_batteries_three_plan_files_each_safe_and_within_px4(tmp_path: Path,
                                                                  mavsdk_system):
    """The L with two zones at 4 m spacing (5 m/s) in batteries of 8 min with 20 % reserve:
    one .plan file a sortie, each under PX4's 500 items, from home and back, every margin
    kept, and each fitting 6.4 min by the model, where one sortie fewer would not fit. (Three
    by the model before it flew as the autopilot's waypoint navigation does; four since.)"""
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    crs, _outline, zones = _case("a_L_2holes")
    out, rep = tmp_path / "m.plan", tmp_path / "r.json"
    assert main(["plan", str(shared("cases", "a_L_2holes.local.geojson")), "-o", str(out),
                 "--report", str(rep), "--spacing", "4", "--altitude", "50",
                 "--endurance", "8", "--reserve", "0.2", "--autopilot", "px4", "--home=-30,60",
                 "-q"]) == 0
    files = sorted(tmp_path.glob("m-*.plan"))
    report = json.loads(rep.read_text())
    n = len(report["sorties"])
    assert n >= 3 and [f.name for f in files] == [f"m-{k}.plan" for k in range(1, n + 1)]
    assert all(s["time_s"] <= 6.4 * 60 for s in report["sorties"])
    assert report["one_sortie_fewer"]["endurance_min"] > 8  # one fewer would not fit
    for f in files:
        items = json.loads(f.read_text())["mission"]["items"]
        assert len(items) < 500
        flown, inclusion, _ = _flown(f, crs)
        assert flown.coords[0] == pytest.approx((-30, 60), abs=0.01)
        for z in zones:
            assert flown.distance(z) >= 5 - 1e-3
        assert inclusion[0].buffer(1e-3).covers(flown)
        data = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(f))
        cmds = [m.command for m in data.mission_items]
        assert cmds[0] == 22 and cmds[-1] == 21  # take off ... land
        first, last = data.mission_items[0], data.mission_items[-1]
        assert (first.x, first.y) == (last.x, last.y)


def test_sorties_fly_the_single_plans_legs(tmp_path: Path):
    geo = tmp_path / "m.geojson"
    single = tmp_path / "s.geojson"
    args = [str(shared("cases", "a_L_2holes.local.geojson")), "--spacing", "4", "--home=-30,60",
            "-q"]
    assert main(["plan", *args, "-o", str(single)]) == 0
    assert main(["plan", *args, "-o", str(geo), "--endurance", "8"]) == 0

    def legs(path: Path) -> list[tuple]:
        doc = json.loads(path.read_text())
        return sorted(tuple(np.round(np.ravel(f["geometry"]["coordinates"]), 6))
                      for f in doc["features"] if f["properties"]["kind"] == "leg")

    assert legs(geo) == legs(single)
    doc = json.loads(geo.read_text())
    sorties = {f["properties"]["sortie"] for f in doc["features"]
               if f["properties"]["kind"] in ("leg", "path", "home_transit")}
    assert sorties == set(range(1, len(doc["properties"]["sorties"]) + 1))
    assert len(sorties) >= 3
    paths = [LineString(f["geometry"]["coordinates"]) for f in doc["features"]
             if f["properties"]["kind"] == "path"]
    assert all(p.coords[0] == pytest.approx(p.coords[-1]) for p in paths)


def test_mission_files_left_by_an_earlier_plan_are_named_even_when_quiet(tmp_path: Path,
                                                                         capsys):
    out = tmp_path / "m.waypoints"
    for old in ("m.waypoints", "m-9.waypoints"):  # a single flight, and a ninth sortie
        (tmp_path / old).write_text("QGC WPL 110\n")
    assert main(["plan", str(shared("cases", "a_L_2holes.local.geojson")), "-o", str(out),
                 "--altitude", "50", "--spacing", "10",
                 "--endurance", "5", "--home=-30,60", "-q"]) == 0
    err = capsys.readouterr().err
    written = sorted(f.name for f in tmp_path.glob("m-?.waypoints") if f.name != "m-9.waypoints")
    assert written == [f"m-{k}.waypoints" for k in range(1, len(written) + 1)]
    assert 2 <= len(written) < 9
    assert (f"{tmp_path / 'm.waypoints'}, {tmp_path / 'm-9.waypoints'} are named as this "
            "plan's missions but not written by it") in err
    assert not any(name in err for name in written)


@pytest.mark.parametrize("bad", [["--reserve", "1"], ["--sortie-overlap", "-1"],
                                 ["--max-items", "3"], ["--climb-rate", "0"]])
def test_bad_sortie_options_exit_2_and_write_nothing(tmp_path: Path, bad, capsys):
    out = tmp_path / "m.geojson"
    code = main(["plan", str(shared("cases", "a_L_2holes.local.geojson")), "-o", str(out),
                 "--spacing", "10", "--endurance", "8", *bad])
    assert code == 2 and not out.exists()
    assert bad[0] in capsys.readouterr().err


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(survey())
# Found by CI (2026-12-22): a zone sticking out of the field's west edge leaves a 1.5 m
# corridor along the airspace's edge; the transit's corners were cleared against the airspace
# grown twice by the check's slack, and the path left it by 1 mm over 1.71 m.
@example(case=(np.array([[0.0, 0.0], [37.91015625, 0.0], [37.91015625, 60.1015625],
                         [0.0, 60.1015625]]),
               [np.array([[13.56749619, 36.34961873], [6.85109844, 45.51641702],
                          [-1.91935519, 39.09041601], [4.79704257, 29.92361772]])],
               27.0625, 1.900390625, None))
def test_random_regions_cut_into_sorties_that_fit_and_keep_every_margin(case):
    """Random regions from 20 m off their south-west corner, cut for a battery of 40 % of
    the single flight and one more climb and descent: each sortie starts and ends at home,
    stays in the airspace, keeps every zone's margin (shapely on the flown polyline), fits
    the battery by the flight-time model, and together they fly the plan's legs; or the cut
    is refused by name."""
    from boustro import InvalidRegion, RawRing, build_region
    from boustro.wind import path_time

    outer, zs, spacing, margin, angle = case
    rings = [RawRing(outer, "outer", kind="boundary", group=0)]
    rings += [RawRing(z, f"zone {i}", kind="exclusion", group=i + 1) for i, z in enumerate(zs)]
    veh = Vehicle(10.0)
    try:
        region = build_region(rings)
        s = boustro.Settings(spacing, margin=margin, angle=angle)
        x0, y0, _, _ = region.outline.bounds
        p = boustro.plan(region, s, launch=launch_for(region, s, (x0 - 20.0, y0 - 20.0)))
        # Up at 2.5 m/s after 2.5 s speeding up; 2.2 s of hold; down at 1.5 m/s (0.75 s
        # to speed up) to 10 m, then 0.5 m/s.
        vertical = 30 / 2.5 + 2.5 / 1.0 + 2.2 + 20 / 1.5 + 0.75 + 10 / 0.5
        usable = 0.4 * (path_time(p.parts[0], CALM, veh) + vertical) + vertical
        q = split_sorties(p, CALM, veh, battery=Battery(usable / 48.0), altitude=30)
    except (InvalidRegion, InfeasiblePlan, InvalidSettings):
        return
    home = np.asarray(p.launch.home)
    path = MultiLineString([LineString(part) for part in q.parts])
    assert q.check.ok and p.launch.airspace.buffer(1e-3).covers(path)
    for z in region.zones:
        assert shapely.distance(z.polygon, path) >= margin - 1e-3
    for part in q.parts:
        assert np.allclose(part[0], home) and np.allclose(part[-1], home)
        # Within the usable time less 2 % for the model's error.
        assert path_time(part, CALM, veh) + vertical <= usable / 1.02 + 1e-6
    assert sorted((leg.start, leg.end) for leg in q.legs) == sorted(
        (leg.start, leg.end) for leg in p.legs)
    fewer = dict(q.info).get("one_sortie_fewer")  # none where the flight parts forbid it
    assert fewer is None or len(q.parts) > 1
    if fewer:  # else the cut would have used one sortie fewer
        assert fewer["longest_s"] > usable / 1.02 - 0.05
    # No cut can beat the lower bound: above the cut it would be wrong (or the cut unsafe).
    assert dict(q.info)["fewest_possible_sorties"] <= len(q.parts)
