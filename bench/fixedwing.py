"""Fixed-wing plans on the shared cases: length, time, coverage and the largest turn between two
lines, at R = 25 and 40 m, against the multirotor's plan at the same speed.

Spacing 10 m, margin 5 m, 15 m/s, calm, no launch point, the automatic angle. "largest turn"
is the most any one turn between two camera-on lines turns (degrees): 180 is a U-turn, 360
and more a loop.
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


def _turning(coords: np.ndarray) -> float:
    d = np.diff(np.asarray(coords, float), axis=0)
    d = d[np.hypot(*d.T) > 1e-9]
    h = np.arctan2(d[:, 1], d[:, 0])
    return float(np.degrees(np.abs((np.diff(h) + math.pi) % (2 * math.pi) - math.pi).sum()))


def run(name: str, **options):
    rings = read_rings(CASES / f"{name}.local.geojson")
    o = SurveyOptions(spacing=10, margin=5, speed=15, **options)
    t = time.perf_counter()
    result = plan_survey(SurveyRequest(rings, o))
    took = time.perf_counter() - t
    p = result.plan
    loop = max((_turning(pc.coords) for pc in p.pieces if pc.kind == "connection"),
               default=0.0)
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
          "largest turn deg | planned in s |")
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
