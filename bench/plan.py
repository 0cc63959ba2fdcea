"""Planner benchmark: quality and planning time on the shared cases and a large synthetic region.

Prints, per region: path length, legs, cells, coverage of the free space, minimum clearance to
the zones and the planning time (median of 5), and the ratio of that time to a baseline
measured in the same run: the naive lawnmower every ground station does (lattice lines clipped
to the free space by shapely, legs not joined, no decomposition, no check). Targets:
a_L_2holes < 20 ms, a 1,000-vertex region with 50 zones < 2 s.

Run: ``make bench`` (or ``python bench/plan.py [--quick]``).
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import MultiLineString

import boustro
from boustro.formats import read_rings
from boustro.freespace import free_space
from boustro.planner import north_of
from boustro.region import prepare_region

CASES = Path(__file__).resolve().parents[1] / "tests" / "data" / "cases"


def median_time(fn, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def naive_lawnmower(region: boustro.Region, settings: boustro.Settings, angle: float):
    """Baseline: parallel lines at the spacing clipped to the free space (what a ground station
    does for a plain polygon), nothing joined."""
    free = free_space(region, settings)
    a = math.radians(90 - angle)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    pts = shapely.get_coordinates(free) @ rot
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    ys = np.arange(lo[1] + settings.spacing / 2, hi[1], settings.spacing)
    lines = [np.array([[lo[0] - 1, y], [hi[0] + 1, y]]) @ rot.T for y in ys]
    return free.intersection(MultiLineString(lines))


def synthetic(n_vertices: int, n_zones: int, seed: int = 7) -> boustro.Region:
    """A star-shaped field of ``n_vertices`` with ``n_zones`` square zones on a grid inside."""
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * math.pi, n_vertices))
    r = 1000 * (1 + 0.15 * rng.uniform(-1, 1, n_vertices))
    outer = np.column_stack([r * np.cos(ang), r * np.sin(ang)])
    side = math.ceil(math.sqrt(n_zones))
    zones = []
    for k in range(n_zones):
        cx = -600 + 1200 * (k % side + 0.5) / side
        cy = -600 + 1200 * (k // side + 0.5) / side
        w = 40 + 30 * rng.uniform()
        t = rng.uniform(0, math.pi)
        c, s = math.cos(t), math.sin(t)
        sq = np.array([(-w, -w), (w, -w), (w, w), (-w, w)]) / 2
        zones.append(sq @ np.array([[c, s], [-s, c]]) + (cx, cy))
    return boustro.region_from_polygon(outer, zones)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="repeat 1 instead of 5")
    args = ap.parse_args(argv)
    repeat = 1 if args.quick else 5
    regions: list[tuple[str, boustro.Region, float, float]] = []
    for name in ("a_L_2holes", "b_convex", "c_comb3", "d_5holes"):
        path = CASES / f"{name}.geojson"
        if path.exists():
            region, frame = prepare_region(read_rings(path))
            regions.append((name, region, north_of(region, frame), 10.0))
    regions.append(("star1000_50zones", synthetic(1000, 50), 0.0, 20.0))
    print(f"{'region':18s} {'angle':>6s} {'length m':>9s} {'legs':>5s} {'cells':>5s} "
          f"{'cover %':>8s} {'clear m':>8s} {'plan ms':>9s} {'naive ms':>9s} {'ratio':>6s}")
    for name, region, north, spacing in regions:
        for angle in (None, 0.0, 90.0, 37.0):
            s = boustro.Settings(spacing, margin=5, angle=angle)
            t, p = median_time(lambda s=s, r=region, n=north: boustro.plan(r, s, north=n), repeat)
            tb, _ = median_time(lambda s=s, r=region, p=p: naive_lawnmower(r, s, p.angle), repeat)
            clear = p.check.min_zone_clearance
            print(f"{name:18s} {p.angle:6.1f} {p.length:9.0f} {len(p.legs):5d} {len(p.cells):5d} "
                  f"{100 * p.check.coverage:8.2f} {'-' if clear is None else f'{clear:8.2f}':>8s} "
                  f"{1000 * t:9.1f} {1000 * tb:9.1f} {t / tb:6.1f}")
    return 0


if __name__ == "__main__":
    from report import written

    sys.exit(written("plan", "The planner on the shared cases", main))
