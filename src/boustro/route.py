"""Routing: the order of flight through the cells, each cell's entry corner, and the
transitions between cells as shortest paths inside the free space.

Shortest paths in a polygonal domain bend only at reflex vertices, so the search runs A* over
the visibility graph of the domain's reflex vertices (visibility decided by shapely's
``covers`` against the domain grown by a sub-millimetre slack), with rows of the graph computed
only for the vertices the search expands. When no path inside the free space joins two cells,
a *transit* is sought inside the boundary clear of every zone's margin; when none exists either,
the flight is split into parts.

Geometry in the sweep frame, metres.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point
from shapely.geometry.polygon import orient

from .geometry import as_ring, turn_cross
from .sweep import CellLegs, Zigzag, zigzag

#: Grow the routing domain by this much (metres) so paths along its walls count as inside.
SLACK = 1e-5


class Router:
    """Shortest paths inside one polygonal domain (a MultiPolygon in metres)."""

    def __init__(self, space: MultiPolygon) -> None:
        self.space = space
        self._grown = space.buffer(SLACK, join_style="mitre")
        shapely.prepare(self._grown)
        nodes = []
        for poly in space.geoms:
            poly = orient(poly, 1.0)
            for ring in [poly.exterior, *poly.interiors]:
                r = as_ring(ring.coords)
                nodes.append(r[turn_cross(r) < 0])
        self.nodes = np.vstack(nodes) if nodes else np.zeros((0, 2))
        self._rows: dict[int, np.ndarray] = {}
        self._parts = list(space.geoms)
        self._tree = shapely.STRtree(self._parts)

    def component(self, p: np.ndarray) -> int:
        """Index of the piece of the domain containing ``p`` (nearest piece if on none)."""
        pt = Point(p)
        hits = self._tree.query(pt, predicate="intersects")
        if len(hits):
            return int(hits[0])
        return int(self._tree.nearest(pt))

    def visible(self, p: np.ndarray, targets: np.ndarray) -> np.ndarray:
        if not len(targets):
            return np.zeros(0, bool)
        src = np.broadcast_to(p, targets.shape)
        lines = shapely.linestrings(np.stack([src, targets], axis=1))
        return shapely.covers(self._grown, lines)

    def _row(self, i: int) -> np.ndarray:
        row = self._rows.get(i)
        if row is None:
            row = self.visible(self.nodes[i], self.nodes)
            row[i] = False
            self._rows[i] = row
        return row

    def path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        """Shortest path from ``a`` to ``b`` inside the domain as an ``(k, 2)`` array, or
        ``None`` when they lie in pieces that do not touch."""
        a = np.asarray(a, float)
        b = np.asarray(b, float)
        if self.visible(a, b[None, :])[0]:
            return np.array([a, b])
        if self.component(a) != self.component(b):
            return None
        nodes = self.nodes
        n = len(nodes)
        to_b = self.visible(b, nodes)
        from_a = self.visible(a, nodes)
        h = np.hypot(*(nodes - b).T)
        g = np.full(n, math.inf)
        parent = np.full(n, -1)
        da = np.hypot(*(nodes - a).T)
        g[from_a] = da[from_a]
        heap = [(g[i] + h[i], i) for i in np.flatnonzero(from_a).tolist()]
        heapq.heapify(heap)
        best, best_last = math.inf, -2
        done = np.zeros(n, bool)
        while heap:
            f, u = heapq.heappop(heap)
            if f >= best:
                break
            if done[u]:
                continue
            done[u] = True
            if to_b[u] and g[u] + h[u] < best:
                best, best_last = g[u] + h[u], u
            row = self._row(u)
            cand = np.flatnonzero(row & ~done)
            if not len(cand):
                continue
            w = g[u] + np.hypot(*(nodes[cand] - nodes[u]).T)
            better = w < g[cand]
            for j, wj in zip(cand[better].tolist(), w[better].tolist(), strict=True):
                g[j] = wj
                parent[j] = u
                heapq.heappush(heap, (wj + h[j], j))
        if best_last < 0:
            return None
        chain = []
        u = best_last
        while u >= 0:
            chain.append(nodes[u])
            u = parent[u]
        return np.vstack([a[None, :], np.array(chain[::-1]), b[None, :]])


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


def _length(p: np.ndarray | None) -> float:
    if p is None:
        return math.inf
    return float(np.hypot(*np.diff(p, axis=0).T).sum())


def route(cell_legs: list[CellLegs], free: Router, transit: Router | None) -> Route:
    """Choose each cell's entry corner (first or last leg, left or right end) by dynamic
    programming over the visiting order so the hops between cells are shortest, then find the
    hops. Cells are flown in the order given."""
    order = [i for i, cl in enumerate(cell_legs) if len(cl.rows)]
    options = [
        [z for z in (zigzag(cell_legs[i], fb, fl) for fb in (True, False) for fl in (True, False))
         if z is not None]
        for i in order
    ]
    cache: dict[tuple, tuple[str, np.ndarray | None]] = {}

    def hop(a: np.ndarray, b: np.ndarray) -> tuple[str, np.ndarray | None]:
        key = (*a.tolist(), *b.tolist())
        if key not in cache:
            p = free.path(a, b)
            kind = "transition"
            if p is None and transit is not None:
                p, kind = transit.path(a, b), "transit"
            cache[key] = (kind, p) if p is not None else ("break", None)
        return cache[key]

    if not order:
        return Route((), (), ())
    # cost[k][j]: least length up to the exit of cell k flown as option j.
    cost = [[z.length for z in options[0]]]
    back: list[list[int]] = [[-1] * len(options[0])]
    for k in range(1, len(order)):
        row, brow = [], []
        for z in options[k]:
            best, arg = math.inf, 0
            for j, zp in enumerate(options[k - 1]):
                # Straight-line distance is a lower bound: skip the search when it cannot win.
                lb = cost[k - 1][j] + float(np.hypot(*(zp.exit - z.entry)))
                if lb >= best:
                    continue
                kind, p = hop(zp.exit, z.entry)
                c = cost[k - 1][j] + (_length(p) if kind != "break" else 1e12)
                if c < best:
                    best, arg = c, j
            row.append(best + z.length)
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
