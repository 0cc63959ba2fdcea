"""Wind benchmark: estimated flight time of the angle boustro chooses (auto) against the
method's rule (legs across the wind), the fewest-legs angle and 0 degrees, on the shared cases
with an 8 m/s wind from 0, 45, 90 and 135 degrees at 15 m/s airspeed, for a multirotor and a
fixed-wing (30 m turn radius); auto's saving is against the best of the others. Also times the
angle search (goal: a_L_2holes under 1 s).

Run: ``python bench/wind.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import boustro
from boustro.angle import choose_angle
from boustro.formats import read_rings
from boustro.planner import north_of
from boustro.region import prepare_region
from boustro.wind import Vehicle, Wind

CASES = Path(__file__).resolve().parents[1] / "tests" / "data" / "cases"


def main() -> int:
    vehicles = [Vehicle(15.0), Vehicle(15.0, "fixed-wing", turn_radius=30.0)]
    print(f"{'case':12s} {'vehicle':10s} {'from':>5s} {'auto':>12s} {'rule':>12s} "
          f"{'fewest':>12s} {'0 deg':>12s} {'saving':>8s} {'search s':>9s}")
    for name in ("a_L_2holes", "b_convex", "c_comb3", "d_5holes"):
        path = CASES / f"{name}.geojson"
        if not path.exists():
            continue
        region, frame = prepare_region(read_rings(path))
        north = north_of(region, frame)
        for veh in vehicles:
            for wdir in (0.0, 45.0, 90.0, 135.0):
                wind = Wind(8.0, wdir)
                t = time.perf_counter()
                ch = choose_angle(region, boustro.Settings(10, margin=5), wind, veh, north=north)
                dt = time.perf_counter() - t
                rows = {c.label: c for c in ch.rows}
                auto = rows["chosen"]
                others = [rows[k] for k in ("across wind (method)", "fewest legs", "0 degrees")]
                best_other = min(c.time for c in others)
                saving = 100 * (1 - auto.time / best_other)

                def cell(c):
                    return f"{c.time / 60:5.1f}@{c.angle:5.1f}"

                print(f"{name:12s} {veh.kind:10s} {wdir:5.0f} {cell(auto):>12s} "
                      f"{cell(others[0]):>12s} {cell(others[1]):>12s} {cell(others[2]):>12s} "
                      f"{saving:7.1f}% {dt:9.2f}", flush=True)
    print("times in minutes @ legs' heading in degrees; saving = auto vs the best other")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("wind", "The chosen angle in wind against the rules", main))
