"""Free spaces and checks the decomposition's tests share (sweep frame, legs horizontal)."""

from __future__ import annotations

import numpy as np
from shapely.geometry import LineString, Polygon

from boustro.decompose import decompose

L_SHAPE = [(0, 0), (20, 0), (20, 10), (10, 10), (10, 30), (0, 30)]


U_NORTH = [(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)]


def comb(k: int) -> list[tuple[float, float]]:
    """Counter-clockwise comb: a base 10 m tall and k prongs 10 m wide reaching y = 40,
    10 m apart, opening north."""
    ring = [(0.0, 0.0), ((2 * k - 1) * 10.0, 0.0)]
    for i in reversed(range(k)):
        x0, x1 = 20.0 * i, 20.0 * i + 10.0
        ring += [(x1, 40.0), (x0, 40.0)]
        if i:
            ring += [(x0, 10.0), (x0 - 10.0, 10.0)]
    return ring


def odd_rows(top: float) -> np.ndarray:
    """Rows at y = 1, 3, 5, ... below ``top``: spacing 2 over a space from y = 0."""
    return np.arange(1.0, top, 2.0)


def cells_of(space, ys, spacing=2.0):
    d = decompose(space, ys, spacing)
    return len(d.raw), len(d.cells)


def every_line_meets_once(poly: Polygon, n: int = 200) -> bool:
    x0, y0, x1, y1 = poly.bounds
    for y in np.linspace(y0, y1, n + 2)[1:-1]:
        cut = poly.intersection(LineString([(x0 - 1, y), (x1 + 1, y)]))
        if len(getattr(cut, "geoms", [cut])) > 1:
            return False
    return True
