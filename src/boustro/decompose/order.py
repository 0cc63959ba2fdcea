"""Cells from the row graph: chains of intervals joined through strips (:func:`_chains`),
their adjacency, the depth-first order and the merging of stacked cells
(:func:`decompose`), in the sweep frame."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from .cells import MIN_LEG, SLIVER, Decomposition, Strip, SweepCell
from .intervals import _overlap, row_intervals
from .rows import RowGraph, rows_of


def decompose(space: MultiPolygon | Polygon, ys: np.ndarray, spacing: float,
              extra: dict[int, list[np.ndarray]] | None = None,
              graph: RowGraph | None = None) -> Decomposition:
    """Decompose ``space`` (sweep frame) on the rows at heights ``ys`` (sorted).

    ``extra`` adds legs: ``{strip index: [(y, x_left, x_right), ...]}``, each a row inside that
    strip (from an earlier decomposition's ``strips``, same ``ys``), flown in the cell the strip
    joins, or at the end of a cell it touches, or alone. ``graph``: :func:`rows_of` of the same
    space and rows, computed once for several rounds.
    """
    g = graph if graph is not None else rows_of(space, ys, spacing)
    rows_in = {k: list(v) for k, v in g.moved.items()}
    for k, v in (extra or {}).items():
        rows_in.setdefault(k, []).extend(v)
    strips = list(g.strips)
    chains = _chains(strips, g.row_of, g.intervals, g.ys, spacing, rows_in, set(g.gone))
    cells = _merge([c for c, _, _ in chains], _adjacency(chains, strips))
    raw = tuple(c for c, _, _ in chains)
    return Decomposition(raw, tuple(cells), tuple(strips), g.bridges)




def _chains(strips: list[Strip], row_of: np.ndarray, ivs: np.ndarray, ys: np.ndarray,
            spacing: float, extra: dict[int, list[np.ndarray]], gone: set[int]):
    """Chains of intervals joined by simple strips: ``(rows, links, (bottom id, top id))``
    each, ``rows`` as ``(y, xl, xr)`` lists; extra rows inserted where their strip says."""
    n = len(ivs)
    up: list[list[int]] = [[] for _ in range(n)]
    down: list[list[int]] = [[] for _ in range(n)]
    for s, st in enumerate(strips):
        for i in st.below:
            up[i].append(s)
        for j in st.above:
            down[j].append(s)

    def simple(s: int) -> bool:
        st = strips[s]
        return (len(st.below) == 1 and len(st.above) == 1 and up[st.below[0]] == [s]
                and down[st.above[0]] == [s] and st.below[0] not in gone
                and st.above[0] not in gone)

    nxt = {strips[up[i][0]].below[0]: up[i][0] for i in range(n) if len(up[i]) == 1
           and simple(up[i][0])}
    starts = [i for i in range(n) if i not in gone
              and not (len(down[i]) == 1 and simple(down[i][0]))]
    chains = []
    owner: dict[int, int] = {}  # interval id -> chain
    for i in sorted(starts, key=lambda i: (row_of[i], ivs[i, 0])):
        rows, links, j = [(ys[row_of[i]], *ivs[i])], [], i
        owner[j] = len(chains)
        while j in nxt:
            s = nxt[j]
            for r in sorted(extra.get(s, []), key=lambda r: r[0]):
                rows.append(tuple(r))
                links.append(strips[s].polygon)
            j = strips[s].above[0]
            rows.append((ys[row_of[j]], *ivs[j]))
            links.append(strips[s].polygon)
            owner[j] = len(chains)
        chains.append([rows, links, (i, j)])
    for s, st in enumerate(strips):
        rows_s = sorted(extra.get(s, []), key=lambda r: r[0])
        if not st.below and not st.above and not rows_s and st.lone:
            near = [(ys[j], ivs[row_of == j]) for j in (st.k - 1, st.k) if 0 <= j < len(ys)]
            rows_s = _lone_row(st.polygon, spacing, near)
        if simple(s) or not rows_s:
            continue
        tops = [chains[owner[i]] for i in st.below if i in owner and chains[owner[i]][2][1] == i]
        bottoms = [chains[owner[j]] for j in st.above
                   if j in owner and chains[owner[j]][2][0] == j]
        if tops:  # flown on from the top of a chain that ends in this strip
            for r in rows_s:
                tops[0][0].append(tuple(r))
                tops[0][1].append(st.polygon)
            continue
        if bottoms:  # or before the bottom of one that starts in it
            for r in reversed(rows_s):
                bottoms[0][0].insert(0, tuple(r))
                bottoms[0][1].insert(0, st.polygon)
            continue
        links = [st.polygon] * (len(rows_s) - 1)
        chains.append([[tuple(r) for r in rows_s], links, (-1 - s, -1 - s)])
    return [(SweepCell(np.asarray(r, float).reshape(-1, 3), tuple(lk)), b, t)
            for (r, lk, (b, t)) in chains]


def _lone_row(piece: Polygon, spacing: float, near) -> list[np.ndarray]:
    """A mid-height leg for a piece of free space no row meets: none for a sliver, nor for a
    piece within half a spacing of a row whose legs span most of its width (the tip of a
    digitised edge's wiggle, which their swaths cover). ``near``: ``(y, intervals)`` of the
    rows either side."""
    x0, y0, x1, y1 = piece.bounds
    if y1 - y0 <= SLIVER * spacing:
        return []
    for y, iv in near:
        reach = max(abs(y1 - y), abs(y - y0)) <= spacing / 2
        if reach and len(iv) and _overlap(iv, np.array([[x0, x1]])) >= 0.5 * (x1 - x0):
            return []
    y = 0.5 * (y0 + y1)
    iv = row_intervals(piece, np.array([y]), MIN_LEG * spacing)[0]
    if not len(iv):
        return []
    xl, xr = iv[int(np.argmax(iv[:, 1] - iv[:, 0]))]
    return [np.array([y, xl, xr])]


def _adjacency(chains, strips: list[Strip]) -> dict[tuple[int, int], Polygon]:
    """``(lower chain, upper chain) -> strip``: the top interval of one and the bottom interval
    of the other touch that strip."""
    by_top: dict[int, int] = {}
    by_bottom: dict[int, int] = {}
    for ci, (_, b, t) in enumerate(chains):
        by_top[t] = ci
        by_bottom[b] = ci
    adj: dict[tuple[int, int], Polygon] = {}
    for st in strips:
        lows = [by_top[i] for i in st.below if i in by_top]
        highs = [by_bottom[j] for j in st.above if j in by_bottom]
        for a in lows:
            for b in highs:
                if a != b:
                    adj.setdefault((a, b), st.polygon)
    return adj


def _dfs_order(cells: list[SweepCell], edges) -> list[int]:
    """Depth-first preorder over the cell graph, from the lowest-leftmost cell of each
    component; at each cell it prefers to keep going the same way (up or down), so stacks of
    cells come out consecutively and can be merged."""
    n = len(cells)
    up: list[list[int]] = [[] for _ in range(n)]
    down: list[list[int]] = [[] for _ in range(n)]
    for a, b in edges:
        up[a].append(b)
        down[b].append(a)
    key = [(c.ybot, float(c.rows[0, 1])) for c in cells]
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

            def fresh(js: list[int]) -> list[int]:
                return sorted((j for j in js if not seen[j]), key=lambda j: -key[j][1])

            # Pushed last = visited first: the same direction, leftmost first.
            stack += [(j, -direction) for j in fresh(other)]
            stack += [(j, direction) for j in fresh(same)]
    return order


def _stacked(group: list[tuple[SweepCell, Polygon | None]]):
    """Rows and links of cells stacked bottom to top; each but the first comes with the strip
    that joins it to the one below."""
    rows = np.vstack([c.rows for c, _ in group])
    links: list[Polygon] = []
    for k, (c, joint) in enumerate(group):
        if k:
            links.append(joint)  # type: ignore[arg-type]
        links.extend(c.links)
    return rows, tuple(links)


def _merge(cells: list[SweepCell], adj: dict[tuple[int, int], Polygon]) -> list[SweepCell]:
    """Order cells depth-first and merge each into the group before it when it is stacked
    right on top of the group's top cell or right below its bottom cell."""
    order = _dfs_order(cells, adj.keys())
    groups: list[list[int]] = []
    for c in order:
        if groups:
            g = groups[-1]
            if (g[-1], c) in adj or (c, g[0]) in adj:
                if (g[-1], c) in adj:
                    g.append(c)
                else:
                    g.insert(0, c)
                continue
        groups.append([c])
    merged = []
    for g in groups:
        parts = [(cells[g[0]], None)] + [(cells[b], adj[(a, b)]) for a, b in pairwise(g)]
        merged.append(SweepCell(*_stacked(parts)))
    return merged


__all__ = ["decompose"]
