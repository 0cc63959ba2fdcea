"""The leg lattice: the row heights over a space (:func:`lattice`), heights snapped onto its
vertices, and the intervals and swaths of rows inside one piece, in the sweep frame."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

from .cells import MIN_LEG
from .intervals import row_intervals, row_widths


def intervals_at(piece: Polygon, ys: list[float], near: BaseGeometry,
                 spacing: float) -> list[np.ndarray | None]:
    """For each height ``y`` in ``ys``, the row ``(y, x_left, x_right)`` of ``piece`` there
    that covers most of ``near`` within half a spacing, or ``None`` (all heights crossed in
    one pass over the piece's edges)."""
    out: list[np.ndarray | None] = []
    for y, iv in zip(ys, row_intervals(piece, np.asarray(ys, float), MIN_LEG * spacing),
                     strict=True):
        if not len(iv):
            out.append(None)
            continue
        rows = np.column_stack([np.full(len(iv), y), iv])
        out.append(rows[int(np.argmax(swath_cover(near, rows, spacing)))])
    return out


def swath_cover(near: BaseGeometry, rows: np.ndarray, spacing: float) -> np.ndarray:
    """The area of ``near`` within half a spacing of each row ``(y, x_left, x_right)`` (sweep
    frame, m^2): the part of it that row's swath covers, every row in one call."""
    rows = np.asarray(rows, float).reshape(-1, 3)
    half = spacing / 2
    return shapely.area(shapely.intersection(near, shapely.box(
        rows[:, 1], rows[:, 0] - half, rows[:, 2], rows[:, 0] + half)))


#: Where the free space is this much narrower than half a spacing farther in, it is the tip
#: of something (a digitised edge's wiggles, the point of a star) that the rows need not
#: reach: the lattice counts the height from there.
TIP_WIDTH = 0.25


def lattice(space: BaseGeometry, spacing: float, snap: float) -> np.ndarray:
    """Row heights ``y0 + (k + 1/2) d`` over ``space`` (sweep frame).

    As many rows as the height needs (a height within ``snap`` over a whole number of spacings
    counts as that number, so a rotation by a hair does not add a row), centred on it. The
    height is measured between the lowest and highest lines at which the free space is at
    least ``TIP_WIDTH`` as wide as half a spacing farther in: a flat edge counts in full, but
    the wiggles of a digitised edge (which make its outermost line a few scattered tips) or a
    pointed end do not add a row. A height within ``snap`` of a vertex's moves onto it, so a
    row that grazes a flat edge (a zone's margin) runs along it."""
    ymin, ymax = _body(space, spacing)
    height = ymax - ymin
    n = max(1, int(np.ceil(height / spacing - snap / spacing)))
    y0 = ymin - (n * spacing - height) / 2.0
    ys = y0 + (np.arange(n) + 0.5) * spacing
    vy = np.unique(shapely.get_coordinates(space)[:, 1])
    if len(vy):
        i = np.clip(np.searchsorted(vy, ys), 1, max(len(vy) - 1, 1))
        for pick in (i - 1, np.minimum(i, len(vy) - 1)):
            near = np.abs(vy[pick] - ys) <= snap
            ys[near] = vy[pick][near]
    _, lo, _, hi = space.bounds
    return np.unique(np.clip(ys, lo, hi))


def _body(space: BaseGeometry, spacing: float) -> tuple[float, float]:
    """The lowest and highest heights of ``space`` that are no mere tips (see
    :data:`TIP_WIDTH`), sampled every twentieth of a spacing."""
    _, lo, _, hi = space.bounds
    step = spacing / 20
    k = 10  # half a spacing, in samples
    ys = np.r_[np.arange(lo, hi, step), hi]  # the exact ends: a flat edge is its own body
    if len(ys) <= 2 * k:
        return lo, hi
    width = row_widths(space, ys)
    inward_up = np.r_[width[k:], np.full(k, np.inf)]  # half a spacing higher
    inward_down = np.r_[np.full(k, np.inf), width[:-k]]  # half a spacing lower
    body_low = np.flatnonzero(width >= TIP_WIDTH * np.minimum(inward_up, width.max()))
    body_high = np.flatnonzero(width >= TIP_WIDTH * np.minimum(inward_down, width.max()))
    bottom = ys[body_low[0]] if len(body_low) else lo
    top = ys[body_high[-1]] if len(body_high) else hi
    return (float(bottom), float(top)) if top > bottom else (lo, hi)


def snap_heights(space: BaseGeometry, tol: float) -> BaseGeometry:
    """``space`` with vertex heights within ``tol`` of each other made equal.

    Heights are grouped from the lowest up, a group spanning at most ``tol``, and every height
    moves to its group's lowest, so no vertex moves more than ``tol``. This makes edges that
    are horizontal up to input noise (lon/lat rounding, a rotation by a hair) exactly
    horizontal, so the sweep sees the same events and lattice lines meet them the same way.
    """
    if space.is_empty or tol <= 0:
        return space
    ys = np.unique(shapely.get_coordinates(space)[:, 1])
    reps = np.empty_like(ys)
    start = ys[0]
    for i, y in enumerate(ys.tolist()):
        if y - start > tol:
            start = y
        reps[i] = start

    def snap(pts: np.ndarray) -> np.ndarray:
        out = pts.copy()
        out[:, 1] = reps[np.searchsorted(ys, pts[:, 1])]
        return out

    snapped = shapely.transform(space, snap)
    if not snapped.is_valid:
        snapped = shapely.make_valid(snapped)
    return snapped


__all__ = ["TIP_WIDTH", "intervals_at", "lattice", "snap_heights", "swath_cover"]
