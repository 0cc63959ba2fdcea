"""Fixed-wing plans on the shared cases: length, time, coverage and the largest loop
at R = 25 and 40 m, against the multirotor's plan at the same speed.

Spacing 10 m, margin 5 m, 15 m/s, calm, no launch point, the automatic angle. "largest loop"
is the most the flight turns (degrees) within any stretch one circle of the turn radius long
(2 pi R): 180 is a U-turn, 360 a full circle flown somewhere.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from boustro.app import SurveyOptions, SurveyRequest, plan_survey
from boustro.formats import read_rings

CASES = Path(__file__).resolve().parents[2] / "shared" / "cases"


def _loop(path: np.ndarray, radius: float) -> float:
    """The most ``path`` turns (degrees) within any stretch ``2 pi radius`` long."""
    d = np.diff(np.asarray(path, float), axis=0)
    d = d[np.hypot(*d.T) > 1e-9]
    if len(d) < 2:
        return 0.0
    h = np.arctan2(d[:, 1], d[:, 0])
    turn = np.abs((np.diff(h) + math.pi) % (2 * math.pi) - math.pi)
    s = np.cumsum(np.hypot(*d.T))[:-1]  # arc length at each turning vertex
    total = np.concatenate([[0.0], np.cumsum(turn)])
    end = np.searchsorted(s, s + 2 * math.pi * radius, side="right")
    return float(np.degrees((total[end] - total[:-1]).max()))


def run(name: str, **options):
    rings = read_rings(CASES / f"{name}.local.geojson")
    o = SurveyOptions(spacing=10, margin=5, speed=15, **options)
    t = time.perf_counter()
    result = plan_survey(SurveyRequest(rings, o))
    took = time.perf_counter() - t
    p = result.plan
    radius = options.get("turn_radius")
    loop = max((_loop(path, radius) for path in p.parts), default=0.0) if radius else 0.0
    return p, loop, took, result.report


def _seconds(report: dict) -> float:
    """The flight time the report gives (s)."""
    for key in ("estimated_time_s",):
        if key in report:
            return float(report[key])
    raise KeyError(f"no flight time in {sorted(report)}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="*", default=["a_L_2holes", "b_convex", "c_comb3",
                                                     "d_5holes"])
    a = ap.parse_args()
    print("| case | vehicle | R m | length km | time min | x multirotor | coverage % | "
          "largest loop deg | planned in s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in a.cases:
        mr, _, took, rep = run(name)
        t_mr = _seconds(rep)
        print(f"| {name} | multirotor | - | {mr.length / 1000:.2f} | {t_mr / 60:.1f} | 1.00 | "
              f"{100 * mr.check.coverage:.1f} | - | {took:.1f} |")
        for radius in (25.0, 40.0):
            p, loop, took, rep = run(name, vehicle="fixed-wing", turn_radius=radius)
            t = _seconds(rep)
            print(f"| {name} | fixed-wing | {radius:g} | {p.length / 1000:.2f} | {t / 60:.1f} | "
                  f"{t / t_mr:.2f} | {100 * p.check.coverage:.1f} | {loop:.0f} | {took:.1f} |")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("fixedwing", "Fixed-wing lines and turns", main))
