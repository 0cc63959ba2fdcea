"""Digitised boundaries: each shape planned clean and digitised (one vertex per 2 m, normal
noise of sigma metres, fixed seeds), at the clean plan's angle and the same settings.

Prints, per shape and sigma: path length and legs of the noisy plan over the clean plan's,
coverage of the free space and the least zone clearance (both from the self-check), and the
planning time over the clean plan's (median of 3, same run). Then the noisy circle of
``bench/scaling.py`` (0.2 % radial noise) at 1k to 30k vertices against the smooth circle with
as many vertices (median of 3 each).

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

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from noisy import SHAPES, digitise

SIGMAS = (0.25, 0.5, 1.0, 2.0)


def timed(region: boustro.Region, settings: boustro.Settings, runs: int = 3):
    times, p = [], None
    for _ in range(runs):
        t = time.perf_counter()
        p = boustro.plan(region, settings)
        times.append(time.perf_counter() - t)
    return p, statistics.median(times)


def shapes_table(sigmas, rows: list[list[str]]) -> None:
    for name, (outer, holes, spacing) in SHAPES.items():
        clean_region = boustro.region_from_polygon(outer, holes)
        first = boustro.plan(clean_region, boustro.Settings(spacing, margin=5))
        settings = boustro.Settings(spacing, margin=5, angle=first.angle)
        clean, t_clean = timed(clean_region, settings)
        rows.append([name, "clean", f"{clean.length:.0f} m", f"{len(clean.legs)}",
                     f"{100 * clean.check.coverage:.2f} %",
                     f"{clean.check.min_zone_clearance or 0:.2f}", f"{1000 * t_clean:.0f} ms"])
        for sigma in sigmas:
            noisy, t = timed(digitise(outer, holes, sigma=sigma, seed=7), settings)
            rows.append([name, f"{sigma:g} m", f"{noisy.length / clean.length:.3f}x",
                         f"{len(noisy.legs)} ({len(noisy.legs) / len(clean.legs):.3f}x)",
                         f"{100 * noisy.check.coverage:.2f} %",
                         f"{noisy.check.min_zone_clearance or 0:.2f}",
                         f"{1000 * t:.0f} ms ({t / t_clean:.1f}x)"])
            print(" | ".join(rows[-1]), flush=True)


def circle(n: int, noise: float, seed: int = 0) -> boustro.Region:
    rng = np.random.default_rng(seed)
    ang = np.linspace(0, 2 * math.pi, n, endpoint=False)
    r = 1000 * (1 + noise * rng.standard_normal(n))
    return boustro.region_from_polygon(np.column_stack([r * np.cos(ang), r * np.sin(ang)]))


def circle_table(sizes, rows: list[list[str]]) -> None:
    settings = boustro.Settings(20, margin=5, angle=0)
    for n in sizes:
        smooth, t_smooth = timed(circle(n, 0.0), settings)
        noisy, t = timed(circle(n, 0.002), settings)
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
    print("shape | sigma | length | legs | coverage | min zone clearance m | time")
    shapes_table(sigmas, rows)
    crow: list[list[str]] = []
    print("\nvertices | legs smooth | legs noisy | ratio | time smooth | time noisy | coverage")
    circle_table([n for n in (1_000, 3_000, 10_000, 30_000) if n <= a.max_vertices], crow)
    if a.markdown:
        print()
        print(markdown(["shape", "sigma", "length vs clean", "legs", "coverage",
                        "min zone clearance m", "time"], rows))
        print()
        print(markdown(["vertices", "legs smooth", "legs noisy", "ratio", "time smooth",
                        "time noisy", "coverage"], crow))


if __name__ == "__main__":
    from report import written

    sys.exit(written("noise", "Digitised boundaries against clean ones", main))
