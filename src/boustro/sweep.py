"""Legs and zig-zags: the legs of each cell and the connections between consecutive legs.

All geometry is in the sweep frame (legs horizontal), metres. A cell's legs are its rows (see
:mod:`boustro.decompose`). Consecutive legs are joined at the same end (left or right) by the
shortest path inside the strip that links them: the straight chord when it lies in the free
space, else a path that bends only where the wall makes it (at the wall's reflex vertices).
Vertices that move the path by less than :data:`COLLINEAR` are dropped, so a noisy wall does
not give a mission hundreds of useless waypoints.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from .decompose import SweepCell
from .errors import InfeasiblePlan
from .paths import Router

#: Path vertices closer than this to the line through their neighbours are dropped (metres),
#: when the straighter path still lies in the free space.
COLLINEAR = 0.01


@dataclass(frozen=True, eq=False)
class CellLegs:
    """A cell with its legs (``rows``, ``(y, x_left, x_right)`` sorted by ``y``) and the
    connections from each row to the next along the ``left`` and the ``right`` ends."""

    cell: SweepCell
    rows: np.ndarray
    left: tuple[np.ndarray, ...]
    right: tuple[np.ndarray, ...]


@dataclass(frozen=True, eq=False)
class Zigzag:
    """One way to fly a cell: ``points`` from entry to exit; ``legs`` as ``(start, end)``
    pairs in flight order; ``connections`` as point arrays between consecutive legs."""

    points: np.ndarray
    legs: tuple[tuple[tuple[float, float], tuple[float, float]], ...]
    connections: tuple[np.ndarray, ...]

    @property
    def entry(self) -> np.ndarray:
        return self.points[0]

    @property
    def exit(self) -> np.ndarray:
        return self.points[-1]

    @property
    def length(self) -> float:
        return float(np.hypot(*np.diff(self.points, axis=0).T).sum())


def straighten(path: np.ndarray, domain) -> np.ndarray:
    """``path`` without the vertices that move it by less than :data:`COLLINEAR`, when the
    result still lies in ``domain`` (a prepared, slightly grown area); else ``path``."""
    if len(path) <= 2:
        return path
    line = shapely.linestrings(path)
    simple = shapely.simplify(line, COLLINEAR, preserve_topology=False)
    pts = shapely.get_coordinates(simple)
    if len(pts) == len(path) or len(pts) < 2 or not shapely.covers(domain, simple):
        return path
    return pts


def connect(cells: list[SweepCell], free: Router) -> list[CellLegs]:
    """Legs and both ends' connections for every cell, inside the free space that ``free``
    routes in: the chord where it lies in it, else the shortest path inside the strip that
    links the two legs, else (the ends touch that strip only along a leg, as at a zone's flat
    margin edge) the shortest path in the whole free space."""
    grown = free.grown
    chords, where = [], []
    for ci, c in enumerate(cells):
        r = c.rows
        for i in range(len(r) - 1):
            for side, col in ((0, 1), (1, 2)):
                chords.append(((r[i, col], r[i, 0]), (r[i + 1, col], r[i + 1, 0])))
                where.append((ci, i, side))
    ok = (shapely.covers(grown, shapely.linestrings(np.asarray(chords, float)))
          if chords else np.zeros(0, bool))
    conns: dict[tuple[int, int, int], np.ndarray] = {}
    routers: dict[int, Router] = {}
    for (ci, i, side), chord, fine in zip(where, chords, ok.tolist(), strict=True):
        a, b = np.asarray(chord, float)
        if fine:
            conns[(ci, i, side)] = np.array([a, b])
            continue
        link = cells[ci].links[i]
        router = routers.get(id(link))
        if router is None:
            router = routers[id(link)] = Router(shapely.MultiPolygon([link]))
        path = router.path(a, b)
        if path is None:
            path = free.path(a, b)
        if path is None:
            raise InfeasiblePlan(f"no connection inside the free space between the legs at "
                                 f"({a[0]:.2f}, {a[1]:.2f}) and ({b[0]:.2f}, {b[1]:.2f}) in "
                                 "the sweep frame")
        conns[(ci, i, side)] = straighten(path, grown)
    out = []
    for ci, c in enumerate(cells):
        n = len(c.rows) - 1
        out.append(CellLegs(c, c.rows, tuple(conns[(ci, i, 0)] for i in range(n)),
                            tuple(conns[(ci, i, 1)] for i in range(n))))
    return out


def zigzag(cl: CellLegs, from_bottom: bool, from_left: bool) -> Zigzag | None:
    """Fly the cell's legs in turn from the bottom or top leg, starting at its left or right
    end, alternating direction; each connection is the one joining those two ends. ``None``
    for a cell without legs."""
    n = len(cl.rows)
    if not n:
        return None
    order = range(n) if from_bottom else range(n - 1, -1, -1)
    pts: list[np.ndarray] = []
    legs = []
    conns = []
    left = from_left
    prev = None
    for i in order:
        y, xl, xr = cl.rows[i].tolist()
        a, b = ((xl, y), (xr, y)) if left else ((xr, y), (xl, y))
        if prev is not None:
            lo = min(prev, i)
            c = (cl.left if left else cl.right)[lo]
            c = c if i > prev else c[::-1]
            conns.append(c)
            pts.extend(c[1:-1])
        pts.append(np.array(a))
        pts.append(np.array(b))
        legs.append((a, b))
        left = not left
        prev = i
    return Zigzag(np.asarray(pts), tuple(legs), tuple(conns))
