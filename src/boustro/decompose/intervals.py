"""Where rows meet the free space: each row's intervals (the longest legs it allows) and
widths, the band between two heights and the strips between neighbouring rows, in the
sweep frame (rows horizontal, metres)."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon, box
from shapely.geometry.base import BaseGeometry

from ..geometry import polygons_of


def row_intervals(space: BaseGeometry, ys: np.ndarray, min_len: float) -> list[np.ndarray]:
    """For each height in ``ys``, the ``(m, 2)`` intervals ``(x_left, x_right)`` of the closed
    ``space`` on that horizontal line, sorted by ``x``, those no longer than ``min_len``
    dropped.

    Crossings are counted with the half-open rules ``[y_lo, y_hi)`` and ``(y_lo, y_hi]`` on
    every edge (each gives an even count per line, the parity rule then gives the interior
    just above and just below the line), and the two sets of intervals are united, all rows at
    once."""
    rows, out = _united(space, np.asarray(ys, float), min_len)
    bounds = np.searchsorted(rows, np.arange(len(ys) + 1))
    return [out[bounds[i]:bounds[i + 1]] for i in range(len(ys))]


def row_widths(space: BaseGeometry, ys: np.ndarray) -> np.ndarray:
    """The length of ``space`` on each horizontal line at heights ``ys`` (as
    :func:`row_intervals`, summed per row)."""
    rows, out = _united(space, np.asarray(ys, float), 0.0)
    return np.bincount(rows, weights=out[:, 1] - out[:, 0], minlength=len(ys))


def _united(space: BaseGeometry, ys: np.ndarray, min_len: float) -> tuple[np.ndarray, np.ndarray]:
    """The row (index into ``ys``) and ends of every interval, sorted by row and ``x``."""
    edges = _edges(space)
    rows, lo, hi = (np.concatenate(v) for v in zip(
        *(_crossings(edges, ys, lower_closed=r) for r in (True, False)), strict=True))
    if not len(rows):
        return np.zeros(0, int), np.zeros((0, 2))
    # Union within each row in one pass: shift row k by k spans so rows never overlap, then a
    # running maximum of the right ends finds where a new interval starts.
    x0, x1 = float(min(lo.min(), 0.0)), float(hi.max())
    shift = rows * (x1 - x0 + 1.0) - x0
    a, b = lo + shift, hi + shift
    order = np.lexsort((a, rows))
    rows, a, b, shift = rows[order], a[order], b[order], shift[order]
    reach = np.maximum.accumulate(b)
    first = np.flatnonzero(np.r_[True, a[1:] > reach[:-1]])
    last = np.r_[first[1:], len(a)] - 1
    left, right = a[first] - shift[first], reach[last] - shift[first]
    keep = right - left > min_len
    return rows[first][keep], np.column_stack([left[keep], right[keep]])


def _edges(space: BaseGeometry) -> np.ndarray:
    segs = []
    for poly in polygons_of(space):
        for ring in [poly.exterior, *poly.interiors]:
            c = np.asarray(ring.coords)[:, :2]
            segs.append(np.hstack([c[:-1], c[1:]]))
    return np.vstack(segs) if segs else np.zeros((0, 4))


def _crossings(edges: np.ndarray, ys: np.ndarray,
               lower_closed: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The intervals of the parity rule on the lines at heights ``ys`` as three arrays: the
    row of each, and its left and right ends."""
    x0, y0, x1, y1 = edges.T
    lo, hi = np.minimum(y0, y1), np.maximum(y0, y1)
    order_y = np.argsort(ys, kind="stable")
    sorted_ys = ys[order_y]
    side = "left" if lower_closed else "right"
    first = np.searchsorted(sorted_ys, lo, side=side)
    last = np.searchsorted(sorted_ys, hi, side=side)
    count = np.where(hi > lo, last - first, 0)
    e = np.repeat(np.arange(len(edges)), count)
    k = np.repeat(first, count) + (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count,
                                                                      count))
    y = sorted_ys[k]
    t = (y - y0[e]) / (y1[e] - y0[e])
    x = x0[e] + t * (x1[e] - x0[e])
    row = order_y[k]
    order = np.lexsort((x, row))
    row, x = row[order], x[order]
    return row[0::2], x[0::2], x[1::2]


def band(space: BaseGeometry, y0: float, y1: float, x0: float | None = None,
         x1: float | None = None, exact: bool = False) -> BaseGeometry:
    """The part of ``space`` between heights ``y0`` and ``y1`` (and ``x0`` and ``x1`` when
    given): GEOS's fast rectangle clip, or its general intersection where the clip meets a
    degenerate ring or ``exact`` asks for it (the clip can return a ring touching itself
    where ``space`` is a hair wide, which a later overlay refuses)."""
    if x0 is None or x1 is None:
        x0, _, x1, _ = space.bounds
        x0, x1 = x0 - 1.0, x1 + 1.0
        return band(space, y0, y1, x0, x1, exact)
    if not exact:
        try:
            return shapely.clip_by_rect(space, x0, y0, x1, y1)
        except shapely.errors.GEOSException:
            pass
    return shapely.intersection(space, box(x0, y0, x1, y1))


def _strips(space: BaseGeometry, ys: np.ndarray) -> list[tuple[int, Polygon]]:
    """Every strip as ``(k, polygon)``: between rows ``k - 1`` and ``k`` (``k = 0`` below the
    first row, ``k = len(ys)`` above the last)."""
    _, y0, _, y1 = space.bounds
    cuts = np.concatenate([[y0 - 1.0], ys, [y1 + 1.0]])
    out = []
    for k in range(len(cuts) - 1):
        parts = polygons_of(band(space, cuts[k], cuts[k + 1]))
        if parts and not shapely.is_valid(parts).all():
            # (the clip crossed a ring over itself where a wiggle meets the row: the general
            # intersection does not, and every overlay of the strips needs them valid)
            parts = polygons_of(band(space, cuts[k], cuts[k + 1], exact=True))
        out += [(k, p) for p in parts if p.area > 0]
    return out


def _length(iv: np.ndarray) -> float:
    return float((iv[:, 1] - iv[:, 0]).sum()) if len(iv) else 0.0


def _overlap(a: np.ndarray, b: np.ndarray) -> float:
    """Length of x shared by two rows' intervals."""
    total = 0.0
    for a0, a1 in a.tolist():
        lo = np.maximum(b[:, 0], a0)
        hi = np.minimum(b[:, 1], a1)
        total += float(np.clip(hi - lo, 0, None).sum())
    return total


__all__ = ["band", "row_intervals", "row_widths"]
