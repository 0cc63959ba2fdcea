"""The row graph the cells are chained from (:class:`RowGraph`): the rows as settled or
bridged, their intervals, the strips between them and the intervals each strip touches,
splinters and caps sorted out, in the sweep frame."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from ..geometry import as_multipolygon
from .cells import Strip
from .intervals import _strips
from .settle import BRIDGE, SHALLOWER, _settle, settled_or_bridged
from .splinters import _caps, _lone_splinters, _splinters


@dataclass(frozen=True, eq=False)
class RowGraph:
    """The rows' intervals and the strips between them: what a decomposition is built from,
    the same for every round of extra legs on the same rows (see :func:`rows_of`)."""

    ys: np.ndarray
    row_of: np.ndarray
    intervals: np.ndarray
    strips: tuple[Strip, ...]
    moved: dict
    gone: frozenset
    #: Legs that step off their row past a wiggle (see :func:`_bridged`): ``(y, x_left,
    #: x_right)`` -> the ``(m, 2)`` points flown between the two ends, left to right.
    bridges: dict = field(default_factory=dict)

    @property
    def deepest(self) -> float:
        """How far (metres) the farthest bridge steps off its row (0 without bridges)."""
        return max((float(np.abs(v[:, 1] - k[0]).max()) for k, v in self.bridges.items()),
                   default=0.0)


def rows_of(space: MultiPolygon | Polygon, ys: np.ndarray, spacing: float,
            bridge: float | None = None, *, settled=None,
            strip_cache: dict | None = None) -> RowGraph:
    """The :class:`RowGraph` of ``space`` (sweep frame) on rows near ``ys`` (sorted): rows
    settled off wiggles and bridged past them (by up to ``bridge`` spacings, default
    ``BRIDGE``; 0: no bridges), their intervals, the strips, moved cap rows and left-out
    splinters. ``settled``: :func:`_settle` of the same space and rows, and ``strip_cache``:
    the strips of rows asked for before, keyed by their heights (filled in here), both shared
    between the graphs of :func:`row_graphs`."""
    space = as_multipolygon(space)
    bridge = BRIDGE if bridge is None else bridge
    ys = np.asarray(ys, float)
    settled = settled if settled is not None else _settle(space, ys, spacing)
    if bridge > 0:
        ys, intervals, bridges = settled_or_bridged(space, ys, spacing, bridge, settled)
    else:
        ys, intervals, bridges = settled[0].copy(), list(settled[1]), {}
    row_of = np.concatenate([np.full(len(iv), k) for k, iv in enumerate(intervals)]).astype(int)
    ivs = np.vstack(intervals) if row_of.size else np.zeros((0, 2))
    splinters = _splinters(ivs, row_of, spacing)
    strip_cache = {} if strip_cache is None else strip_cache
    key = ys.tobytes()
    if key not in strip_cache:
        strip_cache[key] = _strips(space, ys)
    linked, moved, gone = _caps(_link(strip_cache[key], ys, row_of, ivs), ys, row_of, spacing)
    gone |= _lone_splinters(linked, np.flatnonzero(splinters))
    return RowGraph(ys, row_of, ivs, tuple(linked), moved, frozenset(gone), bridges)


def row_graphs(space: MultiPolygon | Polygon, ys: np.ndarray,
               spacing: float) -> list[RowGraph]:
    """:func:`rows_of` bridged up to ``BRIDGE`` spacings and then, while the last graph's
    bridges step farther than the next of the ``SHALLOWER`` limits, up to that limit (see
    :func:`boustro.planner.plan`, which flies the quickest). The rows are settled once, and
    the strips of the same rows made once."""
    space = as_multipolygon(space)
    ys = np.asarray(ys, float)
    settled, cache = _settle(space, ys, spacing), {}
    graphs = [rows_of(space, ys, spacing, settled=settled, strip_cache=cache)]
    for limit in SHALLOWER:
        if graphs[-1].deepest > limit * spacing + 1e-9:
            graphs.append(rows_of(space, ys, spacing, bridge=limit, settled=settled,
                                  strip_cache=cache))
    return graphs


def _link(pieces: list[tuple[int, Polygon]], ys: np.ndarray, row_of: np.ndarray,
          ivs: np.ndarray) -> list[Strip]:
    """The intervals each strip touches, below and above."""
    if not pieces:
        return []
    polys = [p for _, p in pieces]
    segs = shapely.linestrings(np.stack([np.column_stack([ivs[:, 0], ys[row_of]]),
                                         np.column_stack([ivs[:, 1], ys[row_of]])], axis=1))
    below: list[list[int]] = [[] for _ in polys]
    above: list[list[int]] = [[] for _ in polys]
    if len(segs):
        tree = shapely.STRtree(polys)
        iv_i, st_i = tree.query(segs, predicate="intersects")
        for i, s in zip(iv_i.tolist(), st_i.tolist(), strict=True):
            k = pieces[s][0]
            if row_of[i] == k - 1:
                below[s].append(i)
            elif row_of[i] == k:
                above[s].append(i)
    return [Strip(p, tuple(sorted(b)), tuple(sorted(a)), k)
            for (k, p), b, a in zip(pieces, below, above, strict=True)]


__all__ = ["RowGraph", "row_graphs", "rows_of"]
