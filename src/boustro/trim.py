"""Safe inner simplification of digitised rings before an offset: teeth narrower than the
offset can see are cut off.

A digitised boundary carries teeth: vertices a metre or two out of line, a few metres apart.
An inward offset by ``d`` cannot enter a tooth whose base is much narrower than ``2 d``, yet the
straight skeleton still spends one event or more on each. Cutting a convex vertex ``v`` (its
interior angle below 180 degrees) along the chord between its neighbours ``p`` and ``n``
removes the triangle ``p v n`` from the area, so the result is a subset and every offset of it
keeps at least the distance the same offset of the original keeps: the cut is safe whatever
else is wrong.

What it costs is bounded too. A disc of radius ``d`` inside the area reaches past the chord
only between ``p`` and ``n`` (its sides are boundary), so by at most
``d - sqrt(d**2 - (|pn| / 2)**2)``. Cuts repeat (a cut vertex's neighbours may become teeth),
but every chord joins two input vertices with the input chain beyond it, so the bound holds
for the result as a whole: with ``|pn| <= width(d, depth)`` the offset of the trimmed area lies
within ``depth`` of the offset of the original.

Input and output convention as :mod:`boustro.skeleton`: rings as ``(k, 2)`` arrays without the
closing point, interior on the left (outer rings counter-clockwise, holes clockwise), metres.
"""

from __future__ import annotations

import math

import numpy as np
import shapely


def width(d: float, depth: float) -> float:
    """The widest tooth base (metres) whose cut moves an offset by ``d`` in by at most
    ``depth``: the chord of a circle of radius ``d`` at ``depth`` from its edge."""
    depth = min(depth, d)
    return 2.0 * math.sqrt(max(2.0 * d * depth - depth * depth, 0.0))


def trim_teeth(rings: list[np.ndarray], span: float) -> list[np.ndarray]:
    """The rings with convex vertices whose neighbours are at most ``span`` apart cut off, as
    long as the cut triangle holds no other vertex (so the rings stay simple and apart) and a
    ring keeps three vertices; repeated until none is left. Rings with no such vertex come
    back unchanged (the same arrays).

    Each round cuts, at once, the teeth narrower than both neighbours (so no two are
    adjacent, and each cut leaves the others' triangles and convexity as they were)."""
    if span <= 0 or not rings:
        return rings
    sizes = np.array([len(r) for r in rings])
    pts = np.vstack(rings)
    ring_of = np.repeat(np.arange(len(rings)), sizes)
    first = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    idx = np.arange(len(pts))
    nxt, prv = idx + 1, idx - 1
    nxt[first + sizes - 1] = first
    prv[first] = first + sizes - 1
    alive = np.ones(len(pts), bool)
    while True:
        cut = _round(pts, prv, nxt, alive, ring_of, sizes, span)
        if not len(cut):
            break
        p, n = prv[cut], nxt[cut]
        nxt[p], prv[n] = n, p
        alive[cut] = False
        np.subtract.at(sizes, ring_of[cut], 1)
    if alive.all():
        return rings
    out = []
    for k, r in enumerate(rings):
        start = first[k]
        if alive[start : start + len(r)].all():
            out.append(r)
            continue
        j = start + int(np.argmax(alive[start : start + len(r)]))
        ring = [j]
        while nxt[ring[-1]] != j:
            ring.append(int(nxt[ring[-1]]))
        out.append(pts[ring])
    return out


def _round(pts: np.ndarray, prv: np.ndarray, nxt: np.ndarray, alive: np.ndarray,
           ring_of: np.ndarray, sizes: np.ndarray, span: float) -> np.ndarray:
    """The vertices one round cuts: convex, base at most ``span``, narrower than both
    neighbours that are candidates too, the triangle empty, the ring left with three."""
    live = np.flatnonzero(alive)
    p, n = pts[prv[live]], pts[nxt[live]]
    v = pts[live]
    widths = np.full(len(pts), np.inf)
    widths[live] = np.hypot(*(n - p).T)
    cross = (v[:, 0] - p[:, 0]) * (n[:, 1] - v[:, 1]) - (v[:, 1] - p[:, 1]) * (n[:, 0] - v[:, 0])
    ok = (cross > 0) & (widths[live] <= span) & (sizes[ring_of[live]] > 3)
    widths[live[~ok]] = np.inf
    cand = live[ok]
    w = widths[cand]
    cand = cand[(w < widths[prv[cand]]) & (w <= widths[nxt[cand]])]
    if not len(cand):
        return cand
    # Keep three vertices in every ring (each round removes at most half of a ring).
    room = sizes - np.bincount(ring_of[cand], minlength=len(sizes))
    cand = cand[room[ring_of[cand]] >= 3]
    tri = shapely.polygons(np.stack([pts[prv[cand]], pts[cand], pts[nxt[cand]]], axis=1))
    hits_t, hits_p = shapely.STRtree(shapely.points(pts[live])).query(tri, predicate="intersects")
    other = live[hits_p]
    own = (other == cand[hits_t]) | (other == prv[cand[hits_t]]) | (other == nxt[cand[hits_t]])
    blocked = np.zeros(len(cand), bool)
    blocked[hits_t[~own]] = True
    return cand[~blocked]


__all__ = ["trim_teeth", "width"]
