"""Exported files, loaded back by real parsers: pymavlink and MAVSDK for missions, fastkml for
KML, the XML parser for DJI WPML, csv for the table."""

from __future__ import annotations

import csv
import json
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pytest

import boustro
from boustro.formats import part_paths, read_rings, stale_parts, write_output
from boustro.geo import origin_frame
from boustro.mission import MissionSettings, mission_items
from boustro.planner import north_of
from boustro.region import prepare_region
from conftest import rect, shared

MS = MissionSettings(altitude=60.0, speed=6.0, trigger_distance=12.0)


@pytest.fixture(scope="module")
def planned():
    region, frame = prepare_region(read_rings(shared("cases", "d_5holes.geojson")))
    p = boustro.plan(region, boustro.Settings(15, margin=5, angle=37),
                     north=north_of(region, frame))
    return p, frame


def expected(p, frame):
    (items,) = mission_items(p, MS)
    pos = [it for it in items if it.x is not None]
    ll = frame.to_source(np.array([[it.x, it.y] for it in pos]))
    return items, pos, ll


def test_mission_items_follow_the_flight(planned):
    p, _ = planned
    (items,) = mission_items(p, MS)
    cmds = [it.command for it in items]
    # Without a launch point: back where it took off (a planned transit), and lands there.
    assert cmds[0] == 22 and cmds[1] == 178 and cmds[-1] == 21
    assert (items[-1].x, items[-1].y) == (items[0].x, items[0].y)
    assert cmds.count(206) == 2 * len(p.legs)  # on at each leg start, off at each end
    on = [it for it in items if it.kind == "trigger_on"]
    assert all(it.params[0] == 12.0 for it in on)
    ends = [it for it in items if it.kind == "leg_end"]
    assert len(ends) == len(p.legs)
    for it, leg in zip(ends, p.legs, strict=True):
        assert (it.x, it.y) == pytest.approx(leg.end)


def test_waypoints_load_in_pymavlink(planned, tmp_path: Path):
    from pymavlink import mavwp

    p, frame = planned
    out = tmp_path / "m.waypoints"
    write_output(out, p, frame, MS)
    assert out.read_text().startswith("QGC WPL 110\n")
    assert all(len(line.split("\t")) == 12 for line in out.read_text().splitlines()[1:])
    loader = mavwp.MAVWPLoader()
    n = loader.load(str(out))
    items, pos, ll = expected(p, frame)
    assert n == len(items) + 1  # row 0 is home
    got = [loader.wp(i) for i in range(1, n)]
    assert [w.command for w in got] == [it.command for it in items]
    positioned = [w for w in got if w.command in (16, 21, 22)]
    for w, (lon, lat), it in zip(positioned, ll, pos, strict=True):
        assert w.x == pytest.approx(lat, abs=1e-7) and w.y == pytest.approx(lon, abs=1e-7)
        assert w.z == pytest.approx(it.altitude)
        assert w.frame == 3


def test_plan_loads_in_mavsdk(planned, tmp_path: Path, mavsdk_system):
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    p, frame = planned
    out = tmp_path / "m.plan"
    write_output(out, p, frame, MS)
    doc = json.loads(out.read_text())
    assert doc["fileType"] == "Plan" and doc["version"] == 1
    assert doc["mission"]["version"] == 2 and doc["geoFence"]["version"] == 2
    assert doc["rallyPoints"]["version"] == 2
    data = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(out))
    items, pos, ll = expected(p, frame)
    assert len(data.mission_items) == len(items)
    assert [m.command for m in data.mission_items] == [it.command for it in items]
    got = [m for m in data.mission_items if m.command in (16, 21, 22)]
    for m, (lon, lat), it in zip(got, ll, pos, strict=True):
        assert m.x == round(lat * 1e7) or abs(m.x - lat * 1e7) <= 1
        assert abs(m.y - lon * 1e7) <= 1
        assert m.z == pytest.approx(it.altitude)
        assert m.frame == 3
    # Fence: one inclusion polygon (5001), the boundary grown by the fence margin, one
    # exclusion (5002) per zone.
    cmds = [g.command for g in data.geofence_items]
    n_bound = sum(len(g.exterior.coords) - 1 for g in p.fence.geoms)
    n_zones = sum(len(z.ring.coords) for z in p.region.zones)
    assert cmds.count(5001) == n_bound and cmds.count(5002) == n_zones


def test_waypoints_load_in_mavsdk(planned, tmp_path: Path, mavsdk_system):
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    p, frame = planned
    out = tmp_path / "m.waypoints"
    write_output(out, p, frame, MS)
    data = MissionRaw(mavsdk_system).import_mission_planner_mission(str(out))
    items, _, _ = expected(p, frame)
    cmds = [m.command for m in data.mission_items]
    # MAVSDK keeps Mission Planner's home row as item 0.
    assert cmds[-len(items):] == [it.command for it in items]


def test_kml_and_kmz_parse_with_fastkml(planned, tmp_path: Path):
    from fastkml import kml

    p, frame = planned
    write_output(tmp_path / "m.kml", p, frame)
    write_output(tmp_path / "m.kmz", p, frame)
    with zipfile.ZipFile(tmp_path / "m.kmz") as z:
        inner = z.read("doc.kml")
    for data in ((tmp_path / "m.kml").read_bytes(), inner):
        doc = kml.KML.from_string(data)
        folders = {f.name: f for f in doc.features[0].features}
        assert set(folders) == {"Boundary", "Exclusion zones", "Free space", "Flight path", "Legs"}
        assert len(folders["Exclusion zones"].features) == len(p.region.zones)
        assert len(folders["Legs"].features) == len(p.legs)
        path = folders["Flight path"].features[0].geometry
        lon, lat = path.coords[0][:2]
        want = frame.to_source(p.parts[0][:1])[0]
        assert (lon, lat) == pytest.approx(tuple(want), abs=1e-9)


def test_dji_wpml_has_its_required_elements(planned, tmp_path: Path):
    p, frame = planned
    out = tmp_path / "m.dji.kmz"
    write_output(out, p, frame, MS)
    with zipfile.ZipFile(out) as z:
        assert set(z.namelist()) == {"wpmz/template.kml", "wpmz/waylines.wpml"}
        template = ET.fromstring(z.read("wpmz/template.kml"))
        waylines = ET.fromstring(z.read("wpmz/waylines.wpml"))
    ns = {"k": "http://www.opengis.net/kml/2.2", "w": "http://www.dji.com/wpmz/1.0.2"}
    for root in (template, waylines):
        cfg = root.find("k:Document/w:missionConfig", ns)
        for tag in ("flyToWaylineMode", "finishAction", "exitOnRCLost", "droneInfo"):
            assert cfg.find(f"w:{tag}", ns) is not None, tag
        assert root.find("k:Document/k:Folder/w:templateId", ns) is not None
    marks = waylines.findall("k:Document/k:Folder/k:Placemark", ns)
    items, _pos, _ll = expected(p, frame)
    assert len(marks) == sum(1 for it in items if it.command == 16)
    assert [int(m.findtext("w:index", namespaces=ns)) for m in marks] == list(range(len(marks)))
    for m in marks:
        assert float(m.findtext("w:executeHeight", namespaces=ns)) == 60.0
    photos = waylines.findall(".//w:action[w:actionActuatorFunc='takePhoto']", ns)
    assert len(photos) == len(p.legs)
    trig = waylines.find(".//w:actionTrigger", ns)
    assert trig.findtext("w:actionTriggerType", namespaces=ns) == "multipleDistance"
    assert float(trig.findtext("w:actionTriggerParam", namespaces=ns)) == 12.0


def test_csv_rows(planned, tmp_path: Path):
    p, frame = planned
    out = tmp_path / "m.csv"
    write_output(out, p, frame, MS)
    rows = list(csv.DictReader(out.open()))
    _, pos, ll = expected(p, frame)
    assert len(rows) == len(pos)
    assert float(rows[1]["lat"]) == pytest.approx(ll[1][1], abs=1e-8)
    assert {r["kind"] for r in rows} >= {"takeoff", "leg_start", "leg_end"}


def test_several_flight_parts_write_one_mission_file_each(tmp_path: Path):
    # Two fields 500 m apart: no safe path joins them, so two flights.
    region = boustro.build_region([
        boustro.RawRing(rect(0, 0, 100, 60), "a"), boustro.RawRing(rect(600, 0, 700, 60), "b")])
    p = boustro.plan(region, boustro.Settings(10, margin=5, angle=90))
    assert len(p.parts) == 2
    frame = origin_frame(23.8, 61.5)
    written = write_output(tmp_path / "m.csv", p, frame, MS)
    assert written == part_paths(tmp_path / "m.csv", 2) == [tmp_path / "m-1.csv",
                                                           tmp_path / "m-2.csv"]
    assert all(f.exists() for f in written)
    assert part_paths("x/m.dji.kmz", 2)[1] == Path("x/m-2.dji.kmz")


def test_files_named_as_parts_but_not_written_are_stale(tmp_path: Path):
    # Left by earlier plans: the whole survey in one file and a seventh sortie; not parts:
    # another name, a number with letters, another extension, a folder.
    for name in ("m.plan", "m-7.plan", "m-2.plan", "m-1.plan", "m-notes.plan", "m-1a.plan",
                 "m-3.waypoints", "mm-4.plan"):
        (tmp_path / name).write_text("{}")
    (tmp_path / "m-9.plan").mkdir()
    written = part_paths(tmp_path / "m.plan", 2)
    assert stale_parts(tmp_path / "m.plan", written) == [tmp_path / "m.plan",
                                                         tmp_path / "m-7.plan"]
    assert stale_parts(tmp_path / "m.plan", [tmp_path / "m.plan"]) == [
        tmp_path / "m-1.plan", tmp_path / "m-2.plan", tmp_path / "m-7.plan"]
    (tmp_path / "x-3.dji.kmz").write_text("")
    assert stale_parts(tmp_path / "x.dji.kmz", []) == [tmp_path / "x-3.dji.kmz"]
    assert stale_parts(tmp_path / "nowhere" / "m.plan", []) == []


def test_kml_polygons_as_drawn_in_google_earth(tmp_path: Path):
    def ring(pts):
        return " ".join(f"{x},{y},0" for x, y in [*pts, pts[0]])

    outer = [(23.80, 61.50), (23.81, 61.50), (23.81, 61.505), (23.80, 61.505)]
    hole = [(23.803, 61.501), (23.805, 61.501), (23.805, 61.503), (23.803, 61.503)]
    pond = [(23.807, 61.501), (23.808, 61.501), (23.808, 61.502)]
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document><Folder>
<Placemark><name>Field</name><Polygon><outerBoundaryIs><LinearRing><coordinates>{ring(outer)}
</coordinates></LinearRing></outerBoundaryIs><innerBoundaryIs><LinearRing><coordinates>
{ring(hole)}</coordinates></LinearRing></innerBoundaryIs></Polygon></Placemark>
<Placemark><name>Pond</name><Polygon><outerBoundaryIs><LinearRing><coordinates>{ring(pond)}
</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>
</Folder></Document></kml>"""
    f = tmp_path / "field.kml"
    f.write_text(text)
    region, _ = prepare_region(read_rings(f))
    assert len(region.boundaries) == 1 and len(region.zones) == 2
    with zipfile.ZipFile(tmp_path / "field.kmz", "w") as z:
        z.writestr("doc.kml", text)
    region2, _ = prepare_region(read_rings(tmp_path / "field.kmz"))
    assert region2.survey_area.area == pytest.approx(region.survey_area.area)


def test_failed_write_leaves_no_file(planned, tmp_path: Path, monkeypatch):
    import boustro.formats.qgc_plan as qp

    p, frame = planned

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(qp.json, "dumps", boom)
    with pytest.raises(RuntimeError):
        write_output(tmp_path / "m.plan", p, frame, MS)
    assert list(tmp_path.iterdir()) == []


KML_FIELD = """<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document>
<Placemark><name>field</name><Polygon><outerBoundaryIs><LinearRing><coordinates>
23.800,61.500 23.803,61.500 23.803,61.5015 23.800,61.5015 23.800,61.500
</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>
{point}
</Document></kml>"""


@pytest.mark.parametrize("point,home", [
    ("<Placemark><name>Launch</name><Point><coordinates>23.7995,61.5005</coordinates></Point>"
     "</Placemark>", (23.7995, 61.5005)),
    ("<Placemark><name>take-off here</name><Point><coordinates>23.799,61.5</coordinates>"
     "</Point></Placemark>", (23.799, 61.5)),
    ("<Placemark><name>P1</name><ExtendedData><Data name=\"kind\"><value>home</value></Data>"
     "</ExtendedData><Point><coordinates>23.7998,61.5002</coordinates></Point></Placemark>",
     (23.7998, 61.5002)),
    ("<Placemark><name>gate</name><Point><coordinates>23.7998,61.5002</coordinates></Point>"
     "</Placemark>", None)])
def test_a_kml_point_named_like_a_launch_point_is_home(tmp_path: Path, point, home):
    from boustro.formats.kml import parse_kml

    src = tmp_path / "f.kml"
    src.write_text(KML_FIELD.format(point=point))
    for rings in (parse_kml(src.read_bytes(), src.name), read_rings(src)):  # own, and GDAL's
        assert rings.home == (pytest.approx(home) if home else None)


def test_dji_photos_run_from_a_legs_start_to_its_end_past_its_steps(tmp_path: Path):
    """A leg that steps off its line (a via between its start and end): DJI's photo group
    starts at the leg's start and ends at the leg's end, two waypoints on, where the
    .plan turns the trigger off (not at the via, which would stop the photos there)."""
    from boustro.formats.wpml import _document
    from boustro.mission import TRIGGER, WAYPOINT, Item

    def wp(x, y, kind):
        return Item(WAYPOINT, 3, x=x, y=y, altitude=60.0, leg=0, kind=kind)

    items = [wp(0.0, 0.0, "leg_start"), Item(TRIGGER, 2, (12.0, 0.0, 1.0, 0.0)),
             wp(50.0, 1.0, "leg_via"), wp(100.0, 0.0, "leg_end"),
             Item(TRIGGER, 2, (0.0, 0.0, 0.0, 0.0)), wp(100.0, 10.0, "connection")]
    root = ET.fromstring(_document(items, origin_frame(23.8, 61.5), MS, template=False))
    ns = {"w": "http://www.dji.com/wpmz/1.0.2"}
    (group,) = root.findall(".//w:actionGroup", ns)
    assert int(group.findtext("w:actionGroupStartIndex", namespaces=ns)) == 0
    assert int(group.findtext("w:actionGroupEndIndex", namespaces=ns)) == 2
