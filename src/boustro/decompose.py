"""Boustrophedon decomposition of the free space in the sweep frame (legs horizontal).

A horizontal sweep line moves up through the vertices in lexicographic ``(y, x)`` order; that
order is a symbolic tilt of the sweep line, so edges parallel to it and several vertices at one
height need no special cases. At each vertex the number of free-space intervals on the sweep
line changes only at a *split* (a reflex local minimum: one interval becomes two) or a *merge*
(a reflex local maximum: two become one); there the current cells are cut by the horizontal
segment through the vertex between the nearest walls, as in Choset's boustrophedon cellular
decomposition. Every horizontal line meets each resulting cell in one interval.

The cells form an adjacency graph (cells sharing a cut); a depth-first search orders them so
that consecutive cells are neighbours where possible, and consecutive stacked cells whose union
is still met by every horizontal line in one interval are merged.

Input rings follow the library convention (outer counter-clockwise, holes clockwise, interior
on the left); units are metres.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

from .errors import InfeasiblePlan
from .geometry import REL_EPS, as_ring, drop_degenerate, extent


@dataclass(frozen=True, eq=False)
class SweepCell:
    """A cell in the sweep frame.

    ``left`` and ``right`` are its walls as ``(k, 2)`` chains with y non-decreasing from
    ``ybot`` to ``ytop``; horizontal runs may appear inside a chain (steps of the wall). The
    cell is the area between the chains; every horizontal line meets it in one interval.
    """

    left: np.ndarray
    right: np.ndarray
    ybot: float
    ytop: float

    @cached_property
    def polygon(self) -> Polygon:
        ring = np.vstack([self.right, self.left[::-1]])
        keep = np.ones(len(ring), bool)
        keep[1:] = np.any(np.diff(ring, axis=0) != 0, axis=1)
        poly = Polygon(ring[keep])
        if not poly.is_valid:
            poly = shapely.make_valid(poly)
            parts = [g for g in getattr(poly, "geoms", [poly]) if isinstance(g, Polygon)]
            poly = max(parts, key=lambda g: g.area) if parts else Polygon()
        return poly

    def x_at(self, y: float) -> tuple[float, float]:
        """The cell's interval ``(x_left, x_right)`` on the closed cell at height ``y``.

        At a step of a wall exactly at ``y`` (a horizontal run of the chain) the outer end is
        taken: the run lies on the cell's boundary, so the widest interval is still in the
        closed cell.
        """
        return _chain_x(self.left, y, outer=min), _chain_x(self.right, y, outer=max)


def _chain_x(chain: np.ndarray, y: float, outer) -> float:
    ys = chain[:, 1]
    lo = int(np.searchsorted(ys, y, side="left"))
    hi = int(np.searchsorted(ys, y, side="right"))
    if lo < hi:
        return float(outer(chain[lo:hi, 0]))
    if lo == 0:
        return float(chain[0, 0])
    if lo >= len(chain):
        return float(chain[-1, 0])
    (x0, y0), (x1, y1) = chain[lo - 1], chain[lo]
    return float(x0 + (y - y0) * (x1 - x0) / (y1 - y0))


def wall_between(chain: np.ndarray, y0: float, y1: float, left: bool) -> np.ndarray:
    """The wall's vertices between its points at heights ``y0`` and ``y1`` (either order), in
    the order met going from ``y0`` to ``y1``, leaving out the two end points themselves.

    Where the wall has a run at one of those heights, the end point is the run's outer vertex
    (as in :meth:`SweepCell.x_at`) and the walk follows the run from there instead of cutting
    across it.
    """
    lo_y, hi_y = min(y0, y1), max(y0, y1)
    ys = chain[:, 1]
    pick = np.argmin if left else np.argmax

    def outer_index(y: float) -> int | None:
        lo = int(np.searchsorted(ys, y, side="left"))
        hi = int(np.searchsorted(ys, y, side="right"))
        return lo + int(pick(chain[lo:hi, 0])) if lo < hi else None

    i = outer_index(lo_y)
    start = i + 1 if i is not None else int(np.searchsorted(ys, lo_y, side="left"))
    j = outer_index(hi_y)
    end = j if j is not None else int(np.searchsorted(ys, hi_y, side="left"))
    seg = chain[start:end] if end > start else chain[:0]
    return seg if y0 <= y1 else seg[::-1]


@dataclass(frozen=True, eq=False)
class Decomposition:
    """Cells before merging (``raw``, with ``raw_edges`` as (lower, upper) index pairs) and
    after merging (``cells``, in visiting order, with ``edges`` between their indices)."""

    raw: tuple[SweepCell, ...]
    raw_edges: tuple[tuple[int, int], ...]
    cells: tuple[SweepCell, ...]
    edges: tuple[tuple[int, int], ...]


class _Open:
    __slots__ = ("id", "left", "left_edge", "right", "right_edge", "ybot")

    def __init__(self, cid, left_edge, right_edge, left, right, ybot):
        self.id = cid
        self.left_edge = left_edge
        self.right_edge = right_edge
        self.left = left
        self.right = right
        self.ybot = ybot


def _trim_runs(chain: list[tuple[float, float]]) -> np.ndarray:
    """Drop the bottom and top horizontal runs of a wall but their inner ends: the bottom and
    top of a cell are straight segments between the two walls."""
    a = np.asarray(chain, dtype=float)
    keep = np.ones(len(a), bool)
    keep[1:] = np.any(np.diff(a, axis=0) != 0, axis=1)
    a = a[keep]
    if len(a) < 2:
        return a
    ybot, ytop = a[0, 1], a[-1, 1]
    i = int(np.searchsorted(a[:, 1], ybot, side="right")) - 1
    j = int(np.searchsorted(a[:, 1], ytop, side="left"))
    if j <= i:
        return a[[i]] if ybot == ytop else a
    return a[i : j + 1]


def sweep_cells(
    rings: list[np.ndarray], eps: float
) -> tuple[list[SweepCell], list[tuple[int, int]]]:
    """Cells of the boustrophedon decomposition of the area bounded by ``rings``.

    ``rings``: outer rings counter-clockwise, holes clockwise (interior on the left), no two
    rings touching. Returns the cells and the (lower, upper) pairs of cells that share a cut.
    """
    sizes = [len(r) for r in rings]
    pts = np.vstack(rings)
    n = len(pts)
    starts = np.cumsum([0, *sizes[:-1]])
    prev = np.empty(n, int)
    nxt = np.empty(n, int)
    for s, k in zip(starts, sizes, strict=True):
        idx = np.arange(s, s + k)
        prev[idx] = np.roll(idx, 1)
        nxt[idx] = np.roll(idx, -1)
    X, Y = pts[:, 0], pts[:, 1]
    order = np.lexsort((X, Y))
    rank = np.empty(n, int)
    rank[order] = np.arange(n)
    ax, ay = X - X[prev], Y - Y[prev]
    bx, by = X[nxt] - X, Y[nxt] - Y
    cross = ax * by - ay * bx

    def x_at(edge: tuple[int, int], y: float) -> float:
        lo, hi = edge
        y0, y1 = Y[lo], Y[hi]
        if y1 == y0:
            return float(X[hi])
        return float(X[lo] + (y - y0) * (X[hi] - X[lo]) / (y1 - y0))

    active: list[_Open] = []
    by_edge: dict[tuple[int, int], _Open] = {}
    cells: dict[int, SweepCell] = {}
    adjacency: list[tuple[int, int]] = []
    counter = [0]

    def open_cell(left_edge, right_edge, left, right, ybot) -> _Open:
        c = _Open(counter[0], left_edge, right_edge, left, right, ybot)
        counter[0] += 1
        by_edge[left_edge] = c
        by_edge[right_edge] = c
        return c

    def close(c: _Open, ytop: float) -> None:
        by_edge.pop(c.left_edge, None)
        by_edge.pop(c.right_edge, None)
        cells[c.id] = SweepCell(_trim_runs(c.left), _trim_runs(c.right), c.ybot, ytop)

    def fail(v: int, what: str) -> InfeasiblePlan:
        return InfeasiblePlan(
            f"decomposition failed at ({X[v]:.6g}, {Y[v]:.6g}) in the sweep frame: {what}; "
            "the free space may touch itself there (try a slightly different margin or angle)"
        )

    for v in order.tolist():
        p, q = int(prev[v]), int(nxt[v])
        vx, vy = float(X[v]), float(Y[v])
        p_up, q_up = rank[p] > rank[v], rank[q] > rank[v]
        if p_up and q_up:
            if cross[v] > 0:  # start: a new interval opens
                pos = 0
                while pos < len(active) and x_at(active[pos].left_edge, vy) < vx:
                    pos += 1
                active.insert(pos, open_cell((v, p), (v, q), [(vx, vy)], [(vx, vy)], vy))
            else:  # split: one interval becomes two
                pos = -1
                for i, c in enumerate(active):
                    if x_at(c.left_edge, vy) - eps <= vx <= x_at(c.right_edge, vy) + eps:
                        pos = i
                        break
                if pos < 0:
                    raise fail(v, "no cell contains a split vertex")
                c = active[pos]
                xl, xr = x_at(c.left_edge, vy), x_at(c.right_edge, vy)
                c.left.append((xl, vy))
                c.right.append((xr, vy))
                close(c, vy)
                lc = open_cell(c.left_edge, (v, q), [(xl, vy)], [(vx, vy)], vy)
                rc = open_cell((v, p), c.right_edge, [(vx, vy)], [(xr, vy)], vy)
                active[pos : pos + 1] = [lc, rc]
                adjacency += [(c.id, lc.id), (c.id, rc.id)]
        elif not p_up and not q_up:
            a = by_edge.get((p, v))
            b = by_edge.get((q, v))
            if a is None or b is None:
                raise fail(v, "an edge ending here is not on the sweep line")
            if cross[v] > 0:  # end: an interval closes
                if a is not b:
                    raise fail(v, "the walls of a closing cell disagree")
                a.left.append((vx, vy))
                a.right.append((vx, vy))
                close(a, vy)
                active.remove(a)
            else:  # merge: two intervals become one
                xl, xr = x_at(a.left_edge, vy), x_at(b.right_edge, vy)
                a.left.append((xl, vy))
                a.right.append((vx, vy))
                b.left.append((vx, vy))
                b.right.append((xr, vy))
                close(a, vy)
                close(b, vy)
                pos = active.index(a)
                mc = open_cell(a.left_edge, b.right_edge, [(xl, vy)], [(xr, vy)], vy)
                active[pos : pos + 2] = [mc]
                adjacency += [(a.id, mc.id), (b.id, mc.id)]
        elif not p_up:  # the wall goes up through v with the interior on its left: right wall
            c = by_edge.pop((p, v), None)
            if c is None:
                raise fail(v, "a right wall lost its cell")
            c.right_edge = (v, q)
            by_edge[(v, q)] = c
            c.right.append((vx, vy))
        else:  # the wall goes down through v: left wall
            c = by_edge.pop((q, v), None)
            if c is None:
                raise fail(v, "a left wall lost its cell")
            c.left_edge = (v, p)
            by_edge[(v, p)] = c
            c.left.append((vx, vy))
    if active:
        raise InfeasiblePlan("decomposition failed: cells left open after the sweep")
    return _contract_flat(cells, adjacency, eps)


def _contract_flat(
    cells: dict[int, SweepCell], adjacency: list[tuple[int, int]], eps: float
) -> tuple[list[SweepCell], list[tuple[int, int]]]:
    """Remove cells of zero height (several events at one height) and join their neighbours
    below to their neighbours above."""
    edges = set(adjacency)
    for cid in sorted(cells):
        c = cells[cid]
        if c.ytop - c.ybot > eps:
            continue
        below = [a for a, b in edges if b == cid]
        above = [b for a, b in edges if a == cid]
        edges = {(a, b) for a, b in edges if cid not in (a, b)}
        edges |= {(a, b) for a in below for b in above}
        del cells[cid]
    ids = sorted(cells)
    new = {cid: i for i, cid in enumerate(ids)}
    return [cells[c] for c in ids], sorted({(new[a], new[b]) for a, b in edges})


def _dfs_order(cells: list[SweepCell], edges: list[tuple[int, int]]) -> list[int]:
    """Depth-first preorder over the cell graph, from the lowest-leftmost cell of each
    component; at each cell it prefers to keep going the same way (up or down), so stacks of
    cells come out consecutively and can be merged."""
    n = len(cells)
    up: list[list[int]] = [[] for _ in range(n)]
    down: list[list[int]] = [[] for _ in range(n)]
    for a, b in edges:
        up[a].append(b)
        down[b].append(a)
    key = [(c.ybot, float(c.left[0, 0])) for c in cells]
    seen = [False] * n
    order: list[int] = []
    for root in sorted(range(n), key=lambda i: key[i]):
        if seen[root]:
            continue
        stack = [(root, 1)]
        while stack:
            u, direction = stack.pop()
            if seen[u]:
                continue
            seen[u] = True
            order.append(u)
            same = up[u] if direction > 0 else down[u]
            other = down[u] if direction > 0 else up[u]
            xs = lambda js: sorted((j for j in js if not seen[j]), key=lambda j: -key[j][1])  # noqa: E731
            # Pushed last = visited first: the same direction, leftmost first.
            stack += [(j, -direction) for j in xs(other)]
            stack += [(j, direction) for j in xs(same)]
    return order


def _stack(cells: list[SweepCell]) -> SweepCell:
    """One cell from cells stacked bottom to top."""
    cells = sorted(cells, key=lambda c: c.ybot)
    left = np.vstack([c.left for c in cells])
    right = np.vstack([c.right for c in cells])
    return SweepCell(_dedupe(left), _dedupe(right), cells[0].ybot, cells[-1].ytop)


def _dedupe(a: np.ndarray) -> np.ndarray:
    keep = np.ones(len(a), bool)
    keep[1:] = np.any(np.diff(a, axis=0) != 0, axis=1)
    return a[keep]


def merge_cells(
    cells: list[SweepCell], edges: list[tuple[int, int]], eps: float
) -> tuple[list[SweepCell], list[tuple[int, int]]]:
    """Order cells depth-first and merge consecutive neighbours whose union every horizontal
    line still meets in one interval (one stacked on the other, sharing a cut)."""
    order = _dfs_order(cells, edges)
    adj = set(edges)
    groups: list[list[int]] = []
    for c in order:
        if groups:
            g = groups[-1]
            top = max(g, key=lambda i: cells[i].ytop)
            bottom = min(g, key=lambda i: cells[i].ybot)
            if (top, c) in adj or (c, bottom) in adj:
                groups[-1].append(c)
                continue
        groups.append([c])
    owner = {c: gi for gi, g in enumerate(groups) for c in g}
    merged = [_stack([cells[i] for i in g]) for g in groups]
    medges = sorted({(owner[a], owner[b]) for a, b in edges if owner[a] != owner[b]})
    return merged, medges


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


def decompose(space: MultiPolygon | Polygon) -> Decomposition:
    """Boustrophedon decomposition of ``space`` (in the sweep frame: legs horizontal)."""
    eps = REL_EPS * extent(space)
    rings: list[np.ndarray] = []
    for poly in getattr(space, "geoms", [space]):
        if poly.is_empty:
            continue
        poly = orient(poly, 1.0)
        for ring in [poly.exterior, *poly.interiors]:
            r, _ = drop_degenerate(as_ring(ring.coords), eps)
            if len(r) >= 3:
                rings.append(r)
    if not rings:
        return Decomposition((), (), (), ())
    raw, raw_edges = sweep_cells(rings, eps)
    cells, edges = merge_cells(raw, raw_edges, eps)
    return Decomposition(tuple(raw), tuple(raw_edges), tuple(cells), tuple(edges))
