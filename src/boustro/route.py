"""Routing: the order of flight through the cells, each cell's entry corner, and the
transitions between cells as shortest paths inside the free space.

Shortest paths come from :class:`boustro.paths.Router` (A* on the reflex-vertex visibility
graph). When no path inside the free space joins two cells,
a *transit* is sought inside the boundary clear of every zone's margin; when none exists either,
the flight is split into parts.

Geometry in the sweep frame, metres.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .paths import Router
from .sweep import CellLegs, Zigzag, zigzag


@dataclass(frozen=True, eq=False)
class Hop:
    """How the flight gets from one cell to the next: ``kind`` is ``"transition"`` (inside the
    free space), ``"transit"`` (inside the boundary, clear of zones) or ``"break"`` (a new
    flight part starts)."""

    kind: str
    coords: np.ndarray | None


@dataclass(frozen=True, eq=False)
class Route:
    """The zig-zag chosen for each cell (in visiting order, cells without legs left out) and
    the hop before each cell but the first."""

    cells: tuple[int, ...]
    zigzags: tuple[Zigzag, ...]
    hops: tuple[Hop, ...]


def route(cell_legs: list[CellLegs], free: Router,
          transit: Callable[[], Router | None] | None = None) -> Route:
    """Choose each cell's entry corner (first or last leg, left or right end) by dynamic
    programming over the visiting order so the hops between cells are shortest (measured as
    straight distances, a lower bound of the path inside the free space), then find each hop
    as a shortest path. Cells are flown in the order given."""
    order = [i for i, cl in enumerate(cell_legs) if len(cl.rows)]
    options = [
        [z for z in (zigzag(cell_legs[i], fb, fl) for fb in (True, False) for fl in (True, False))
         if z is not None]
        for i in order
    ]
    cache: dict[tuple, tuple[str, np.ndarray | None]] = {}
    made: dict[str, Router | None] = {}

    def estimate(zs: list[Zigzag], z: Zigzag) -> np.ndarray:
        """Hop lengths from each option's exit to ``z``'s entry: the straight distance, which
        is exact where the segment lies in the free space and a lower bound elsewhere."""
        exits = np.array([zp.exit for zp in zs])
        return np.hypot(*(exits - z.entry).T)

    def hop(a: np.ndarray, b: np.ndarray) -> tuple[str, np.ndarray | None]:
        key = (*a.tolist(), *b.tolist())
        if key not in cache:
            p = free.path(a, b)
            kind = "transition"
            if p is None and transit is not None:
                if "router" not in made:
                    made["router"] = transit()
                if made["router"] is not None:
                    p, kind = made["router"].path(a, b), "transit"
            cache[key] = (kind, p) if p is not None else ("break", None)
        return cache[key]

    if not order:
        return Route((), (), ())
    # cost[k][j]: least length up to the exit of cell k flown as option j.
    cost = [[z.length for z in options[0]]]
    back: list[list[int]] = [[-1] * len(options[0])]
    for k in range(1, len(order)):
        row, brow = [], []
        prev_cost = np.asarray(cost[k - 1])
        for z in options[k]:
            total = prev_cost + estimate(options[k - 1], z)
            arg = int(np.argmin(total))
            row.append(float(total[arg]) + z.length)
            brow.append(arg)
        cost.append(row)
        back.append(brow)
    j = int(np.argmin(cost[-1]))
    chosen = [0] * len(order)
    for k in range(len(order) - 1, -1, -1):
        chosen[k] = j
        j = back[k][j]
    zigzags = tuple(options[k][chosen[k]] for k in range(len(order)))
    hops = []
    for k in range(1, len(order)):
        kind, p = hop(zigzags[k - 1].exit, zigzags[k].entry)
        hops.append(Hop(kind, p))
    return Route(tuple(order), zigzags, tuple(hops))
