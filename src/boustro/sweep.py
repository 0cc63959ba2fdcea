"""Legs and zig-zags: the sweep legs of each cell at spacing ``d`` and the connections between
them along the cell's walls.

All geometry is in the sweep frame (legs horizontal), metres. Legs lie on one lattice
``y = y0 + (k + 1/2) d`` for the whole region, so the legs of neighbouring cells line up; ``y0``
centres the lattice on the free space's height. A cell thinner than ``d`` that the lattice
misses gets one leg at mid-height; the planner adds legs where the measured coverage shows a
gap (a zone's flat margin edge between two lattice lines), see :func:`add_legs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .decompose import SweepCell, wall_between

#: A leg shorter than this fraction of the spacing is not worth flying.
MIN_LEG = 1e-6
#: A cell the lattice misses gets a mid-height leg unless it is thinner than this (fraction of
#: the spacing): such a sliver (a wall tilted by a hair) lies within reach of its neighbours'
#: legs, and the planner's coverage pass closes any gap that is left.
SLIVER = 0.05
#: Lattice lines this close (fraction of the spacing) to a wall vertex's height snap onto it.
SNAP = 1e-3


@dataclass(frozen=True, eq=False)
class CellLegs:
    """The legs of one cell as rows ``(y, x_left, x_right)``, sorted by ``y``."""

    cell: SweepCell
    rows: np.ndarray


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


def lattice_origin(ymin: float, ymax: float, spacing: float) -> float:
    """``y0`` such that lines ``y0 + (k + 1/2) d`` are centred on ``[ymin, ymax]``.

    A height within ``SNAP * d`` over a whole number of spacings counts as that number, so a
    rotation by a hair (grid convergence) does not add a line.
    """
    height = ymax - ymin
    n = max(1, math.ceil(height / spacing - SNAP))
    return ymin - (n * spacing - height) / 2.0


def _rows_at(cell: SweepCell, ys: np.ndarray, min_len: float) -> np.ndarray:
    rows = []
    for y in ys.tolist():
        xl, xr = cell.x_at(y)
        if xr - xl > min_len:
            rows.append((y, xl, xr))
    return np.asarray(rows, dtype=float).reshape(-1, 3)


def _snap(ys: np.ndarray, cell: SweepCell, delta: float) -> np.ndarray:
    """Lattice heights moved onto a wall vertex's height when within ``delta`` of it, so a line
    that grazes a cut or a flat zone edge is flown along it across the whole width."""
    if not len(ys):
        return ys
    vy = np.unique(np.concatenate([cell.left[:, 1], cell.right[:, 1]]))
    i = np.clip(np.searchsorted(vy, ys), 1, len(vy) - 1) if len(vy) > 1 else np.zeros(len(ys), int)
    out = ys.copy()
    for pick in (i - 1, i):
        near = np.abs(vy[pick] - ys) <= delta
        out[near] = vy[pick][near]
    return out


def place_legs(cells: tuple[SweepCell, ...], spacing: float, y0: float) -> list[CellLegs]:
    """Lattice legs of every cell, and a mid-height leg for a cell the lattice misses.

    A lattice line exactly at a cut between cells is flown once, by the cell whose interval
    there contains the others' (the cell below a split, above a merge), so the strip along the
    cut is flown across its whole width.
    """
    d = spacing
    min_len = MIN_LEG * d
    rows_of: list[np.ndarray] = []
    by_line: dict[int, list[tuple[int, int]]] = {}
    for ci, c in enumerate(cells):
        k0 = math.ceil((c.ybot - y0) / d - 0.5 - SNAP)
        k1 = math.floor((c.ytop - y0) / d - 0.5 + SNAP)
        ys = _snap(y0 + (np.arange(k0, k1 + 1) + 0.5) * d, c, SNAP * d)
        ys = np.clip(ys, c.ybot, c.ytop)
        rows = _rows_at(c, ys, min_len)
        rows_of.append(rows)
        for ri, y in enumerate(rows[:, 0].tolist()):
            by_line.setdefault(round((y - y0) / d - 0.5), []).append((ci, ri))
    drop: set[tuple[int, int]] = set()
    slack = SNAP * d
    for members in by_line.values():
        if len(members) < 2:
            continue
        for i, (ci, ri) in enumerate(members):
            _, xl, xr = rows_of[ci][ri]
            for j, (cj, rj) in enumerate(members):
                if j == i or (cj, rj) in drop:
                    continue
                _, ol, orr = rows_of[cj][rj]
                inside = ol - slack <= xl and xr <= orr + slack
                same = abs(ol - xl) <= slack and abs(orr - xr) <= slack
                if inside and (not same or j < i):
                    drop.add((ci, ri))
                    break
    out: list[CellLegs] = []
    for ci, c in enumerate(cells):
        rows = rows_of[ci]
        keep = [ri for ri in range(len(rows)) if (ci, ri) not in drop]
        rows = rows[keep]
        if not len(rows) and c.ytop - c.ybot > SLIVER * d and not rows_of[ci].size:
            rows = _rows_at(c, np.array([(c.ybot + c.ytop) / 2]), min_len)
        out.append(CellLegs(c, rows))
    return out


def add_legs(cl: CellLegs, ys: list[float], spacing: float) -> CellLegs:
    """The cell with more legs at heights ``ys`` (each kept only if no leg of the cell is
    within a tenth of the spacing of it)."""
    rows = cl.rows
    fresh = [y for y in ys if not len(rows) or np.min(np.abs(rows[:, 0] - y)) >= spacing / 10]
    if not fresh:
        return cl
    more = _rows_at(cl.cell, np.asarray(fresh), MIN_LEG * spacing)
    rows = np.vstack([rows, more])
    return CellLegs(cl.cell, rows[np.argsort(rows[:, 0], kind="stable")])


def zigzag(cl: CellLegs, from_bottom: bool, from_left: bool) -> Zigzag | None:
    """Fly the cell's legs in turn from the bottom or top leg, starting at its left or right
    end, alternating direction; each connection follows the wall of the cell between the two
    legs, so it never cuts across a notch. ``None`` for a cell without legs."""
    rows = cl.rows if from_bottom else cl.rows[::-1]
    if not len(rows):
        return None
    pts: list[np.ndarray] = []
    legs = []
    conns = []
    left = from_left
    for i, (y, xl, xr) in enumerate(rows.tolist()):
        a, b = ((xl, y), (xr, y)) if left else ((xr, y), (xl, y))
        if i:
            wall = cl.cell.left if left else cl.cell.right
            between = wall_between(wall, rows[i - 1][0], y, left)
            conn = np.vstack([pts[-1][None, :], between, np.array([a])])
            conns.append(conn)
            pts.extend(conn[1:-1])
        pts.append(np.array(a))
        pts.append(np.array(b))
        legs.append((a, b))
        left = not left
    return Zigzag(np.asarray(pts), tuple(legs), tuple(conns))
