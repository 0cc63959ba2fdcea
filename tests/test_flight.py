"""The whole flight: launch point, home transits, landing, entry side, straight-RTL share.

The oracle is shapely on the input's own rings and the mission files as real parsers read
them (json for .plan, pymavlink and MAVSDK for .waypoints and .plan), not the planner's check.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from pyproj import Transformer
from shapely.geometry import LineString, MultiLineString, Point, Polygon, box, shape

import boustro
from boustro.errors import InvalidSettings
from boustro.flight import launch_for, rtl_share
from boustro.main import main
from conftest import rect, region, shared, tightest_radius


def _case(name: str):
    doc = json.loads(shared("cases", f"{name}.local.geojson").read_text())
    poly = shape(doc["features"][0]["geometry"])
    return doc["crs_proj4"], Polygon(poly.exterior), [Polygon(r) for r in poly.interiors]


def _flown(plan_file: Path, crs: str) -> tuple[LineString, list[Polygon], list[Polygon]]:
    """The polyline the aircraft flies by the .plan (home, every positioned item, home) in
    the case's metres, and the inclusion and exclusion fences there."""
    doc = json.loads(plan_file.read_text())
    to_m = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    lat, lon, _ = doc["mission"]["plannedHomePosition"]
    pts = [to_m.transform(lon, lat)]
    for it in doc["mission"]["items"]:
        if it["frame"] == 3:
            pts.append(to_m.transform(it["params"][5], it["params"][4]))
    pts.append(pts[0])
    fences = doc["geoFence"]["polygons"]

    def poly(f):
        return Polygon([to_m.transform(lo, la) for la, lo in f["polygon"]])

    return (LineString(pts), [poly(f) for f in fences if f["inclusion"]],
            [poly(f) for f in fences if not f["inclusion"]])


@pytest.mark.parametrize("home", [(-30.0, 60.0), (40.0, 115.0)], ids=["west", "north-of-zone"])
def test_flown_polyline_keeps_the_margins_and_the_fence(tmp_path: Path, home):
    """Home 30 m west of the L's west edge (x = 0), and 20 m north of the upper zone (its top
    is at y = 95) inside the field: the whole flight keeps 5 m from both zones and lies inside
    the inclusion fence."""
    crs, outline, zones = _case("a_L_2holes")
    out = tmp_path / "m.plan"
    assert main(["plan", str(shared("cases", "a_L_2holes.local.geojson")), "-o", str(out),
                 "--spacing", "10", "--margin", "5", "--altitude", "60",
                 f"--home={home[0]},{home[1]}", "-q"]) == 0
    flown, inclusion, exclusion = _flown(out, crs)
    assert flown.coords[0] == pytest.approx(home, abs=0.01)
    for z in zones:
        assert flown.distance(z) >= 5 - 1e-3
    (fence,) = inclusion
    assert fence.buffer(1e-3).covers(flown)
    assert len(exclusion) == 2
    if outline.covers(Point(home)):
        assert outline.buffer(1e-3).covers(flown)  # home inside: the airspace is the field


def test_waypoints_with_a_home_load_in_pymavlink_and_mavsdk(tmp_path: Path, mavsdk_system):
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw
    from pymavlink import mavwp

    out = tmp_path / "m.waypoints"
    assert main(["plan", str(shared("cases", "a_L_2holes.local.geojson")), "-o", str(out),
                 "-o", str(tmp_path / "m.plan"), "--spacing", "10", "--altitude", "60",
                 "--home=-30,60", "-q"]) == 0
    loader = mavwp.MAVWPLoader()
    loader.load(str(out))
    cmds = [loader.wp(i).command for i in range(loader.count())]
    assert cmds[1] == 22 and cmds[-1] == 21  # take off at home ... land at home
    first, last = loader.wp(1), loader.wp(loader.count() - 1)
    assert (first.x, first.y) == pytest.approx((last.x, last.y), abs=1e-7)
    data = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(tmp_path / "m.plan"))
    assert data.mission_items[0].command == 22 and data.mission_items[-1].command == 21
    assert data.mission_items[0].x == data.mission_items[-1].x
    planner = MissionRaw(mavsdk_system).import_mission_planner_mission(str(out))
    assert [m.command for m in planner.mission_items][-1] == 21


def test_finish_rtl_returns_from_over_home(tmp_path: Path):
    out = tmp_path / "m.plan"
    assert main(["plan", str(shared("cases", "b_convex.local.geojson")), "-o", str(out),
                 "--spacing", "10", "--altitude", "60", "--home=0,0", "--finish", "rtl",
                 "-q"]) == 0
    items = json.loads(out.read_text())["mission"]["items"]
    assert [it["command"] for it in items][-2:] == [16, 20]


def test_home_transit_goes_round_a_zone_outside_the_field(tmp_path: Path):
    # Field 0..200 x 0..100; a shed outside it at x = -20..-10, y = 40..60; home behind it at
    # (-40, 50). The straight line to the field crosses the shed: the transit goes round it.
    field = rect(0, 0, 200, 100)
    shed = rect(-20, 40, -10, 60)
    reg = boustro.build_region([boustro.RawRing(field, "field", kind="boundary", group=0),
                                boustro.RawRing(shed, "shed", kind="exclusion", group=1)])
    s = boustro.Settings(10, margin=5, angle=90)
    p = boustro.plan(reg, s, launch=launch_for(reg, s, (-40.0, 50.0)))
    path = MultiLineString([LineString(q) for q in p.parts])
    assert path.distance(Polygon(shed)) >= 5 - 1e-3
    transits = [pc for pc in p.pieces if pc.kind == "home_transit"]
    assert len(transits) == 2
    assert transits[0].coords[0].tolist() == [-40, 50]
    assert transits[-1].coords[-1].tolist() == [-40, 50]
    assert any(len(t.coords) > 2 for t in transits)  # bent round the shed


def test_an_unchecked_candidate_checked_later_says_what_a_checked_plan_says():
    # The same field and shed: home behind the shed sees part of the path only across the
    # shed's margin. A candidate planned unchecked leaves the straight-RTL share for
    # `checked`, which must give the checked plan's share, warning and unsafe stretches.
    from boustro.planner import checked, spaces_for

    field = rect(0, 0, 200, 100)
    shed = rect(-20, 40, -10, 60)
    reg = boustro.build_region([boustro.RawRing(field, "field", kind="boundary", group=0),
                                boustro.RawRing(shed, "shed", kind="exclusion", group=1)])
    s = boustro.Settings(10, margin=5, angle=90)
    launch = launch_for(reg, s, (-40.0, 50.0))
    spaces = spaces_for(reg, s)
    full = boustro.plan(reg, s, launch=launch, spaces=spaces)
    bare = boustro.plan(reg, s, launch=launch, spaces=spaces, check=False)
    assert dict(bare.info)["straight_rtl_unsafe_share"] is None
    late = checked(bare, 0.0, spaces)
    assert 0 < dict(full.info)["straight_rtl_unsafe_share"] < 1
    assert late.info == full.info and sorted(late.warnings) == sorted(full.warnings)
    assert [q.tolist() for q in late.rtl_unsafe] == [q.tolist() for q in full.rtl_unsafe]
    assert checked(bare).info == full.info  # the zones grown again when no spaces are given


def test_home_inside_a_zone_is_refused_by_name():
    reg = region(rect(0, 0, 200, 100), rect(50, 40, 70, 60))
    s = boustro.Settings(10, margin=5)
    with pytest.raises(InvalidSettings, match="inside exclusion zone hole 1"):
        launch_for(reg, s, (60.0, 50.0))
    with pytest.raises(InvalidSettings, match="from exclusion zone"):
        launch_for(reg, s, (48.0, 50.0))  # 2 m from it: inside its margin


def test_home_inside_a_zone_exits_2_and_writes_nothing(tmp_path: Path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    code = main(["plan", str(shared("cases", "a_L_2holes.local.geojson")), "-o",
                 str(out / "m.plan"), "--spacing", "10", "--altitude", "60", "--home=40,80"])
    assert code == 2
    err = capsys.readouterr().err
    assert "--home" in err and "exclusion zone" in err and len(err.strip().splitlines()) == 1
    assert list(out.iterdir()) == []


@pytest.mark.parametrize("entry", ["N", "NE", "E", "SE", "S", "SW", "W", "NW"])
def test_entry_side_starts_the_survey_there(entry):
    # A 200 x 100 field, east-west legs: the first leg starts at the corner of the legs'
    # extent farthest toward the entry side (among the corners tied on that side).
    from boustro.flight import ENTRIES

    p = boustro.plan(region(rect(0, 0, 200, 100)), boustro.Settings(10, margin=5, angle=90),
                     entry=entry)
    ends = np.array([pt for leg in p.legs for pt in (leg.start, leg.end)])
    u = np.array(ENTRIES[entry])
    best = float((ends @ u).max())
    assert float(np.asarray(p.legs[0].start) @ u) == pytest.approx(best, abs=1e-6)


def test_entry_is_deterministic():
    r = region(rect(0, 0, 200, 100), rect(60, 30, 90, 60))
    a = boustro.plan(r, boustro.Settings(10, margin=5, angle=37), entry="SW")
    b = boustro.plan(r, boustro.Settings(10, margin=5, angle=37), entry="SW")
    assert [leg.start for leg in a.legs] == [leg.start for leg in b.legs]


def test_straight_rtl_share_by_hand():
    # Path along y = 0 from x = 0 to 100; home at (50, -20); a zone's margin occupies
    # x = 40..60, y = -12..-8: the line home crosses it from x = 25 to 75 (by similar
    # triangles: at y = -8 the line from (x, 0) to (50, -20) is at 50 + (x - 50) * 0.6, inside
    # 40..60 for x in 33.3..66.7; at y = -12: 50 + (x - 50) * 0.4, inside for 25..75).
    path = (np.array([[0.0, 0.0], [100.0, 0.0]]),)
    share, stretches = rtl_share(path, (50.0, -20.0), box(40, -12, 60, -8))
    assert share == pytest.approx(0.5, abs=0.02)
    (s,) = stretches
    assert s[0, 0] == pytest.approx(25, abs=1.01) and s[-1, 0] == pytest.approx(75, abs=1.01)


def test_without_a_home_the_summary_says_so():
    p = boustro.plan(region(rect(0, 0, 100, 50)), boustro.Settings(10, margin=5))
    assert p.summary()["launch_point"].startswith("not given")


def test_home_point_feature_in_the_input(tmp_path: Path):
    doc = json.loads(shared("cases", "a_L_2holes.local.geojson").read_text())
    doc["features"].append({"type": "Feature", "properties": {"kind": "home"},
                            "geometry": {"type": "Point", "coordinates": [-30, 60]}})
    src = tmp_path / "field.geojson"
    src.write_text(json.dumps(doc))
    out = tmp_path / "p.geojson"
    assert main(["plan", str(src), "-o", str(out), "--spacing", "10", "-q"]) == 0
    res = json.loads(out.read_text())
    homes = [f for f in res["features"] if f["properties"]["kind"] == "home"]
    assert homes[0]["geometry"]["coordinates"] == pytest.approx([-30, 60], abs=1e-6)
    paths = [f for f in res["features"] if f["properties"]["kind"] == "path"]
    assert paths[0]["geometry"]["coordinates"][0] == pytest.approx([-30, 60], abs=1e-6)
    assert paths[-1]["geometry"]["coordinates"][-1] == pytest.approx([-30, 60], abs=1e-6)
    kinds = {f["properties"]["kind"] for f in res["features"]}
    assert "home_transit" in kinds
    assert res["properties"]["launch_point"] == "given"
    assert res["properties"]["home_transit_m"] > 0
    # Its time by hand: no wind, 5 m/s (the default speed), so metres / 5.
    assert res["properties"]["home_transit_s"] == pytest.approx(
        res["properties"]["home_transit_m"] / 5, abs=0.1)


def test_an_airspace_that_misses_home_is_refused():
    reg = region(rect(0, 0, 200, 100))
    s = boustro.Settings(10, margin=5)
    with pytest.raises(InvalidSettings, match="outside the airspace"):
        launch_for(reg, s, (-50.0, 50.0), box(-10, -10, 210, 110))
    launch = launch_for(reg, s, (-50.0, 50.0), box(-60, -10, 210, 110))
    # The given airspace is the fence; the aircraft flies the fence margin (3 m) inside it.
    assert shapely.equals(launch.fence, box(-60, -10, 210, 110))
    assert shapely.equals(launch.airspace, box(-57, -7, 207, 107))
    with pytest.raises(InvalidSettings, match=r"2\.0 m from the airspace's edge, inside the "
                                              r"fence margin \(3 m\)"):
        launch_for(reg, s, (-58.0, 50.0), box(-60, -10, 210, 110))


def test_turnaround_runs_past_the_leg_ends_up_to_the_boundary():
    # 200 x 100 field, margins 5, legs east-west from x = 5 to 195: carried on by up to 10 m,
    # they stop at the boundary, 5 m on (the boundary margin may be crossed, the boundary not).
    p = boustro.plan(region(rect(0, 0, 200, 100)), boustro.Settings(10, margin=5, angle=90),
                     turnaround=10)
    runs = [pc for pc in p.pieces if pc.kind == "turnaround"]
    assert len(runs) == 2 * len(p.legs)
    assert all(pc.length == pytest.approx(5, abs=1e-3) for pc in runs)
    assert all(sorted([leg.start[0], leg.end[0]]) == pytest.approx([5, 195], abs=1e-3)
               for leg in p.legs)
    assert p.check.ok


def test_turnaround_stops_at_a_zones_margin(tmp_path: Path):
    # A zone at x = 180..190 beside the east end of the middle legs: their runs east stop at
    # its margin (x = 175, where the legs already end), the others run on.
    zone = rect(180, 40, 190, 60)
    p = boustro.plan(region(rect(0, 0, 200, 100), zone),
                     boustro.Settings(10, margin=5, angle=90), turnaround=10)
    runs = MultiLineString([pc.line for pc in p.pieces if pc.kind == "turnaround"])
    assert runs.distance(Polygon(zone)) >= 5 - 1e-3
    path = MultiLineString([LineString(q) for q in p.parts])
    assert path.distance(Polygon(zone)) >= 5 - 1e-3
    assert box(0, 0, 200, 100).buffer(1e-3).covers(path)


def test_turnaround_waypoints_and_triggers_at_the_real_leg_ends(tmp_path: Path):
    from pymavlink import mavwp

    out = tmp_path / "m.waypoints"
    assert main(["plan", str(shared("cases", "b_convex.local.geojson")), "-o", str(out),
                 "--camera", "dji-phantom-4-pro", "--altitude", "60", "--turnaround", "10",
                 "--angle", "0", "-q"]) == 0
    loader = mavwp.MAVWPLoader()
    loader.load(str(out))
    wps = [loader.wp(i) for i in range(loader.count())]
    # Each trigger-on follows a waypoint and is followed by one: the leg; the waypoint before
    # the leg's start is its run in, 10 m (or less) back along it.
    ons = [k for k, w in enumerate(wps) if w.command == 206 and w.param1 > 0]
    assert ons
    to_m = Transformer.from_crs("EPSG:4326", json.loads(shared(
        "cases", "b_convex.local.geojson").read_text())["crs_proj4"], always_xy=True)

    def xy(w):
        return np.array(to_m.transform(w.y, w.x))

    for k in ons:
        start, end = wps[k - 1], wps[k + 1]
        # The positioned item before the start: a waypoint, or the take-off for the first.
        run_in = next(w for w in wps[k - 2::-1] if w.command in (16, 22))
        assert start.command == end.command == 16
        gap = np.linalg.norm(xy(start) - xy(run_in))
        assert 0 < gap <= 10 + 1e-3
        d = (xy(end) - xy(start)) / np.linalg.norm(xy(end) - xy(start))
        assert np.dot(xy(start) - xy(run_in), d) == pytest.approx(gap, rel=1e-3)  # in line


def test_fixed_wing_path_on_d_5holes_turns_no_tighter_than_25_m(tmp_path: Path, capsys):
    out = tmp_path / "p.geojson"
    assert main(["plan", str(shared("cases", "d_5holes.local.geojson")), "-o", str(out),
                 "--spacing", "10", "--margin", "5", "--vehicle", "fixed-wing",
                 "--turn-radius", "25", "--airspeed", "15", "--angle", "90", "-q"]) == 0
    doc = json.loads(out.read_text())
    assert doc["properties"]["self_check"] == "passed"
    paths = [f["geometry"]["coordinates"] for f in doc["features"]
             if f["properties"]["kind"] == "path"]
    # (to a centimetre: vertices where pieces meet carry sub-millimetre arithmetic)
    assert paths and min(tightest_radius(p) for p in paths) >= 25 - 0.01
    _, outline, zones = _case("d_5holes")
    flown = MultiLineString([LineString(p) for p in paths])
    for z in zones:
        assert flown.distance(z) >= 5 - 1e-3
    # The room to turn: the field grown by the turnaround and two radii (30 + 50 m).
    assert outline.buffer(80 + 1e-3, join_style="mitre").covers(flown)


def test_fixed_wing_from_home_leaves_and_comes_back_once(tmp_path: Path):
    out = tmp_path / "p.geojson"
    assert main(["plan", str(shared("cases", "b_convex.local.geojson")), "-o", str(out),
                 "--spacing", "10", "--vehicle", "fixed-wing", "--turn-radius", "25",
                 "--airspeed", "15", "--home=0,0", "-q"]) == 0
    doc = json.loads(out.read_text())
    (path,) = [f["geometry"]["coordinates"] for f in doc["features"]
               if f["properties"]["kind"] == "path"]
    assert path[0] == pytest.approx([0, 0], abs=1e-6)
    assert path[-1] == pytest.approx([0, 0], abs=1e-6)
    kinds = [f["properties"]["kind"] for f in doc["features"]]
    assert kinds.count("home_transit") == 2
    assert tightest_radius(path) >= 25 - 0.01
    assert doc["properties"]["coverage"] >= 0.99


def test_a_launch_point_kilometres_away_is_refused():
    # (0, 0) in lon/lat for a field in Estonia: a coordinate mistake, not a launch point.
    reg = region(rect(0, 0, 200, 100))
    with pytest.raises(InvalidSettings, match="km from the field"):
        launch_for(reg, boustro.Settings(10, margin=5), (20_000.0, 0.0))


#: A 200 x 120 m field in TM35FIN (EPSG:3067) metres at (330000, 6820000), with four sheds
#: walling in a 40 x 40 m yard (x 130-170, y 40-80 from the field's corner): at margin 3 m
#: (3.5 m with the 0.5 m tracking allowance) the yard's free space is a 33 x 33 m square,
#: 1089 m2 centred on (150, 60), that no safe path reaches from outside the sheds.
X0, Y0 = 330_000.0, 6_820_000.0
SHEDS = [(120, 30, 180, 40), (120, 80, 180, 90), (120, 40, 130, 80), (170, 40, 180, 80)]


def _walled_yard(tmp_path: Path, lonlat: bool = False) -> Path:
    to = Transformer.from_crs("EPSG:3067", "EPSG:4326", always_xy=True).transform

    def ring(x0, y0, x1, y1):
        pts = [(X0 + x, Y0 + y) for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0))]
        return [list(to(*p)) if lonlat else list(p) for p in pts]

    feats = [{"type": "Feature", "properties": {"kind": "boundary"},
              "geometry": {"type": "Polygon", "coordinates": [ring(0, 0, 200, 120)]}}]
    feats += [{"type": "Feature", "properties": {"kind": "exclusion", "name": f"shed {i}"},
               "geometry": {"type": "Polygon", "coordinates": [ring(*s)]}}
              for i, s in enumerate(SHEDS)]
    doc = {"type": "FeatureCollection", "features": feats}
    if not lonlat:
        doc["crs"] = {"type": "name", "properties": {"name": "EPSG:3067"}}
    path = tmp_path / ("yard_lonlat.geojson" if lonlat else "yard.geojson")
    path.write_text(json.dumps(doc))
    return path


def test_a_pocket_no_safe_path_reaches_is_skipped_and_named_in_the_input_crs(tmp_path, capsys):
    out, report = tmp_path / "p.geojson", tmp_path / "r.json"
    args = ["plan", str(_walled_yard(tmp_path)), "--spacing", "5", "--margin", "3",
            f"--home={X0 - 10},{Y0 - 10}", "-o", str(out), "--report", str(report)]
    assert main(args) == 0
    err = capsys.readouterr().err
    assert "skipped 1 piece of free space" in err
    assert "1089 m2 at (330150.00, 6820060.00)" in err
    yard = box(X0 + 133.5, Y0 + 43.5, X0 + 166.5, Y0 + 76.5)
    legs = [shape(f["geometry"]) for f in json.loads(out.read_text())["features"]
            if f["properties"].get("kind") == "leg"]
    assert legs and not any(leg.intersects(yard) for leg in legs)
    # The coverage says what the skip cost: the yard is free space no leg sees.
    rep = json.loads(report.read_text())
    free = rep["free_area_m2"]
    assert rep["coverage_of_free_space"] <= (free - 1089) / free + 1e-3
    # --require-all keeps the refusal, naming the same place, and writes nothing.
    out.unlink()
    assert main([*args, "--require-all"]) == 2
    assert "1089 m2 at (330150.00, 6820060.00) (--require-all)" in capsys.readouterr().err
    assert not out.exists()


def test_a_skipped_pocket_is_named_in_lon_lat_for_lon_lat_input(tmp_path, capsys):
    lon, lat = Transformer.from_crs("EPSG:3067", "EPSG:4326", always_xy=True).transform(
        X0 + 150, Y0 + 60)
    home = Transformer.from_crs("EPSG:3067", "EPSG:4326", always_xy=True).transform(
        X0 - 10, Y0 - 10)
    assert main(["plan", str(_walled_yard(tmp_path, lonlat=True)), "--spacing", "5",
                 "--margin", "3", f"--home={home[0]},{home[1]}", "--altitude", "40", "-o",
                 str(tmp_path / "p.plan")]) == 0
    err = capsys.readouterr().err
    line = next(w for w in err.splitlines() if "skipped 1 piece" in w)
    x, y = (float(v) for v in line.rsplit("(", 1)[1].rstrip(")").split(","))
    # Within a metre of the yard's centre (1e-5 degrees of latitude is 1.1 m).
    assert abs(x - lon) < 2e-5 and abs(y - lat) < 1e-5


def test_a_larger_airspace_is_advised_only_where_it_opens_a_way():
    from boustro.flight import wider_helps

    r = region(rect(0, 0, 200, 120))
    dilated = shapely.union_all([box(*s).buffer(3, join_style="mitre") for s in SHEDS])
    yard, outside, beyond = np.array([150.0, 60]), np.array([20.0, 60]), np.array([250.0, 60])
    assert not wider_helps(r, dilated, outside, yard)  # walled in: no airspace opens it
    assert wider_helps(r, dilated, outside, beyond)  # round the sheds, outside the field
