"""Each cell its own direction (``--directions each-cell``, the default) against the best
single angle: for each region and wind, the flight time, length, legs and turns of

- *best single*: every candidate angle planned in full (``choose_angle(...,
  exhaustive=True)``), the quickest kept;
- *each cell*: what ``boustro plan`` flies (:func:`boustro.app.plan_survey`: the automatic
  angle, then each cell or arm swept along its own direction where that is quicker, the
  plan in one direction kept where it is not);
- *each cell at the best single angle*: the same directions on the best single angle's
  decomposition, so the directions' effect apart from the automatic search's choice.

Regions: L, T and corridor shapes of our own (arms 20-60 m wide and 150-400 m long, with and
without zones; spacing 10 m, margin 3 m), the four shared cases and, where ``../shared`` is
beside the checkout, the reference regions (spacing 10 m, margin 5 m). Calm air and 6 m/s
from 300 degrees; 10 m/s (a wind of 6 m/s is more than a 5 m/s survey holds), 10 m
turnarounds (the command's default). Times are the flight-time
model's (legs, connections, transitions; take-off and landing are the same in both).

Run: ``make bench-percell`` (``python bench/percell.py``; a few minutes).
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon, box

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import boustro  # noqa: E402
from boustro.angle import choose_angle  # noqa: E402
from boustro.app import SurveyOptions, SurveyRequest, each_cell, plan_survey  # noqa: E402
from boustro.region import RawRing, Rings  # noqa: E402
from boustro.wind import Vehicle, Wind  # noqa: E402
from regions import shared_regions  # noqa: E402

WINDS = (Wind(0.0, 0.0), Wind(6.0, 300.0))
SPEED = 10.0


def ell(width: float, arm: float) -> Polygon:
    return Polygon([(0, 0), (arm, 0), (arm, width), (width, width), (width, arm), (0, arm)])


def tee(width: float, arm: float) -> Polygon:
    c = arm / 2
    return Polygon([(c - width / 2, 0), (c + width / 2, 0), (c + width / 2, arm - width),
                    (arm, arm - width), (arm, arm), (0, arm), (0, arm - width),
                    (c - width / 2, arm - width)])


def corridor(width: float, points) -> Polygon:
    return LineString(points).buffer(width / 2, join_style="mitre", cap_style="flat")


def shapes() -> list[tuple[str, Polygon, list[Polygon], float, float]]:
    """Our own shapes: (name, outline, zones, spacing, margin)."""
    pylon = box(-4, -4, 4, 4)
    return [
        ("L 20 x 300", ell(20, 300), [], 10.0, 3.0),
        ("L 40 x 250", ell(40, 250), [], 10.0, 3.0),
        ("L 60 x 400, a pylon", ell(60, 400),
         [shapely.affinity.translate(pylon, 30, 200)], 10.0, 3.0),
        ("T 30 x 300", tee(30, 300), [], 10.0, 3.0),
        ("T 60 x 200, a shed", tee(60, 200),
         [shapely.affinity.translate(box(0, 0, 12, 12), 94, 60)], 10.0, 3.0),
        ("corridor 20 m, two bends", corridor(20, [(0, 0), (200, 0), (200, 150), (360, 150)]),
         [], 10.0, 3.0),
        ("corridor 40 m, L street", corridor(40, [(0, 0), (300, 0), (300, 300)]), [], 10.0,
         3.0),
        ("corridor 50 m, a kiosk", corridor(50, [(0, 0), (150, 0), (150, 250)]),
         [shapely.affinity.translate(pylon, 150, 120)], 10.0, 3.0),
    ]


def rings_of(outer, holes) -> Rings:
    raws = [RawRing(np.asarray(outer, float)[:, :2], "field")]
    raws += [RawRing(np.asarray(h, float)[:, :2], f"zone {k + 1}") for k, h in enumerate(holes)]
    return Rings(tuple(raws), crs="local")


def compare(name: str, outer, holes, spacing: float, margin: float, wind: Wind) -> dict:
    rings = rings_of(outer, holes)
    options = SurveyOptions(spacing=spacing, margin=margin, crs="local", speed=SPEED,
                            wind_speed=wind.speed, wind_from=wind.from_deg)
    done = plan_survey(SurveyRequest(rings, options))
    region = done.plan.region
    single = choose_angle(region, boustro.Settings(spacing, margin=margin), wind,
                          Vehicle(SPEED), north=done.north, turnaround=10.0, exhaustive=True)
    info = dict(done.plan.info)
    each = float(info["estimated_time_s"])
    # Each cell at the best single angle: the directions' own effect, the search's aside,
    # kept or not by the command's own rule.
    _, t = each_cell(options, single.plan, single.time, boustro.Settings(spacing,
                        margin=margin), done.north, None, 10.0, (wind, Vehicle(SPEED)), None)
    at_best_s = t.total
    return {"name": name, "wind": wind, "single_s": single.time.total,
            "single_deg": single.plan.angle, "single": single.plan, "each_s": each,
            "each": done.plan, "angles": info.get("cell_angles_deg"), "at_best_s": at_best_s}


def row(r: dict) -> str:
    s, e = r["single"], r["each"]
    wind = "calm" if r["wind"].speed == 0 else f"{r['wind'].speed:g} m/s from " \
        f"{r['wind'].from_deg:g}"
    angles = ", ".join(f"{a:.0f}" for a in r["angles"]) if r["angles"] else "one direction"
    ratio = r["each_s"] / r["single_s"]
    own = r["at_best_s"] / r["single_s"]
    return (f"| {r['name']} | {wind} | {r['single_deg']:.1f} | {r['single_s']:.0f} | "
            f"{s.length:.0f} | {len(s.legs)} / {s.turns} | {angles} | {r['each_s']:.0f} | "
            f"{e.length:.0f} | {len(e.legs)} / {e.turns} | {100 * (ratio - 1):+.1f} % | "
            f"{100 * (own - 1):+.1f} % |")


def main() -> int:
    head = ("| region | wind | best single: angle | time s | length m | legs / turns | "
            "each cell: headings | time s | length m | legs / turns | time vs best single | "
            "each cell at the best single angle, vs it |")
    own, others = [], []
    print("Our shapes (spacing 10 m, margin 3 m):\n")
    print(head)
    print("|" + "---|" * 12)
    for name, outline, zones, spacing, margin in shapes():
        outer = np.asarray(outline.exterior.coords)[:-1]
        holes = [np.asarray(z.exterior.coords)[:-1] for z in zones]
        for wind in WINDS:
            r = compare(name, outer, holes, spacing, margin, wind)
            own.append(r)
            print(row(r), flush=True)
    print("\nThe shared cases and the reference regions (spacing 10 m, margin 5 m):\n")
    print(head)
    print("|" + "---|" * 12)
    for name, outer, holes in shared_regions():
        for wind in WINDS:
            r = compare(name, outer, holes, 10.0, 5.0, wind)
            others.append(r)
            print(row(r), flush=True)
    gain = [1 - r["each_s"] / r["single_s"] for r in own]
    # (the command's estimate is rounded to a tenth of a second)
    worse = [r for r in own + others if r["each_s"] > r["single_s"] + 0.05]
    own_worse = [r for r in own + others if r["at_best_s"] > r["single_s"] + 0.05]
    print(f"\nOur shapes: each cell {100 * statistics.mean(gain):.1f} % quicker than the best "
          f"single angle on average ({100 * min(gain):.1f} to {100 * max(gain):.1f} %).")
    print(f"Slower than the best single angle: {len(worse)} of {len(own) + len(others)} "
          "configurations" + (": " + ", ".join(
              f"{r['name']} ({100 * (r['each_s'] / r['single_s'] - 1):+.1f} %)"
              for r in worse) if worse else "."))
    print(f"Each cell at the best single angle slower than it: {len(own_worse)} of "
          f"{len(own) + len(others)}.")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("percell", "Each cell its own direction against the best single angle",
                     main))
