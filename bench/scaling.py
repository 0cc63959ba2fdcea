"""Scaling: planning time against the number of boundary vertices and of zones, with the
exponent of a power law fitted to each curve (log-log least squares; 1 = linear, n log n
fits about 1.1 over this range).

Vertices: a 2 km field whose boundary is a circle with 0.2 % radial noise (a digitised edge),
100 to 30,000 vertices, spacing 20 m. Zones: a square field with 1 to 1,000 square zones on a
grid, spacing 10 m. Each size is planned once (the bigger ones take seconds).

Run: ``make bench-scaling`` (``--max-vertices``, ``--max-zones`` to cut it short).
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np

import boustro


def noisy_circle(n: int, seed: int = 0) -> boustro.Region:
    rng = np.random.default_rng(seed)
    ang = np.linspace(0, 2 * math.pi, n, endpoint=False)
    r = 1000 * (1 + 0.002 * rng.standard_normal(n))
    return boustro.region_from_polygon(np.column_stack([r * np.cos(ang), r * np.sin(ang)]))


def zone_grid(k: int) -> boustro.Region:
    side = math.ceil(math.sqrt(k))
    zones = []
    for i in range(k):
        cx, cy = 30 + 60 * (i % side), 30 + 60 * (i // side)
        zones.append([(cx - 8, cy - 8), (cx + 8, cy - 8), (cx + 8, cy + 8), (cx - 8, cy + 8)])
    w = 60 * side
    return boustro.region_from_polygon([(0, 0), (w, 0), (w, w), (0, w)], zones)


def fit(xs: list[float], ts: list[float]) -> float:
    return float(np.polyfit(np.log(xs), np.log(ts), 1)[0])


def curve(label: str, sizes: list[int], make, settings: boustro.Settings) -> None:
    xs, ts = [], []
    print(f"{label:>10s} {'time s':>9s} {'legs':>6s} {'cells':>6s} {'coverage':>9s}")
    for n in sizes:
        region = make(n)
        t = time.perf_counter()
        p = boustro.plan(region, settings)
        dt = time.perf_counter() - t
        xs.append(n)
        ts.append(dt)
        print(f"{n:10d} {dt:9.2f} {len(p.legs):6d} {len(p.cells):6d} "
              f"{100 * p.check.coverage:8.2f}%", flush=True)
    if len(xs) >= 3:
        half = len(xs) // 2
        print(f"fitted exponent: {fit(xs, ts):.2f} overall, {fit(xs[half:], ts[half:]):.2f} "
              "over the larger half")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-vertices", type=int, default=30_000)
    ap.add_argument("--max-zones", type=int, default=1000)
    args = ap.parse_args(argv)
    vs = [n for n in (100, 300, 1000, 3000, 10_000, 30_000) if n <= args.max_vertices]
    zs = [k for k in (1, 10, 30, 100, 300, 1000) if k <= args.max_zones]
    curve("vertices", vs, noisy_circle, boustro.Settings(20, margin=5, angle=0))
    curve("zones", zs, zone_grid, boustro.Settings(10, margin=5, angle=0))
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("scaling", "Planning time against vertices and zones", main))
