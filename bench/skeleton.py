"""Straight-skeleton benchmark: skeleton plus one offset, against CGAL (compas_cgal, when
installed) and shapely's unlimited-mitre buffer, measured in the same run.

Regions: random star polygons of 100, 1,000, 5,000 and 20,000 vertices, and a square with 200
square holes (ours: the whole skeleton, then its offset). Each baseline runs in a child process
with a time limit (GEOS's mitre buffer is very slow on large spiky polygons); a baseline over
the limit is reported as '>LIMIT'.

Then digitised fields as the planner offsets them (``skeleton.offset`` with bevels, its
wavefront stopped at the offset and its result checked): the boundaries of square fields of
1, 2.5 and 5 km, a vertex every metre, moved by 1 m of noise (``tests/noisy.py``), against
GEOS's round buffer (which keeps no corner).

Run: ``python bench/skeleton.py [--limit SECONDS]``.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import Polygon, box

from boustro.skeleton import offset, straight_skeleton, wavefront_area

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from noisy import digitise, rect

D = 5.0


def star(n: int, seed: int = 3) -> Polygon:
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * math.pi, n))
    r = rng.uniform(500, 1000, n)
    return Polygon(np.column_stack([r * np.cos(ang), r * np.sin(ang)]))


def holes_200() -> Polygon:
    holes = []
    for i in range(20):
        for j in range(10):
            x, y = 20 + 48 * i, 20 + 96 * j
            holes.append([(x, y), (x, y + 20), (x + 20, y + 20), (x + 20, y)])
    return Polygon(box(0, 0, 1000, 1000).exterior.coords, holes)


def ours(poly: Polygon) -> float:
    t = time.perf_counter()
    wavefront_area(straight_skeleton(poly), D)
    return time.perf_counter() - t


def _mitre(poly: Polygon, q) -> None:
    t = time.perf_counter()
    poly.buffer(-D, join_style="mitre", mitre_limit=1e4)
    q.put(time.perf_counter() - t)


def _cgal(poly: Polygon, q) -> None:
    try:
        from compas_cgal.straight_skeleton_2 import offset_polygon_with_holes
    except ImportError:
        q.put(None)
        return

    def to3(ring):
        return [(float(x), float(y), 0.0) for x, y in list(ring.coords)[:-1]]

    holes = [to3(h) for h in poly.interiors]
    t = time.perf_counter()
    offset_polygon_with_holes(to3(poly.exterior), holes, D)
    q.put(time.perf_counter() - t)


def limited(fn, poly: Polygon, limit: float) -> float | str | None:
    q: mp.Queue = mp.Queue()
    p = mp.Process(target=fn, args=(poly, q))
    p.start()
    p.join(limit)
    if p.is_alive():
        p.terminate()
        p.join()
        return f">{limit:g}s"
    return q.get() if not q.empty() else "failed"


def fmt(v) -> str:
    return f"{v:9.3f}" if isinstance(v, float) else f"{v or 'n/a':>9s}"


def ratio(base, mine: float) -> str:
    return f"{base / mine:8.1f}x" if isinstance(base, float) else f"{'-':>9s}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=float, default=60.0, help="seconds per baseline run")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    cases = [(f"star {n}", star(n)) for n in (100, 1000, 5000, 20000)]
    cases.append(("square, 200 holes", holes_200()))
    print(f"offset distance {D:g} m; times in seconds (ours: median of {args.repeat}); "
          "ratio = baseline / ours (> 1: we are faster)")
    print(f"{'region':20s} {'vertices':>8s} {'ours':>9s} {'cgal':>9s} {'ratio':>9s} "
          f"{'mitre':>9s} {'ratio':>9s}")
    for name, poly in cases:
        n = len(poly.exterior.coords) - 1 + sum(len(h.coords) - 1 for h in poly.interiors)
        rep = args.repeat if n <= 5000 else 1
        mine = statistics.median(ours(poly) for _ in range(rep))
        cg = limited(_cgal, poly, args.limit)
        mi = limited(_mitre, poly, args.limit)
        print(f"{name:20s} {n:8d} {mine:9.3f} {fmt(cg)} {ratio(cg, mine)} {fmt(mi)} "
              f"{ratio(mi, mine)}", flush=True)
    print(f"\n{'digitised field':20s} {'vertices':>8s} {'offset':>9s} {'round':>9s} {'ratio':>9s}")
    for side in (1000, 2500, 5000):
        area = digitise(rect(0, 0, side, side), sigma=1.0, step=1.0).outline
        n = shapely.get_num_coordinates(area) - len(shapely.get_parts(area.boundary))
        mine = statistics.median(_timed(lambda a=area: offset(a, D, bevel=True))
                                 for _ in range(args.repeat))
        rnd = statistics.median(_timed(lambda a=area: a.buffer(-D)) for _ in range(args.repeat))
        print(f"{f'{side / 1000:g} km square':20s} {n:8d} {mine:9.3f} {rnd:9.3f} "
              f"{ratio(rnd, mine)}", flush=True)
    return 0


def _timed(run) -> float:
    t = time.perf_counter()
    run()
    return time.perf_counter() - t


if __name__ == "__main__":
    from report import written

    sys.exit(written("skeleton", "Straight skeleton against CGAL and GEOS", main))
