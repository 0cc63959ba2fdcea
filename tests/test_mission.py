"""The mission as the autopilot flies it (boustro.mission): the flown track of each mission
file, read back by real parsers (MAVSDK for .plan, pymavlink for .waypoints, the XML of DJI
WPML), keeps every zone's margin and the fence margin inside the inclusion fence, closing
return included; the track rule and the fence check by hand."""

from __future__ import annotations

import json
import math
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon, box, shape

import boustro
from boustro.check import check_track
from boustro.geo import origin_frame
from boustro.main import main
from boustro.mission import LAND, RTL, TAKEOFF, WAYPOINT, Item, flown_track
from conftest import rect, region, shared

ORIGIN = (23.8, 61.5)
#: A U-shaped field (the notch open to the north) with a zone at the bottom of each arm and
#: one between them: from the top of one arm the straight line to the other, or to a launch
#: point west of the field, crosses the notch (outside the field) and zones' margins.
U_OUTER = [(0, 0), (200, 0), (200, 200), (140, 200), (140, 60), (60, 60), (60, 200), (0, 200)]
U_ZONES = [rect(90, 15, 110, 35), rect(20, 150, 40, 170), rect(160, 150, 180, 170)]
U_HOME = (-40.0, 160.0)


def _u_file(tmp_path: Path) -> Path:
    ring = [list(p) for p in U_OUTER] + [list(U_OUTER[0])]
    feats = [{"type": "Feature", "properties": {}, "geometry": {
        "type": "Polygon", "coordinates": [ring]}}]
    for z in U_ZONES:
        zr = [list(map(float, p)) for p in z] + [list(map(float, z[0]))]
        feats.append({"type": "Feature", "properties": {"kind": "exclusion", "name": "shed"},
                      "geometry": {"type": "Polygon", "coordinates": [zr]}})
    f = tmp_path / "u.geojson"
    f.write_text(json.dumps({"type": "FeatureCollection", "features": feats}))
    return f


def _local(lat_lon: list[tuple[float, float]]) -> np.ndarray:
    """WGS84 (lat, lon) pairs as the field's local metres (its origin at :data:`ORIGIN`)."""
    from boustro.geo import LONLAT, transformer

    lon_lat = np.array([(lo, la) for la, lo in lat_lon], float).reshape(-1, 2)
    x, y = transformer(LONLAT, origin_frame(*ORIGIN).source).transform(lon_lat[:, 0],
                                                                       lon_lat[:, 1])
    return np.column_stack([x, y])


def _track(commands: list[int], positions: list[tuple[float, float] | None]) -> np.ndarray:
    """The flown track of parsed items (MAVLink numbers, (lat, lon) or ``None``), by the
    autopilot's rules: positioned items in order; a return to launch flies back to home."""
    pts = [p for c, p in zip(commands, positions, strict=True)
           if p is not None and c in (TAKEOFF, WAYPOINT, LAND)]
    track = _local(pts)
    if commands[-1] == RTL:
        track = np.vstack([track, track[:1]])
    return track


#: What the files store: MAVLink's 1e-7 degrees (1.1 cm of latitude), so a point planned on
#: a margin reads back up to a centimetre either side of it.
FILE_TOL = 0.02


def _held(track: np.ndarray, fence: MultiPolygon, fence_margin: float, zones,
          margin: float) -> None:
    line = LineString(track)
    assert fence.buffer(FILE_TOL).covers(line)
    assert fence.boundary.distance(line) >= fence_margin - FILE_TOL
    for z in zones:
        assert Polygon(z).distance(line) >= margin - FILE_TOL


def _plan_fence(doc: dict) -> MultiPolygon:
    polys = [Polygon(_local([tuple(p) for p in f["polygon"]]))
             for f in doc["geoFence"]["polygons"] if f["inclusion"]]
    return MultiPolygon(polys)


@pytest.mark.parametrize("home", [None, U_HOME], ids=["no launch point", "launch point"])
@pytest.mark.parametrize("turnaround", ["0", "10"])
def test_the_flown_track_of_every_format_keeps_the_margins_and_the_fence(
        tmp_path: Path, mavsdk_system, home, turnaround):
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw
    from pymavlink import mavwp

    src = _u_file(tmp_path)
    args = ["plan", str(src), "--crs", "local", "--origin", f"{ORIGIN[0]},{ORIGIN[1]}",
            "--spacing", "10", "--margin", "5", "--altitude", "40", "--angle", "0",
            "--turnaround", turnaround, "-q", "-o", str(tmp_path / "m.plan"),
            "-o", str(tmp_path / "m.waypoints"), "-o", str(tmp_path / "m.dji.kmz"),
            "-o", str(tmp_path / "m.geojson")]
    if home is not None:
        args.append(f"--home={home[0]},{home[1]}")
    assert main(args) == 0
    doc = json.loads((tmp_path / "m.plan").read_text())
    fence = _plan_fence(doc)
    summary = json.loads((tmp_path / "m.geojson").read_text())["properties"]
    assert summary["min_fence_clearance_m"] >= 3 - 1e-3

    plan_items = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(
        str(tmp_path / "m.plan")).mission_items
    t_plan = _track([m.command for m in plan_items],
                    [(m.x / 1e7, m.y / 1e7) if m.command in (16, 21, 22) else None
                     for m in plan_items])
    loader = mavwp.MAVWPLoader()
    n = loader.load(str(tmp_path / "m.waypoints"))
    wps = [loader.wp(i) for i in range(1, n)]  # row 0 is Mission Planner's home
    t_wpl = _track([w.command for w in wps],
                   [(w.x, w.y) if w.command in (16, 21, 22) else None for w in wps])
    with zipfile.ZipFile(tmp_path / "m.dji.kmz") as z:
        root = ET.fromstring(z.read("wpmz/waylines.wpml"))
    ns = {"k": "http://www.opengis.net/kml/2.2", "w": "http://www.dji.com/wpmz/1.0.2"}
    marks = root.findall("k:Document/k:Folder/k:Placemark", ns)
    coords = [tuple(map(float, m.findtext("k:Point/k:coordinates", namespaces=ns).split(",")))
              for m in marks]
    finish = root.findtext("k:Document/w:missionConfig/w:finishAction", namespaces=ns)
    t_dji = _local([(la, lo) for lo, la in coords])
    if finish == "goHome":
        t_dji = np.vstack([t_dji, t_plan[:1]])
    for t in (t_plan, t_wpl, t_dji):
        _held(t, fence, 3.0, U_ZONES, 5.0)
        # It ends where it took off (a DJI wayline starts at its first waypoint, from where
        # the drone is), by a planned way, not a straight line across the U.
        assert math.dist(t_plan[0], t[-1]) < 0.05
    assert len(t_wpl) == len(t_plan)
    assert np.allclose(t_wpl, t_plan, atol=0.02)
    if home is not None:
        # The case is one a straight return would break: from the last leg straight home
        # crosses a zone's margin (the planned transit goes round).
        last_leg_end = [f for f in json.loads((tmp_path / "m.geojson").read_text())["features"]
                        if f["properties"]["kind"] == "leg"][-1]["geometry"]["coordinates"][-1]
        straight = LineString([last_leg_end[:2], home])
        assert any(Polygon(z).buffer(5).intersects(straight) for z in U_ZONES) or \
            not Polygon(U_OUTER).covers(straight)


def test_without_a_launch_point_a_straight_return_would_leave_the_field():
    # At 0 degrees with 10 m spacing the U's survey starts and ends in different arms: the
    # straight line between them crosses the notch. The plan flies back round the bottom.
    reg = region(U_OUTER, *U_ZONES)
    p = boustro.plan(reg, boustro.Settings(10, margin=5, angle=0))
    (part,) = p.parts
    first, last_leg = np.asarray(p.legs[0].start), np.asarray(p.legs[-1].end)
    closing = [pc for pc in p.pieces if pc.kind == "home_transit"]
    assert len(closing) == 1 and math.dist(closing[0].coords[-1], first) < 1e-6
    assert math.dist(part[0], part[-1]) < 1e-6
    outline = Polygon(U_OUTER)
    if not outline.covers(LineString([last_leg, first])):
        assert outline.buffer(1e-3).covers(closing[0].line)
    for z in U_ZONES:
        assert Polygon(z).distance(closing[0].line) >= 5 - 1e-3


def test_flown_track_by_hand():
    # Take-off at (0, 0), two waypoints, a trigger (no position), then RTL: the track goes
    # (0, 0) -> (10, 0) -> (10, 10) and straight back to (0, 0).
    items = [Item(TAKEOFF, 3, x=0.0, y=0.0, altitude=40.0), Item(WAYPOINT, 3, x=10.0, y=0.0),
             Item(206, 2), Item(WAYPOINT, 3, x=10.0, y=10.0), Item(RTL, 2)]
    assert flown_track(items).tolist() == [[0, 0], [10, 0], [10, 10], [0, 0]]
    # A landing lands where it is: nothing is added.
    items[-1] = Item(LAND, 3, x=10.0, y=10.0, altitude=0.0)
    assert flown_track(items).tolist() == [[0, 0], [10, 0], [10, 10], [10, 10]]


def test_a_track_point_29_cm_short_of_the_fence_margin_fails():
    # Fence: the 100 m square; margin 3 m. A track to x = 97.1 (2.9 m from the fence) fails,
    # to x = 97.0 (3.0 m) passes, and one that leaves the fence fails by that name.
    reg = region(rect(0, 0, 100, 100))
    s = boustro.Settings(10, margin=5)
    fence = MultiPolygon([box(0, 0, 100, 100)])
    fails, least = check_track(reg, s, [np.array([[50.0, 50.0], [97.1, 50.0]])],
                               reg.outline, fence)
    assert least == pytest.approx(2.9) and len(fails) == 1
    assert "2.900 m from the inclusion fence (fence margin 3 m)" in fails[0]
    ok, least = check_track(reg, s, [np.array([[50.0, 50.0], [97.0, 50.0]])], reg.outline,
                            fence)
    assert ok == [] and least == pytest.approx(3.0)
    out, _ = check_track(reg, s, [np.array([[50.0, 50.0], [101.0, 50.0]])], reg.outline,
                         fence)
    assert any("leaves the inclusion fence" in f for f in out)


def test_a_zone_crossed_by_the_track_fails_by_name():
    reg = region(rect(0, 0, 100, 100), rect(40, 40, 60, 60))
    s = boustro.Settings(10, margin=5)
    fails, _ = check_track(reg, s, [np.array([[10.0, 50.0], [90.0, 50.0]])], reg.outline,
                           None)
    assert any("the flown track comes 0.000 m from exclusion zone" in f for f in fails)


def test_the_rounded_track_is_held_to_margins_and_airspace_within_two_centimetres():
    # Zone: the square 40-60 with a 5 m margin; the rounding (here: the track's own points)
    # may come to 4.98 m of it and 0.02 m out of the 100 m field, no closer or farther.
    reg = region(rect(0, 0, 100, 100), rect(40, 40, 60, 60))
    s = boustro.Settings(10, margin=5)

    def fails(*pts):
        track = np.array([[20.0, 20.0], *pts])
        return check_track(reg, s, [track[:1]], reg.outline, None,
                           rounding=lambda t: track)[0]

    assert fails([50.0, 35.01]) == []  # 4.99 m below the zone
    near = fails([50.0, 35.03])  # 4.97 m
    assert len(near) == 1 and "comes 4.970 m from exclusion zone" in near[0]
    assert "rounded as the autopilot flies them" in near[0]
    assert fails([100.01, 20.0]) == []
    assert any("leaves the airspace" in f for f in fails([100.03, 20.0]))


@pytest.mark.parametrize("case", ["a_L_2holes", "b_convex", "c_comb3", "d_5holes"])
@pytest.mark.parametrize("turnaround", [0.0, 10.0])
@pytest.mark.parametrize("airspace", ["field", "home", "given"])
def test_every_turnaround_and_fence_keeps_the_fence_margin(case, turnaround, airspace):
    from boustro.flight import launch_for
    from boustro.formats import read_rings
    from boustro.mission import MissionSettings, checked_items
    from boustro.region import prepare_region

    reg, _ = prepare_region(read_rings(shared("cases", f"{case}.local.geojson")))
    s = boustro.Settings(10, margin=5, angle=30)
    x0, y0, x1, y1 = reg.outline.bounds
    launch = None
    if airspace == "home":
        launch = launch_for(reg, s, (x0 - 20.0, y0 - 20.0))
    elif airspace == "given":  # the field's own bounding box, 3 m round the field at most
        launch = launch_for(reg, s, (x0 - 20.0, y0 - 20.0),
                            box(x0 - 30.0, y0 - 30.0, x1 + 3.0, y1 + 3.0))
    p = boustro.plan(reg, s, launch=launch, turnaround=turnaround)
    assert p.check.min_fence_clearance >= 3 - 1e-3
    tracks = [flown_track(items) for items in checked_items(p, MissionSettings(40.0))]
    fence = p.fence
    for t in tracks:
        line = LineString(t)
        assert fence.covers(line) and fence.boundary.distance(line) >= 3 - 1e-3
    if airspace == "given":  # never outside the airspace the user gave
        assert shapely.equals(fence, box(x0 - 30.0, y0 - 30.0, x1 + 3.0, y1 + 3.0))



PARKS = Path(__file__).parent / "data" / "osm" / "helsinki_parks.geojson"


def _park_file(tmp_path: Path, park: str) -> tuple[Path, list[Polygon]]:
    """One park of :data:`PARKS` with its buildings (kind exclusion), and the buildings in
    TM35FIN metres (EPSG:3067)."""
    doc = json.loads(PARKS.read_text())
    feats = [f for f in doc["features"] if park in (f["properties"].get("name"),
                                                    f["properties"].get("park"))]
    path = tmp_path / "park.geojson"
    path.write_text(json.dumps({"type": "FeatureCollection", "features": feats}))
    to = _to_tm35().transform
    zones = [shapely.transform(shape(f["geometry"]), lambda c: np.column_stack(to(*c.T)))
             for f in feats if f["properties"]["kind"] == "exclusion"]
    return path, zones


def _to_tm35():
    from pyproj import Transformer

    return Transformer.from_crs("EPSG:4326", "EPSG:3067", always_xy=True)


def _tm35(lat_lon) -> np.ndarray:
    x, y = _to_tm35().transform(*np.array([(lo, la) for la, lo in lat_lon], float).T)
    return np.column_stack([x, y])


@pytest.mark.parametrize("park", ["Kaisaniemen puisto", "Vanha kirkkopuisto",
                                  "Esplanadinpuisto"])
@pytest.mark.parametrize("launch", [False, True], ids=["no launch point", "launch point"])
def test_real_parks_with_their_buildings_flown_as_the_files_say(tmp_path, park, launch):
    """OpenStreetMap parks of Helsinki with the buildings in or touching them as zones
    (tests/data/osm): the flown track of the .plan (json), the .waypoints (pymavlink) and the
    DJI wayline, closing return included, keeps 5 m from every building and 3 m inside the
    .plan's inclusion fence. The launch point is 20 m off the park's south-west corner."""
    from pymavlink import mavwp

    src, buildings = _park_file(tmp_path, park)
    args = ["plan", str(src), "--spacing", "15", "--margin", "5", "--altitude", "40", "-q",
            "-o", str(tmp_path / "m.plan"), "-o", str(tmp_path / "m.waypoints"),
            "-o", str(tmp_path / "m.dji.kmz")]
    if launch:
        lon0, lat0 = shape(json.loads(src.read_text())["features"][0]["geometry"]).bounds[:2]
        args.append(f"--home={lon0 - 20 / 55_500},{lat0 - 20 / 111_320}")
    assert main(args) == 0
    doc = json.loads((tmp_path / "m.plan").read_text())
    fence = MultiPolygon([Polygon(_tm35([tuple(p) for p in f["polygon"]]))
                          for f in doc["geoFence"]["polygons"] if f["inclusion"]])
    lat, lon, _ = doc["mission"]["plannedHomePosition"]
    items = doc["mission"]["items"]
    t_plan = _tm35([(lat, lon)] + [(it["params"][4], it["params"][5]) for it in items
                                   if it["command"] in (TAKEOFF, WAYPOINT, LAND)])
    if items[-1]["command"] == RTL:
        t_plan = np.vstack([t_plan, t_plan[:1]])
    loader = mavwp.MAVWPLoader()
    n = loader.load(str(tmp_path / "m.waypoints"))
    wps = [loader.wp(i) for i in range(1, n)]
    t_wpl = _tm35([(w.x, w.y) for w in wps if w.command in (TAKEOFF, WAYPOINT, LAND)])
    with zipfile.ZipFile(tmp_path / "m.dji.kmz") as z:
        root = ET.fromstring(z.read("wpmz/waylines.wpml"))
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    t_dji = _tm35([tuple(map(float, m.findtext("k:Point/k:coordinates", namespaces=ns)
                             .split(",")))[1::-1]
                   for m in root.findall("k:Document/k:Folder/k:Placemark", ns)])
    for t in (t_plan, t_wpl, t_dji):
        _held(t, fence, 3.0, [], 5.0)
        line = LineString(t)
        assert min(b.distance(line) for b in buildings) >= 5.0 - FILE_TOL
    # Every building touching the park is a zone of the mission (an exclusion fence), and so
    # is every hole of the park's own polygon.
    holes = sum(len(p.interiors) for p in shape(json.loads(src.read_text())["features"][0][
        "geometry"]).geoms)
    assert sum(not f["inclusion"] for f in doc["geoFence"]["polygons"]) == len(buildings) + holes
