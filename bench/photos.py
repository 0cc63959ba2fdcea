"""The overlap count's speed: boustro.photos.overlap on 2,000 photos over a 40 ha field at
1 m cells, against the same count by shapely (every cell centre queried against the
footprints' STRtree), in the same run; both must give the same counts.

    python bench/photos.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import shapely

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from boustro.photos import overlap, photos_of


def field_and_photos(n_legs: int = 20, length: float = 800.0):
    """An 800 x 500 m field, 20 legs 25 m apart, a photo every 8 m (2,020)."""
    field = shapely.box(0, 0, length, 500)
    legs = []
    for k in range(n_legs):
        # (Off the cells' half metres, so that no cell centre lies on a footprint's edge,
        # where the two counts may round apart.)
        y = 12.5 + 25 * k + 0.123
        a, b = np.array([0.37, y]), np.array([length, y])
        legs.append(np.vstack([a, b]))
    shot = photos_of(legs, 8.0, lambda h: (36.0, 24.0), lambda h: 1.0, 40.0)
    return field, shot


def baseline(shot, field, res: float = 1.0) -> np.ndarray:
    x0, y0, x1, y1 = field.bounds
    xs = x0 + (np.arange(int(np.ceil((x1 - x0) / res))) + 0.5) * res
    ys = y0 + (np.arange(int(np.ceil((y1 - y0) / res))) + 0.5) * res
    gx, gy = np.meshgrid(xs, ys)
    feet = shapely.polygons(shot.corners())
    tree = shapely.STRtree(feet)
    pts = shapely.points(gx.ravel(), gy.ravel())
    hit = tree.query(pts, predicate="covered_by")
    return np.bincount(hit[0], minlength=len(pts)).reshape(gx.shape)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    field, shot = field_and_photos()
    ours, theirs = [], []
    for _ in range(a.repeat):
        t = time.perf_counter()
        ov = overlap(shot, field, 1.0)
        ours.append(time.perf_counter() - t)
        t = time.perf_counter()
        ref = baseline(shot, field)
        theirs.append(time.perf_counter() - t)
    same = np.array_equal(ov.count, ref)
    print(f"{len(shot)} photos, {ov.count.size:,} cells of 1 m: overlap {min(ours):.3f} s, "
          f"shapely STRtree {min(theirs):.3f} s (x{min(theirs) / min(ours):.1f}); same counts: "
          f"{same}")
    return 0 if same else 1


if __name__ == "__main__":
    from report import written

    sys.exit(written("photos", "The overlap count's speed", main))
