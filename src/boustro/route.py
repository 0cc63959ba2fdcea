"""Routing: the order of flight through the cells, each cell's entry corner, and the
transitions between cells as shortest paths inside the free space.

Shortest paths come from :class:`boustro.paths.Router` (A* on the reflex-vertex visibility
graph). When no path inside the free space joins two cells,
a *transit* is sought inside the boundary clear of every zone's margin; when none exists either,
the flight is split into parts.

Geometry in the sweep frame, metres.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from .model import PieceKind
from .paths import Router
from .sweep import CellLegs, Zigzag, flown_back, zigzag


class HopKind(StrEnum):
    """How the flight gets from one cell to the next."""

    #: Inside the free space: flown as a piece of kind :attr:`PieceKind.TRANSITION`.
    TRANSITION = PieceKind.TRANSITION.value
    #: Inside the boundary, clear of every zone's margin: a :attr:`PieceKind.TRANSIT`.
    TRANSIT = PieceKind.TRANSIT.value
    #: No safe way: a new flight part starts.
    BREAK = "break"


@dataclass(frozen=True, eq=False)
class Hop:
    """How the flight gets from one cell to the next (``kind``, see :class:`HopKind`) and its
    path (``None`` for a break)."""

    kind: HopKind
    coords: np.ndarray | None


@dataclass(frozen=True, eq=False)
class Route:
    """The zig-zag chosen for each cell (in visiting order, cells without legs left out) and
    the hop before each cell but the first."""

    cells: tuple[int, ...]
    zigzags: tuple[Zigzag, ...]
    hops: tuple[Hop, ...]
    #: The zig-zags' and hops' length, or time with a ``pace`` (no home transits).
    cost: float = 0.0


def _cost(d: np.ndarray, pace=None) -> np.ndarray:
    """Cost of displacements ``d`` (``(..., 2)``): metres, or seconds with ``pace`` (seconds
    per metre along unit directions, ``(n, 2) -> (n,)``: the wind's effect)."""
    d = np.asarray(d, float)
    length = np.hypot(d[..., 0], d[..., 1])
    if pace is None:
        return length
    flat = d.reshape(-1, 2)
    n = np.hypot(*flat.T)
    out = np.zeros(len(flat))
    moving = n > 1e-12
    out[moving] = n[moving] * pace(flat[moving] / n[moving, None])
    return out.reshape(length.shape)


def _zigzag_cost(z: Zigzag, pace=None) -> float:
    return float(_cost(np.diff(z.points, axis=0), pace).sum())


def _corners(options: list[list[Zigzag]], start: np.ndarray | None,
             end: np.ndarray | None, pace=None,
             own: list[np.ndarray] | None = None,
             closed: bool = False) -> tuple[float, list[int]]:
    """Each cell's option (entry corner) by dynamic programming over the order given, with
    hops measured straight (exact where the segment lies in the free space, a lower bound
    elsewhere), from ``start`` and back to ``end`` when given; in metres, or in seconds with
    ``pace`` (see :func:`_cost`); ``own``: each option's cost, if known. ``closed`` (without
    ``start`` and ``end``): the flight comes back to where it began, the first cell's entry.
    Returns the least total and the options chosen."""
    if own is None:
        own = [np.array([_zigzag_cost(z, pace) for z in zs]) for zs in options]
    if closed and start is None and end is None:
        best: tuple[float, list[int]] | None = None
        for j0, z0 in enumerate(options[0]):  # each first corner, and back to it
            total, chosen = _corners([[z0], *options[1:]], None, z0.entry, pace,
                                     [own[0][j0:j0 + 1], *own[1:]])
            if best is None or total < best[0] - 1e-9:
                best = (total, [j0, *chosen[1:]])
        assert best is not None
        return best

    def gap(a: np.ndarray, zs: list[Zigzag], into: bool) -> np.ndarray:
        pts = np.array([z.entry if into else z.exit for z in zs])
        return _cost(pts - a if into else a - pts, pace)

    first = own[0] + (gap(start, options[0], into=True) if start is not None else 0.0)
    cost = [first]
    back: list[np.ndarray] = [np.full(len(options[0]), -1)]
    for k in range(1, len(options)):
        exits = np.array([zp.exit for zp in options[k - 1]])
        entries = np.array([z.entry for z in options[k]])
        hop = _cost(entries[None, :, :] - exits[:, None, :], pace)
        total = cost[-1][:, None] + hop
        arg = np.argmin(total, axis=0)
        cost.append(total[arg, np.arange(len(entries))] + own[k])
        back.append(arg)
    last = cost[-1] + (gap(end, options[-1], into=False) if end is not None else 0.0)
    j = int(np.argmin(last))
    chosen = [0] * len(options)
    for k in range(len(options) - 1, -1, -1):
        chosen[k] = j
        j = int(back[k][j])
    return float(np.min(last)), chosen


#: Up to this many cells, the nearest-first order is tried too, each order judged by its
#: routed length (straight distances mislead where hops wind round zones).
FEW_CELLS = 16


def route(cell_legs: list[CellLegs] | None, free: Router,
          transit: Callable[[], Router | None] | None = None,
          start: np.ndarray | None = None, end: np.ndarray | None = None,
          pace=None, bound: float = math.inf, closed: bool = False,
          options: tuple[list[int], dict[int, list[Zigzag]]] | None = None) -> Route:
    """Choose each cell's entry corner (first or last leg, left or right end) so the hops
    between cells, from ``start`` and back to ``end`` when given, are shortest (see
    :func:`_corners`), then find each hop as a shortest path. Cells are flown in the order
    given or in reverse, whichever is shorter on straight distances; with few cells the
    nearest-first order competes too, on routed lengths. With ``pace`` (seconds per metre by
    direction, in the sweep frame) "shorter" means quicker in the wind. ``closed`` (no
    ``start`` or ``end``): the corners are chosen for a flight that comes back to where it
    began (a flight without a launch point, which lands where it took off). ``options``:
    the order and each unit's zig-zags, given (cells swept in directions of their own,
    :mod:`boustro.directions`) instead of made from ``cell_legs``.

    A route whose cost (legs and hops, without ``start`` and ``end``) cannot come under
    ``bound`` by straight hops, in any order it would try, is not routed: it comes back
    empty with an infinite cost."""
    order, options = _options(cell_legs) if options is None else options
    if not order:
        return Route((), (), ())
    costs = _option_costs(options, pace)
    best = None
    for seq in [order, order[::-1]] if start is not None or end is not None else [order]:
        total, chosen = _corners([options[i] for i in seq], start, end, pace,
                                 [costs[i] for i in seq], closed)
        if best is None or total < best[0] - 1e-9:
            best = (total, seq, chosen)
    nearest = _nearest_first(order, options, start) if 2 < len(order) <= FEW_CELLS else None
    if bound < math.inf and _least(order, options, costs, nearest, pace) > bound:
        return Route((), (), (), math.inf)
    router: dict[str, Router | None] = {}
    found = _routed(best[1], best[2], options, free, transit, router, pace)
    if nearest is not None:
        other = _routed(nearest, _corners([options[i] for i in nearest], start, end, pace,
                                          [costs[i] for i in nearest], closed)[1],
                        options, free, transit, router, pace)
        if other[0] < found[0] - 1e-9:
            found = other
    return found[1]


def cost_bound(cell_legs: list[CellLegs], start: np.ndarray | None = None,
               pace=None) -> float:
    """A lower bound of :func:`route`'s cost for ``cell_legs``: its legs and connections, and
    straight hops, in the best order it would try (metres, or seconds with ``pace``)."""
    order, options = _options(cell_legs)
    if not order:
        return 0.0
    nearest = _nearest_first(order, options, start) if 2 < len(order) <= FEW_CELLS else None
    return _least(order, options, _option_costs(options, pace), nearest, pace)


def _options(cell_legs: list[CellLegs]) -> tuple[list[int], dict[int, list[Zigzag]]]:
    """The cells with legs, and each one's four zig-zags (from the bottom leg's left and
    right ends, then from the top leg's): those from the top are those from the bottom
    flown back (from the top's left end, the one from the bottom that ends there)."""
    order = [i for i, cl in enumerate(cell_legs) if len(cl.rows)]
    out = {}
    for i in order:
        left, right = zigzag(cell_legs[i], True, True), zigzag(cell_legs[i], True, False)
        odd = len(cell_legs[i].rows) % 2 == 1  # then each ends on the side it did not start
        top_left, top_right = (right, left) if odd else (left, right)
        out[i] = [left, right, flown_back(top_left), flown_back(top_right)]
    return order, out


def _option_costs(options: dict[int, list[Zigzag]], pace) -> dict[int, np.ndarray]:
    """Each option's cost (:func:`_zigzag_cost`); in the wind, every segment of every option
    through one call of ``pace``."""
    if pace is None:
        return {i: np.array([_zigzag_cost(z) for z in zs]) for i, zs in options.items()}
    steps = [np.diff(z.points, axis=0) for zs in options.values() for z in zs]
    cost = _cost(np.vstack(steps), pace) if steps else np.zeros(0)
    ends = np.cumsum([len(d) for d in steps], dtype=int)
    each = [float(cost[e - len(d):e].sum()) for d, e in zip(steps, ends.tolist(), strict=True)]
    out, k = {}, 0
    for i, zs in options.items():
        out[i] = np.array(each[k:k + len(zs)])
        k += len(zs)
    return out


def _least(order: list[int], options, costs, nearest: list[int] | None, pace) -> float:
    """The least cost, hops straight, of the orders :func:`route` tries."""
    return min(_corners([options[i] for i in seq], None, None, pace, [costs[i] for i in seq])[0]
               for seq in (order, order[::-1], nearest or order))


def _routed(seq: list[int], chosen: list[int], options, free: Router, transit,
            router: dict, pace=None) -> tuple[float, Route]:
    """The route flying ``seq`` with options ``chosen``, and its length or time (a break
    between flight parts counts as never shorter)."""
    zigzags = tuple(options[i][c] for i, c in zip(seq, chosen, strict=True))
    hops = tuple(_hop(a.exit, b.entry, free, transit, router)
                 for a, b in itertools.pairwise(zigzags))
    total = sum(_zigzag_cost(z, pace) for z in zigzags) + sum(
        math.inf if h.coords is None else float(_cost(np.diff(h.coords, axis=0), pace).sum())
        for h in hops)
    return total, Route(tuple(seq), zigzags, hops, total)


def _nearest_first(order: list[int], options: dict[int, list[Zigzag]],
                   start: np.ndarray | None) -> list[int]:
    """Another order to try: from the first cell (or the one nearest ``start``), always on to
    the cell with an entry nearest any exit of the cell before (straight distances)."""
    entries = {i: np.array([z.entry for z in options[i]]) for i in order}
    exits = {i: np.array([z.exit for z in options[i]]) for i in order}

    def gap(pts: np.ndarray, i: int) -> float:
        return float(np.hypot(*(entries[i][None, :, :] - pts[:, None, :]).transpose(
            2, 0, 1)).min())

    left = list(order)
    first = left[0] if start is None else min(left, key=lambda i: gap(start[None, :], i))
    seq = [first]
    left.remove(first)
    while left:
        nxt = min(left, key=lambda i: gap(exits[seq[-1]], i))
        seq.append(nxt)
        left.remove(nxt)
    return seq


def _hop(a: np.ndarray, b: np.ndarray, free: Router, transit, made: dict) -> Hop:
    """A transition inside the free space, else a transit clear of the zones, else a break."""
    p = free.path(a, b)
    if p is not None:
        return Hop(HopKind.TRANSITION, p)
    if transit is not None:
        if "router" not in made:
            made["router"] = transit()
        if made["router"] is not None:
            p = made["router"].path(a, b)
            if p is not None:
                return Hop(HopKind.TRANSIT, p)
    return Hop(HopKind.BREAK, None)


__all__ = ["FEW_CELLS", "Hop", "HopKind", "Route", "cost_bound", "route"]
