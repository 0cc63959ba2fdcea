"""Each cell its own sweep direction (boustro.directions): rows grouped where the width jumps,
the directions tried, an L's arms each swept lengthwise (worked by hand), margins and coverage
kept, and the plan in one direction kept where it flies faster."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import MultiLineString, Polygon, box

import boustro
from boustro.directions import candidates, groups
from boustro.main import main
from boustro.planner import plan
from boustro.wind import Vehicle, Wind, flight_time

L_20 = [(0, 0), (300, 0), (300, 20), (20, 20), (20, 300), (0, 300)]


def headings(p) -> set[int]:
    return {round(math.degrees(math.atan2(*(np.subtract(leg.end, leg.start)[::-1])))) % 180
            for leg in p.legs}


def test_rows_are_grouped_where_the_width_jumps():
    # Two rows crossing a 300 m bar, then two crossing a 20 m stem: two groups; a row
    # shifted off the one before (overlapping by less than half) starts a third.
    rows = np.array([(5, 0, 300), (15, 0, 300), (25, 0, 20), (35, 0, 20), (45, 15, 35)], float)
    assert groups(rows, 10.0) == [range(0, 2), range(2, 4), range(4, 5)]
    assert groups(rows[:2], 10.0) == [range(0, 2)]


def test_a_long_strip_is_tried_lengthwise():
    # A 40 x 300 m strip standing up in the sweep frame: legs along it are 90 degrees from
    # the plan's (its fewest-legs direction and its long edges'); along the plan's, none.
    assert 90 in [abs(round(a)) for a in candidates(box(0, 0, 40, 300), 10.0)]
    assert candidates(box(0, 0, 300, 40), 10.0) == []


def test_an_ls_arms_are_each_swept_lengthwise():
    """An L of 20 m arms, 300 m long, 3 m margins, spacing 10: the free space's arms are
    14 m wide, so one direction (east-west legs) crosses the north arm 28 times with 14 m
    legs, while each arm swept along itself takes two legs, 4 in all, north-south in the
    north arm and east-west in the south one; every margin is kept, the whole free space
    covered, and it flies quicker."""
    r = boustro.region_from_polygon(L_20)
    s = boustro.Settings(spacing=10, margin=3, angle=90)
    one, each = plan(r, s), plan(r, s, cell_angles=True)
    assert len(one.legs) > 20 and headings(one) == {0}  # (sweep-frame angles, +x: east)
    assert len(each.legs) == 4 and headings(each) == {0, 90}
    assert sorted(c.angle for c in each.cells if c.index >= 0) == [0.0, 90.0]
    assert dict(each.info)["cell_angles_deg"] is not None
    assert each.check.ok and each.check.coverage >= 0.999
    field = Polygon(L_20)
    inner = field.buffer(-3 + 1e-6, join_style="mitre")
    assert all(inner.covers(leg.line) for leg in each.legs)
    v = Vehicle(5.0)
    assert flight_time(each, Wind(0, 0), v).total < 0.8 * flight_time(one, Wind(0, 0), v).total


def test_zones_keep_their_margins_in_every_direction():
    # An L of 60 m arms with a pylon in the north arm: the arm swept lengthwise passes it
    # at its margin.
    field = Polygon([(0, 0), (400, 0), (400, 60), (60, 60), (60, 400), (0, 400)])
    pylon = box(26, 196, 34, 204)
    r = boustro.region_from_polygon(list(field.exterior.coords)[:-1],
                                    [list(pylon.exterior.coords)[:-1][::-1]])
    p = plan(r, boustro.Settings(spacing=10, margin=5, angle=90), cell_angles=True)
    assert p.check.ok and headings(p) == {0, 90}
    path = MultiLineString([shapely.LineString(q) for q in p.parts])
    assert path.distance(pylon) >= 5 - 1e-6 and field.buffer(1e-6).covers(path)


def test_a_field_with_no_arm_keeps_one_direction(tmp_path: Path):
    # A plain rectangle: no group would fly quicker another way, so no direction of its own.
    r = boustro.region_from_polygon([(0, 0), (200, 0), (200, 120), (0, 120)])
    p = plan(r, boustro.Settings(spacing=10, margin=5, angle=90), cell_angles=True)
    assert dict(p.info).get("cell_angles_deg") is None and headings(p) == {0}


def local_l(tmp_path: Path) -> Path:
    src = tmp_path / "l.geojson"
    src.write_text(json.dumps({"type": "Feature", "properties": {}, "geometry": {
        "type": "Polygon", "coordinates": [[*map(list, L_20), list(L_20[0])]]}}))
    return src


@pytest.mark.parametrize("directions, each", [("each-cell", True), ("one", False)])
def test_the_command_says_each_cells_direction_or_keeps_one(tmp_path: Path, capsys,
                                                          directions, each):
    out, rep = tmp_path / "l.plan", tmp_path / "r.json"
    assert main(["plan", str(local_l(tmp_path)), "--crs", "local", "--origin", "23.8,61.5",
                 "--spacing", "10", "--margin", "3", "--altitude", "40", "--directions",
                 directions, "-o", str(out), "-o", str(tmp_path / "l.geojson"),
                 "--report", str(rep)]) == 0
    text = capsys.readouterr().out
    assert ("cells' directions" in text) == each
    doc = json.loads((tmp_path / "l.geojson").read_text())["properties"]
    assert (doc.get("cell_angles_deg") is not None) == each
    assert json.loads(out.read_text())["mission"]["items"]  # the mission, checked as flown


def test_sorties_take_the_legs_of_every_direction(tmp_path: Path):
    out = tmp_path / "l.plan"
    assert main(["plan", str(local_l(tmp_path)), "--crs", "local", "--origin", "23.8,61.5",
                 "--spacing", "10", "--margin", "3", "--altitude", "40", "--home=-20,-20",
                 "--endurance", "6", "-o", str(out), "-o", str(tmp_path / "l.geojson"),
                 "-q"]) == 0
    doc = json.loads((tmp_path / "l.geojson").read_text())["properties"]
    assert doc["cell_angles_deg"] is not None and len(doc["sorties"]) >= 2
    assert len(list(tmp_path.glob("l-*.plan"))) == len(doc["sorties"])


def test_each_cell_is_an_option_of_the_api():
    from boustro.server import SETTINGS, request_options

    assert "directions" in SETTINGS
    assert request_options({"directions": "one"}).directions == "one"
