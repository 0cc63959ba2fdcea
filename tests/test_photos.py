"""Photos on the ground (boustro.photos): where the camera fires along each leg, what each
photo sees, and how many photos see each place, worked by hand; the command's overlap
report, layer and picture."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Point, box, shape

from boustro.main import main
from boustro.photos import camera_runs, overlap, photos_of, positions
from conftest import shared


def test_photos_every_trigger_distance_from_each_legs_start_by_hand():
    # 25 m: at 0, 10 and 20 m. A leg that steps off its line at (10, 0) to (10, 5) (its
    # segments 10, 5 and 20 m long): at 0 m (0, 0); at 10 m (10, 0), where the step north
    # begins; at 20 m 5 m into the last segment, (15, 5); at 30 m (25, 5).
    pts, heads, leg = positions([np.array([[0.0, 0], [25, 0]]),
                                 np.array([[0.0, 0], [10, 0], [10, 5], [30, 5]])], 10.0)
    assert np.allclose(pts, [[0, 0], [10, 0], [20, 0], [0, 0], [10, 0], [15, 5], [25, 5]])
    assert leg.tolist() == [0, 0, 0, 1, 1, 1, 1]
    # The second leg's photo at 10 m along lies at the end of its first segment: it is
    # taken heading on along the next one (north), the one at 20 m heading east.
    assert np.allclose(heads, [[1, 0]] * 4 + [[0, 1], [1, 0], [1, 0]])


def _grid_photos():
    """Legs along x at y = 10, 30, 50 over a 100 x 60 m field, a photo every 10 m (x = 0,
    10, ..., 100), each 30 m across by 20 m along."""
    legs = [np.array([[0.0, y], [100.0, y]]) for y in (10, 30, 50)]
    return photos_of(legs, 10.0, lambda h: (30.0, 20.0), lambda h: 1.5, 40.0)


def test_a_grid_of_photos_counted_by_hand():
    """Cells of 1 m (centres at half metres): a place is seen along a leg by the photos
    within 10 m of it along (always 2: at x = 50.5, those at 50 and 60), and by the legs
    within 15 m across: two legs for y in 15-25 and 35-45 (at 20.5: 10 and 30), one
    elsewhere (at 10.5 only 10, at 30.5 only 30)."""
    shot = _grid_photos()
    assert len(shot) == 33
    ov = overlap(shot, box(0, 0, 100, 60), 1.0)
    assert ov.count.shape == (60, 100)

    def at(x, y):
        return int(ov.count[int(y), int(x)])

    assert at(50.5, 20.5) == 4  # 2 along x 2 legs
    assert at(50.5, 10.5) == 2  # 2 along x 1 leg
    assert at(0.5, 0.5) == 2  # photos at x = 0 and 10; the leg at y = 10
    assert at(99.5, 59.5) == 2  # x = 90 and 100; the leg at y = 50
    assert at(5.5, 40.5) == 4  # x = 0 and 10; legs at 30 and 50
    assert at(30.5, 30.5) == 2  # 2 along x 1 leg
    y = np.arange(60) + 0.5
    two_legs = ((y >= 15) & (y <= 25)) | ((y >= 35) & (y <= 45))
    assert (ov.count[two_legs] == 4).all() and (ov.count[~two_legs] == 2).all()
    assert ov.share(3) == pytest.approx(20 / 60)
    assert ov.share(5) == 0.0
    # The least seen: 2 photos, at spread places of the edge bands.
    least = ov.least_seen()
    assert {n for _, _, n in least} == {2} and len(least) == 3


def test_overlap_classes_cover_the_field_once():
    ov = overlap(_grid_photos(), box(0, 0, 100, 60), 1.0)
    classes = dict(ov.classes())
    assert set(classes) == {2, 4}
    assert classes[2].area == pytest.approx(40 * 100)  # the rows of one leg
    assert classes[4].area == pytest.approx(20 * 100)
    assert classes[2].intersection(classes[4]).area == pytest.approx(0.0)


def test_a_footprint_turned_with_its_leg():
    # One photo heading north-east at (50, 50), 20 across by 10 along: it holds (50 + 3.5,
    # 50 + 3.5) (4.95 m along, 0 across) but not (50 + 4, 50 + 4) (5.66 m along).
    shot = photos_of([np.array([[50.0, 50.0], [60.0, 60.0]])], 100.0, lambda h: (20.0, 10.0),
                     lambda h: 1.0, 40.0)
    ov = overlap(shot, box(0, 0, 100, 100), 0.5)
    xs, ys = ov.centres()
    c = ov.count
    assert c[np.argmin(np.abs(ys - 53.25)), np.argmin(np.abs(xs - 53.25))] == 1
    assert c[np.argmin(np.abs(ys - 54.25)), np.argmin(np.abs(xs - 54.25))] == 0
    # Its area on the raster is the footprint's, to a cell's rim.
    assert c.sum() * 0.25 == pytest.approx(200, rel=0.05)


def test_the_command_reports_and_draws_the_overlap(tmp_path: Path, capsys):
    out, rep, pic = tmp_path / "m.geojson", tmp_path / "r.json", tmp_path / "o.png"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--camera",
                 "dji-phantom-4-pro", "--altitude", "40", "--margin", "5", "-o", str(out),
                 "--report", str(rep), "--overlap-map", str(pic)]) == 0
    printed = capsys.readouterr().out
    report = json.loads(rep.read_text())["overlap"]
    assert report["count"] == json.loads(rep.read_text())["photos"]
    assert 0 < report["field_seen_by"]["5"] <= report["field_seen_by"]["3"] \
        <= report["field_seen_by"]["1"] <= 1
    assert f"the field seen by 5+ {100 * report['field_seen_by']['5']:.1f} %" in printed
    doc = json.loads(out.read_text())
    layer = [f for f in doc["features"] if f["properties"]["kind"] == "overlap"]
    field = shapely.union_all([shape(f["geometry"]) for f in doc["features"]
                               if f["properties"]["kind"] == "boundary"])
    zones = shapely.union_all([shape(f["geometry"]) for f in doc["features"]
                               if f["properties"]["kind"] == "exclusion"])
    # The classes tile the field less its zones (in lon/lat, to the raster's cells).
    tiles = shapely.union_all([shape(f["geometry"]) for f in layer])
    assert tiles.symmetric_difference(field.difference(zones)).area < 0.02 * field.area
    five = sum(shape(f["geometry"]).area for f in layer if f["properties"]["at_least"])
    assert five / field.difference(zones).area == pytest.approx(
        report["field_seen_by"]["5"], abs=0.01)
    assert pic.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_without_a_camera_the_mission_takes_no_photos_and_says_so(tmp_path: Path, capsys):
    out = tmp_path / "m.plan"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--spacing", "10",
                 "--altitude", "40", "-o", str(out)]) == 0
    err = capsys.readouterr()
    assert "warning: no camera: the mission takes no photos" in err.err
    assert "no camera" in err.out  # the summary's photos row
    code = main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--spacing", "10",
                 "--altitude", "40", "-o", str(tmp_path / "n.plan"), "--overlap-map",
                 str(tmp_path / "o.png")])
    assert code == 2 and not (tmp_path / "n.plan").exists()
    assert "--overlap-map" in capsys.readouterr().err


def test_a_crosshatch_flies_a_second_grid_at_right_angles_keeping_every_margin(tmp_path):
    """A 200 x 200 m field with a 40 m shed in its middle, a camera seeing 36 x 24 m from
    40 m (spacing 20, a photo every 8 m): the crosshatch's legs run at the first grid's
    angle and at 90 degrees to it, every leg and flight keeps the shed's margin and the
    field's, and in the interior each place is seen by both grids' photos: the single
    grid's count plus the second's, twice the least of the first there (the square turned
    by 90 degrees is the same square)."""
    import boustro
    from boustro.planner import crosshatched
    from conftest import rect, region

    r = region(rect(0, 0, 200, 200), rect(80, 80, 120, 120)[::-1])
    s = boustro.Settings(20, margin=5, angle=0)
    a = boustro.plan(r, s)
    b = boustro.plan(r, boustro.Settings(20, margin=5, angle=90))
    both = crosshatched(a, b)
    assert both.check.ok and len(both.legs) == len(a.legs) + len(b.legs)
    # One flight: the first grid flies on into the second and the flight comes back to
    # where it took off, shorter than the two grids flown each on its own.
    (flight,) = both.parts
    assert np.allclose(flight[0], flight[-1])
    assert both.length < a.length + b.length
    heads = {round(float(np.degrees(np.arctan2(*(np.subtract(leg.end, leg.start)[::-1])))) % 180)
             for leg in both.legs}
    assert heads == {0, 90}
    shed, field = box(80, 80, 120, 120), box(0, 0, 200, 200)
    for part in both.parts:
        line = shapely.LineString(part)
        assert line.distance(shed) >= 5 - 1e-6 and field.buffer(1e-6).covers(line)

    def count(p):
        shot = photos_of([leg.points for leg in p.legs], 8.0, lambda h: (36.0, 24.0),
                         lambda h: 1.0, 40.0)
        return overlap(shot, field.difference(shed), 1.0)

    one, two, cross = count(a), count(b), count(both)
    inner = one.mask(box(40, 40, 160, 160).difference(shed.buffer(20)))
    assert np.array_equal(cross.count[inner], one.count[inner] + two.count[inner])
    assert cross.count[inner].min() == 2 * one.count[inner].min()


def test_the_command_flies_a_crosshatch_from_the_launch_point(tmp_path: Path):
    rep = tmp_path / "r.json"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--camera",
                 "dji-phantom-4-pro", "--altitude", "40", "--margin", "5", "--pattern",
                 "crosshatch", "--home", "23.7995,61.4998", "-o", str(tmp_path / "m.plan"),
                 "-o", str(tmp_path / "m.geojson"), "--report", str(rep), "-q"]) == 0
    doc = json.loads((tmp_path / "m.geojson").read_text())["properties"]
    first, second = doc["pattern"]["angles_deg"]
    assert (second - first) % 180 == pytest.approx(90)
    # One flight: out from the launch point, the first grid, a transit into the second,
    # the second grid, and home; one way out and one way back.
    assert doc["parts"] == 1 and doc["pattern"]["joined"] is True
    assert (tmp_path / "m.plan").exists() and not list(tmp_path.glob("m-*.plan"))
    kinds = [f["properties"].get("kind") for f in json.loads(
        (tmp_path / "m.geojson").read_text())["features"]]
    assert kinds.count("home_transit") == 2 and "transit" in kinds
    items = json.loads((tmp_path / "m.plan").read_text())["mission"]["items"]
    assert items[0]["command"] == 22 and items[-1]["command"] in (20, 21)
    single = tmp_path / "s.json"
    assert main(["plan", str(shared("cases", "a_L_2holes.geojson")), "--camera",
                 "dji-phantom-4-pro", "--altitude", "40", "--margin", "5", "--home",
                 "23.7995,61.4998", "-o", str(tmp_path / "s.geojson"), "--report",
                 str(single), "-q"]) == 0
    assert json.loads(rep.read_text())["photos"] > json.loads(single.read_text())["photos"]


def test_edge_photos_trigger_where_the_overlap_count_assumes(tmp_path: Path, mavsdk_system):
    """--edge-photos: the .plan, as MAVSDK reads it, turns the camera on where a zig-zag's
    first run in starts and off where its last run out ends, and those are the first and
    last points of the stretches the overlap count places photos on (within the files'
    1e-7 degrees)."""
    from mavsdk.plugins.mission_raw.mission_raw import MissionRaw

    from boustro.app import plan_survey
    from boustro.cli import request_of
    from boustro.formats import read_rings
    from boustro.main import parser
    from boustro.mission import TRIGGER

    src = shared("cases", "c_comb3.geojson")
    out = tmp_path / "m.plan"
    argv = ["plan", str(src), "--camera", "dji-phantom-4-pro", "--altitude", "80",
            "--side-overlap", "0.7", "--margin", "5", "--angle", "0", "--edge-photos",
            "-o", str(out), "-q"]
    assert main(argv) == 0
    items = MissionRaw(mavsdk_system).import_qgroundcontrol_mission(str(out)).mission_items
    on, off, last = [], [], None
    for it in items:
        if it.command in (16, 22):  # a waypoint, or the take-off where the first run starts
            last = (it.y / 1e7, it.x / 1e7)
        elif it.command == TRIGGER:
            (on if it.param1 > 0 else off).append(last)
    done = plan_survey(request_of(parser().parse_args(argv), read_rings(str(src))))
    runs = camera_runs(done.plan, edge_photos=True)
    ends = done.frame.to_source(np.array([[r[0], r[-1]] for r in runs]).reshape(-1, 2))
    assert len(on) == len(off) == len(runs)
    assert np.allclose(np.array(on), ends[0::2], atol=2e-7)
    assert np.allclose(np.array(off), ends[1::2], atol=2e-7)
    # The runs are longer than the legs: turnarounds and connections fly the camera on.
    assert sum(shapely.LineString(r).length for r in runs) > sum(
        leg.length for leg in done.plan.legs) + 10


def test_a_zone_on_the_boundary_gets_the_overlap_asked_for_only_with_edge_photos():
    """A 240 x 200 m field with a 60 x 50 m shed on its south edge, legs east-west at the
    spacing a camera seeing 36 m across by 24 m along gives at 70 % side overlap (10.8 m),
    a photo every 4.8 m (80 % forward): the ground along the shed's sides and top, above the
    corners where it meets the boundary's margin, is seen by 5 photos or more when the
    zig-zags fly the camera on, and not everywhere when only the legs do. In those corners
    and in the field's (the flight keeps 5 m from the shed and from the boundary) 5 are out
    of reach: the least-seen places, which the summary names, are all there."""
    import boustro
    from conftest import rect

    r = boustro.build_region([
        boustro.RawRing(rect(0, 0, 240, 200), "field", kind="boundary", group=0),
        boustro.RawRing(rect(90, 0, 150, 50), "shed", kind="exclusion", group=1)])
    p = boustro.plan(r, boustro.Settings(10.8, margin=5, angle=90))
    assert p.check.ok
    field, shed = box(0, 0, 240, 200), box(90, 0, 150, 50)
    area = field.difference(shed)
    edge = area.intersection(shed.buffer(3)).difference(box(0, 0, 240, 15))

    def least(edge_photos: bool):
        shot = photos_of(camera_runs(p, edge_photos), 4.8, lambda h: (36.0, 24.0),
                         lambda h: 1.0, 40.0)
        ov = overlap(shot, area, 1.0)
        return ov, int(ov.count[ov.mask(edge)].min())

    legs_only, low = least(False)
    zigzags, enough = least(True)
    assert low < 5 <= enough
    assert zigzags.share(5) > legs_only.share(5)
    near_boundary = field.difference(box(15, 15, 225, 185))
    assert all(near_boundary.covers(Point(x, y)) for x, y, _ in zigzags.least_seen())


def test_edge_photos_see_more_of_the_combs_edges(tmp_path: Path, capsys):
    def seen(*more):
        rep = tmp_path / "r.json"
        assert main(["plan", str(shared("cases", "c_comb3.geojson")), "--camera",
                     "dji-phantom-4-pro", "--altitude", "80", "--side-overlap", "0.7",
                     "--margin", "5", "-o", str(tmp_path / "m.geojson"), "--report", str(rep),
                     *more]) == 0
        return json.loads(rep.read_text())["overlap"], capsys.readouterr().err

    plain, warned = seen()
    edges, quiet = seen("--edge-photos")
    assert edges["count"] > plain["count"]
    # The legs alone leave the bays between the teeth under 5 photos, and say where; the
    # zig-zags flown with the camera on see 99 % of the field the camera reaches.
    assert plain["reach_seen_by_min"] < 0.95 <= 0.99 <= edges["reach_seen_by_min"]
    assert "seen by fewer than 5 photos" in warned and "--edge-photos takes photos" in warned
    assert ("seen by fewer than" in quiet) == (edges["reach_seen_by_min"] < 1.0)


def test_edge_photos_reach_the_dji_wayline_from_its_first_waypoint(tmp_path: Path):
    """Without a launch point the first run in starts at the take-off point, where the
    .plan turns the camera on: the DJI wayline (which starts at its first waypoint) takes
    photos from there, one action group for each time the .plan turns the camera on, each
    ending where it turns it off."""
    import zipfile
    from xml.etree import ElementTree as ET

    out = tmp_path / "m.dji.kmz"
    assert main(["plan", str(shared("cases", "c_comb3.geojson")), "--camera",
                 "dji-phantom-4-pro", "--altitude", "80", "--side-overlap", "0.7", "--margin",
                 "5", "--angle", "0", "--edge-photos", "-o", str(out), "-o",
                 str(tmp_path / "m.plan"), "-q"]) == 0
    with zipfile.ZipFile(out) as z:
        root = ET.fromstring(z.read("wpmz/waylines.wpml"))
    ns = {"w": "http://www.dji.com/wpmz/1.0.2"}
    groups = root.findall(".//w:actionGroup", ns)
    ons = [it for it in json.loads((tmp_path / "m.plan").read_text())["mission"]["items"]
           if it["command"] == 206 and it["params"][0] > 0]
    assert len(groups) == len(ons) >= 1
    assert int(groups[0].findtext("w:actionGroupStartIndex", namespaces=ns)) == 0
    spans = [(int(g.findtext("w:actionGroupStartIndex", namespaces=ns)),
              int(g.findtext("w:actionGroupEndIndex", namespaces=ns))) for g in groups]
    assert all(a < b for a, b in spans)
    assert all(b1 <= a2 for (_, b1), (a2, _) in itertools.pairwise(spans))


def test_the_map_page_draws_the_overlap_from_the_plan_and_from_its_geojson(tmp_path: Path):
    """The map page of a plan with a camera, and the page redrawn from its GeoJSON by
    `boustro show`, carry one layer per photo count, with the same polygons."""
    page, doc = tmp_path / "m.html", tmp_path / "m.geojson"
    assert main(["plan", str(shared("cases", "c_comb3.geojson")), "--camera",
                 "dji-phantom-4-pro", "--altitude", "80", "--side-overlap", "0.7",
                 "--margin", "5", "-o", str(page), "-o", str(doc), "-q"]) == 0
    again = tmp_path / "again.html"
    assert main(["show", str(doc), "-o", str(again)]) == 0

    def layers(path):
        text = path.read_text()
        data = json.loads(text.split("const DATA = ", 1)[1].split(";\nconst STYLES", 1)[0])
        return {k: len(v["features"]) for k, v in data.items() if k.startswith("overlap_")}

    first = layers(page)
    assert first == layers(again)
    assert first["overlap_5"] >= 1 and sum(first.values()) >= 3
    assert "Seen by 5+ photos" in page.read_text()
