"""Digitised versions of clean regions, as a GPS walk or a trace on an orthophoto gives them.

Every ring is densified to one vertex per ``step`` metres (its corners kept), and each vertex is
moved along the ring's normal there by Gaussian noise of ``sigma`` metres, from a fixed seed.
Used by the tests and by ``bench/noise.py`` (which puts this folder on its path), so both
measure the same fields.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Polygon

import boustro


def densify(ring: np.ndarray, step: float) -> np.ndarray:
    """``ring`` (``(n, 2)``, not closed) with vertices at most ``step`` apart along each edge."""
    out = []
    for a, b in zip(ring, np.roll(ring, -1, axis=0), strict=True):
        k = max(1, math.ceil(math.dist(a, b) / step))
        t = np.arange(k)[:, None] / k
        out.append(a + t * (b - a))
    return np.vstack(out)


def jitter(ring: np.ndarray, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Move each vertex along the ring's normal (the bisector of its two edges' normals)."""
    prev, nxt = np.roll(ring, 1, axis=0), np.roll(ring, -1, axis=0)
    tangent = nxt - prev
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    normal /= np.maximum(np.hypot(*normal.T), 1e-12)[:, None]
    return ring + normal * rng.normal(0.0, sigma, len(ring))[:, None]


def digitise(outer, holes=(), sigma: float = 0.5, step: float = 2.0,
             seed: int = 0) -> boustro.Region:
    """The region of ``outer`` and ``holes`` (metres), digitised; a ring the noise makes cross
    itself is drawn again from the next seed, so every result is a valid region."""
    for attempt in range(50):
        rng = np.random.default_rng(seed + 1000 * attempt)
        rings = [jitter(densify(np.asarray(r, float), step), sigma, rng) for r in
                 (outer, *holes)]
        poly = Polygon(rings[0], rings[1:])
        if poly.is_valid:
            return boustro.region_from_polygon(rings[0], rings[1:])
    raise ValueError("noise keeps making the rings cross; lower sigma")


def circle(radius: float, n: int = 720) -> np.ndarray:
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    return np.column_stack([radius * np.cos(a), radius * np.sin(a)])


def rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], float)


def star(n: int, r_in: float, r_out: float) -> np.ndarray:
    a = np.linspace(0, 2 * math.pi, 2 * n, endpoint=False)
    r = np.where(np.arange(2 * n) % 2 == 0, r_out, r_in)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


#: Clean shapes with holes (outer, holes, spacing): what the noise tests and bench/noise.py
#: digitise. Sizes are real-world: a few hectares to a square kilometre.
SHAPES: dict[str, tuple[np.ndarray, list[np.ndarray], float]] = {
    "circle_2km": (circle(1000.0), [], 20.0),
    "star_ponds": (star(7, 260.0, 420.0),
                   [circle(35.0, 48) + np.array([120, 40]),
                    circle(25.0, 40) + np.array([-90, -110]),
                    rect(-40, 100, 10, 140)], 12.0),
    "long_field_sheds": (rect(0, 0, 600, 90), [rect(150, 30, 180, 55), rect(400, 20, 430, 40)],
                         8.0),
    "l_two_zones": (np.array([(0, 0), (200, 0), (200, 60), (100, 60), (100, 120), (0, 120)],
                             float) * 2, [rect(40, 40, 90, 80), rect(260, 30, 320, 80)], 10.0),
    "square_zone_grid": (rect(0, 0, 400, 400),
                         [rect(60 + 110 * i, 60 + 110 * j, 110 + 110 * i, 100 + 110 * j)
                          for i in range(3) for j in range(3)], 10.0),
    "comb": (np.array([(0, 0), (500, 0), (500, 300), (400, 300), (400, 100), (300, 100),
                       (300, 300), (200, 300), (200, 100), (100, 100), (100, 300), (0, 300)],
                      float), [rect(30, 150, 60, 200)], 10.0),
    # Five teeth 100 m wide and 200 m long on a 100 m back: ten walls a row crosses.
    "comb5": (np.array([(0, 0), (900, 0)] + [
        p for k in range(5) for p in ((900 - 200 * k, 300), (800 - 200 * k, 300))
        + (((800 - 200 * k, 100), (700 - 200 * k, 100)) if k < 4 else ())], float), [], 10.0),
    # A square with forty pylons (12 m across) in a grid of 5 x 8: zones a row meets often.
    "pylons40": (rect(0, 0, 500, 500),
                 [circle(6.0, 16) + np.array([50 + 100 * i, 40 + 60 * j])
                  for i in range(5) for j in range(8)], 10.0),
}
