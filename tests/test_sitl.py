"""ArduPilot SITL flies one small mission (boustro.sitl): the upload is accepted, the flight
takes what the time model says, and the autopilot's position estimate keeps every zone's
margin and stays inside the fence it enforces. Skips, saying why, where no SITL program is
found (``../shared/sitl/arducopter`` or ``$BOUSTRO_SITL``); bench/sitl.py flies the cases."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from boustro import sitl
from boustro.main import main

pytest.importorskip("pymavlink")
EXE = sitl.binary()
pytestmark = pytest.mark.skipif(EXE is None, reason="no ArduPilot SITL program found: build "
                                "ArduCopter's (./waf copter) and set BOUSTRO_SITL")


def test_a_small_mission_flies_as_planned_in_sitl(tmp_path: Path):
    # 60 x 40 m with a 10 m shed in its middle, 10 m spacing at 15 m, from a corner.
    field = [[0, 0], [60, 0], [60, 40], [0, 40], [0, 0]]
    shed = [[25, 15], [35, 15], [35, 25], [25, 25], [25, 15]]
    src = tmp_path / "small.geojson"
    src.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {},
         "geometry": {"type": "Polygon", "coordinates": [field]}},
        {"type": "Feature", "properties": {"kind": "exclusion"},
         "geometry": {"type": "Polygon", "coordinates": [shed]}}]}))
    out, rep = tmp_path / "m.plan", tmp_path / "r.json"
    assert main(["plan", str(src), "--crs", "local", "--origin", "23.8,61.5", "-o", str(out),
                 "--report", str(rep), "--spacing", "10", "--margin", "5", "--altitude", "15",
                 "--home=2,2", "--angle", "90", "-q"]) == 0
    doc = json.loads(out.read_text())
    flight = sitl.fly(doc, EXE, speedup=20, params={"FENCE_ENABLE": 1, "FENCE_TYPE": 4,
                                                     "FENCE_ACTION": 0}, timeout_s=240)
    j = sitl.judge(doc, flight)
    planned = json.loads(rep.read_text())["whole_flight_s"]
    assert j.accepted and j.breaches == 0
    assert j.closest_zone_m >= 5 - 0.05  # the estimate keeps the margin, less 5 cm
    assert j.outside_fence_m == 0.0 and j.fence_room_m >= 0.5
    print(f"SITL {j.flown_s:.1f} s, model {planned:.1f} s")
    assert abs(j.flown_s - planned) <= 0.05 * planned  # the bound on every flight
