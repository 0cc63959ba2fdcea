"""Digitised boundaries: each shape planned clean and digitised (one vertex per 2 m, normal
noise of sigma metres, fixed seeds), at the clean plan's angle and the same settings.

Prints, per shape and sigma: path length and legs of the noisy plan over the clean plan's,
coverage of the free space and the least zone clearance (both from the self-check), the
planning time over the clean plan's (median of 3, same run), and the time of the whole
survey as ``boustro plan`` makes it (default options: the automatic angle search, each cell's
own direction, 0.5 m tracking) over the clean shape's (median of 3). Then the noisy circle of
``bench/scaling.py`` (0.2 % radial noise) at 1k to 30k vertices against the smooth circle with
as many vertices (median of 3 each), and a 45,000-vertex digitised field (a GPS walk: a vertex
every 0.14 m, sigma 0.05 m) planned as ``boustro plan`` does.

Run: ``make bench-noise`` (``--quick`` for sigma 0.5 and 2 only, ``--markdown`` for a table).
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

import boustro
from boustro.app import SurveyOptions, SurveyRequest, plan_survey
from boustro.region import RawRing, Rings

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from noisy import SHAPES, digitise, rect

SIGMAS = (0.25, 0.5, 1.0, 2.0)


def timed(run, runs: int = 3):
    """``run()``'s result and its median time (seconds) over ``runs``."""
    times, out = [], None
    for _ in range(runs):
        t = time.perf_counter()
        out = run()
        times.append(time.perf_counter() - t)
    return out, statistics.median(times)


def rings_of(region: boustro.Region) -> Rings:
    """``region``'s rings as a file in local metres gives them to ``boustro plan``."""
    raws = [RawRing(b.coords, f"boundary {i}", kind="boundary", group=i)
            for i, b in enumerate(region.boundaries)]
    raws += [RawRing(z.ring.coords, f"zone {i}", kind="exclusion", group=len(raws) + i)
             for i, z in enumerate(region.zones)]
    return Rings(tuple(raws), "local")


def surveyed(region: boustro.Region, spacing: float):
    """The survey ``boustro plan`` makes of ``region`` with its defaults, and its time."""
    request = SurveyRequest(rings_of(region), SurveyOptions(spacing=spacing, margin=5))
    return timed(lambda: plan_survey(request))


def shapes_table(sigmas, rows: list[list[str]]) -> None:
    for name, (outer, holes, spacing) in SHAPES.items():
        clean_region = boustro.region_from_polygon(outer, holes)
        first = boustro.plan(clean_region, boustro.Settings(spacing, margin=5))
        settings = boustro.Settings(spacing, margin=5, angle=first.angle)
        clean, t_clean = timed(lambda r=clean_region, s=settings: boustro.plan(r, s))
        _, a_clean = surveyed(clean_region, spacing)
        rows.append([name, "clean", f"{clean.length:.0f} m", f"{len(clean.legs)}",
                     f"{100 * clean.check.coverage:.2f} %",
                     f"{clean.check.min_zone_clearance or 0:.2f}", f"{1000 * t_clean:.0f} ms",
                     f"{a_clean:.2f} s"])
        print(" | ".join(rows[-1]), flush=True)
        for sigma in sigmas:
            region = digitise(outer, holes, sigma=sigma, seed=7)
            noisy, t = timed(lambda r=region, s=settings: boustro.plan(r, s))
            _, a = surveyed(region, spacing)
            rows.append([name, f"{sigma:g} m", f"{noisy.length / clean.length:.3f}x",
                         f"{len(noisy.legs)} ({len(noisy.legs) / len(clean.legs):.3f}x)",
                         f"{100 * noisy.check.coverage:.2f} %",
                         f"{noisy.check.min_zone_clearance or 0:.2f}",
                         f"{1000 * t:.0f} ms ({t / t_clean:.1f}x)",
                         f"{a:.2f} s ({a / a_clean:.1f}x)"])
            print(" | ".join(rows[-1]), flush=True)


def gps_walk() -> boustro.Region:
    """An L-shaped field of 1.2 x 0.9 km with two buildings, walked with a GNSS receiver:
    45,000 vertices along its 5.2 km of rings (one every 0.12 m), sigma 0.05 m."""
    outer = np.array([(0, 0), (1200, 0), (1200, 500), (700, 500), (700, 900), (0, 900)], float)
    holes = [rect(200, 200, 300, 300), rect(800, 150, 950, 300)]
    return digitise(outer, holes, sigma=0.05, step=5200 / 45_000, seed=3)


def walk_table(rows: list[list[str]]) -> None:
    region = gps_walk()
    n = sum(len(b.coords) for b in region.boundaries) + sum(len(z.ring.coords)
                                                            for z in region.zones)
    result, t = surveyed(region, 20.0)
    p = result.plan
    rows.append([f"{n:,}", f"{p.angle:g}", f"{len(p.legs)}", f"{100 * p.check.coverage:.2f} %",
                 f"{p.check.min_boundary_clearance:.2f}", f"{p.check.min_zone_clearance:.2f}",
                 f"{t:.2f} s"])
    print(" | ".join(rows[-1]), flush=True)


def circle(n: int, noise: float, seed: int = 0) -> boustro.Region:
    rng = np.random.default_rng(seed)
    ang = np.linspace(0, 2 * math.pi, n, endpoint=False)
    r = 1000 * (1 + noise * rng.standard_normal(n))
    return boustro.region_from_polygon(np.column_stack([r * np.cos(ang), r * np.sin(ang)]))


def circle_table(sizes, rows: list[list[str]]) -> None:
    settings = boustro.Settings(20, margin=5, angle=0)
    for n in sizes:
        smooth, t_smooth = timed(lambda n=n: boustro.plan(circle(n, 0.0), settings))
        noisy, t = timed(lambda n=n: boustro.plan(circle(n, 0.002), settings))
        rows.append([f"{n:,}", f"{len(smooth.legs)}", f"{len(noisy.legs)}",
                     f"{len(noisy.legs) / len(smooth.legs):.3f}x", f"{t_smooth:.2f} s",
                     f"{t:.2f} s", f"{100 * noisy.check.coverage:.2f} %"])
        print(" | ".join(rows[-1]), flush=True)


def markdown(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--max-vertices", type=int, default=30_000)
    a = ap.parse_args()
    sigmas = (0.5, 2.0) if a.quick else SIGMAS
    rows: list[list[str]] = []
    head = ["shape", "sigma", "length vs clean", "legs", "coverage", "min zone clearance m",
            "time", "survey time (auto angle)"]
    print(" | ".join(head))
    shapes_table(sigmas, rows)
    crow: list[list[str]] = []
    chead = ["vertices", "legs smooth", "legs noisy", "ratio", "time smooth", "time noisy",
             "coverage"]
    print("\n" + " | ".join(chead))
    circle_table([n for n in (1_000, 3_000, 10_000, 30_000) if n <= a.max_vertices], crow)
    wrow: list[list[str]] = []
    whead = ["vertices", "angle", "legs", "coverage", "min boundary clearance m",
             "min zone clearance m", "survey time (auto angle)"]
    print("\n" + " | ".join(whead))
    walk_table(wrow)
    if a.markdown:
        for h, r in ((head, rows), (chead, crow), (whead, wrow)):
            print()
            print(markdown(h, r))


if __name__ == "__main__":
    from report import written

    sys.exit(written("noise", "Digitised boundaries against clean ones", main))
