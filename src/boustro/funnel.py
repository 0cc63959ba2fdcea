"""Shortest paths through a triangulated polygon: the funnel algorithm (Lee and Preparata).

A polygon (metres, holes allowed) is cut into triangles by GEOS's constrained Delaunay
triangulation, every triangle's vertices being the polygon's own. A path from ``a`` to ``b``
crosses a sequence of triangles, its *sleeve*; the shortest path inside the sleeve is pulled
taut through the edges the sleeve crosses (its portals) in one pass, bending only at portal
ends, which are the polygon's vertices. In a polygon without holes the triangles' adjacency is
a tree, so the sleeve from ``a``'s triangle to ``b``'s is unique and the path found is the
shortest path in the polygon, in time linear in the sleeve: no visibility test at all, however
many wiggles a digitised wall has. In a polygon with holes a sleeve is a choice of which side
of each hole to pass: :meth:`Mesh.sleeve_along` takes the one a given path runs through, and
the path found is the shortest that passes the holes as that one does.
"""

from __future__ import annotations

import itertools

import numpy as np
import shapely
from shapely.geometry import Polygon

from .geometry import turn

#: Steps a walk along a path may take through the triangles before it is given up (a
#: rounding that keeps it circling a vertex): this many per triangle of the mesh.
WALK_STEPS = 4


class Mesh:
    """The constrained Delaunay triangulation of one polygon (metres) and its adjacency:
    ``points`` ``(p, 2)``, ``triangles`` ``(m, 3)`` vertex indices counter-clockwise, and
    ``neighbours`` ``(m, 3)``: the triangle across edge ``k`` (from vertex ``k`` to vertex
    ``k + 1``), -1 where that edge is the polygon's own."""

    def __init__(self, polygon: Polygon) -> None:
        parts = shapely.get_parts(shapely.constrained_delaunay_triangles(polygon))
        corners = shapely.get_coordinates(parts).reshape(-1, 4, 2)[:, :3]
        # Vertices matched exactly (each is one of the polygon's): as complex numbers, one
        # sort of scalars rather than of rows.
        flat = np.ascontiguousarray(corners.reshape(-1, 2)).view(np.complex128).ravel()
        unique, index = np.unique(flat, return_inverse=True)
        self.points = np.column_stack([unique.real, unique.imag])
        tri = index.reshape(-1, 3)
        p = self.points[tri]
        cw = _cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]) < 0
        tri[cw] = tri[cw][:, ::-1]
        self.triangles = tri
        self.neighbours = _neighbours(tri)
        self._tree = shapely.STRtree(parts)
        self._parent: list[int] | None = None
        self._depth: list[int] | None = None
        self._lists = None
        # "On a triangle's edge" within a rounding of the coordinates' size (a cross product).
        self._eps = 1e-12 * max(1.0, float(np.abs(self.points).max())) ** 2

    def locate(self, p: np.ndarray, slack: float = 0.0) -> int:
        """A triangle holding ``p`` (within ``slack`` metres), or -1."""
        pt = shapely.points(p)
        hits = self._tree.query(pt, predicate="intersects")
        if not len(hits) and slack > 0:
            hits = self._tree.query(pt, predicate="dwithin", distance=slack)
        return int(hits[0]) if len(hits) else -1

    def path(self, a: np.ndarray, b: np.ndarray, rough: np.ndarray | None = None,
             slack: float = 0.0) -> np.ndarray | None:
        """The shortest path from ``a`` to ``b`` through the triangles that join them
        (``(k, 2)``): the one sleeve of a polygon without holes (:meth:`sleeve`), else the
        sleeve ``rough`` (a path between them inside the polygon) runs through
        (:meth:`sleeve_along`), which passes every hole as ``rough`` does. ``None`` where an
        end lies in no triangle (within ``slack`` metres) or the walk along ``rough`` fails."""
        if rough is None:
            ta, tb = self.locate(a, slack), self.locate(b, slack)
            sleeve = self.sleeve(ta, tb) if ta >= 0 and tb >= 0 else []
        else:
            sleeve = self.sleeve_along(rough, slack)
        return self.shortest(a, b, sleeve) if sleeve else None

    def sleeve(self, ta: int, tb: int) -> list[int]:
        """The triangles from ``ta`` to ``tb`` through the adjacency tree (the mesh of a polygon
        without holes: each pair of triangles has one such sequence)."""
        if self._parent is None:
            parent, depth = _rooted(self.neighbours)
            self._parent, self._depth = parent.tolist(), depth.tolist()
        parent, depth = self._parent, self._depth
        up, down = [ta], [tb]
        while up[-1] != down[-1]:
            if depth[up[-1]] >= depth[down[-1]]:
                up.append(parent[up[-1]])
            else:
                down.append(parent[down[-1]])
            if up[-1] < 0 or down[-1] < 0:
                return []
        return up + down[-2::-1]

    def sleeve_along(self, path: np.ndarray, slack: float = 0.0) -> list[int]:
        """The triangles ``path`` (``(k, 2)``, inside the polygon) runs through, in order, each
        once (a stretch that comes back to a triangle is cut out), or ``[]`` where the walk
        fails (an end in no triangle, a wall in the way, a walk that does not end)."""
        t = self.locate(path[0], slack)
        if t < 0:
            return []
        seq, seen = [t], {t: 0}
        budget = [WALK_STEPS * len(self.triangles)]
        line = [tuple(map(float, p)) for p in path]
        for p, q in itertools.pairwise(line):
            # A segment through a vertex of the mesh passes it on one side or the other: where
            # that side is a wall (the vertex is a corner the path touches), the other.
            walked = self._walk(t, p, q, 1.0, slack, budget) or self._walk(t, p, q, -1.0,
                                                                           slack, budget)
            if not walked:
                return []
            for t in walked[1:]:
                if t in seen:  # a loop: what it went round is not needed
                    del seq[seen[t] + 1:]
                    seen = {s: i for i, s in enumerate(seq)}
                else:
                    seen[t] = len(seq)
                    seq.append(t)
        return seq

    def _walk(self, t: int, p, q, lean: float, slack: float, budget: list[int]) -> list[int]:
        """The triangles from ``t`` (holding ``p``) along the segment to ``q``, ending in the
        one that holds it, or ``[]`` where a wall is in the way (beyond ``slack``) or the
        ``budget`` of steps runs out. A vertex on the segment counts as on its left for
        ``lean`` 1, on its right for -1."""
        nbr, tris, pts = self._as_lists()
        out, came = [t], -1
        while True:
            if self._holds(t, q):
                return out
            side = [turn(p, q, pts[i]) or lean for i in tris[t]]  # > 0: left of p -> q
            k = _exit(side, came)
            nxt = nbr[t][k] if k >= 0 else -1
            budget[0] -= 1
            if budget[0] < 0:
                return []
            if nxt < 0:  # a wall: only where ``q`` is past it by no more than the slack
                return out if self._near(t, q, slack) else []
            came = nbr[nxt].index(t)
            t = nxt
            out.append(t)

    def _as_lists(self):
        if self._lists is None:
            self._lists = (self.neighbours.tolist(), self.triangles.tolist(),
                           [tuple(p) for p in self.points.tolist()])
        return self._lists

    def _holds(self, t: int, q) -> bool:
        """Whether triangle ``t`` holds the point ``q`` (on its edges too, within a rounding
        of the coordinates' size)."""
        _, tris, pts = self._as_lists()
        v = [pts[i] for i in tris[t]]
        return all(turn(v[k], v[(k + 1) % 3], q) >= -self._eps for k in range(3))

    def shortest(self, a: np.ndarray, b: np.ndarray, sleeve: list[int]) -> np.ndarray:
        """The shortest path from ``a`` to ``b`` inside the triangles of ``sleeve`` (``a`` in
        its first, ``b`` in its last), ``(k, 2)``."""
        nbr, tris, pts = self._as_lists()
        start, end = (float(a[0]), float(a[1])), (float(b[0]), float(b[1]))
        # An end on the edge between the sleeve's first two triangles (or last two) is in
        # both: the funnel starts in the second, as its apex must lie behind every portal.
        while len(sleeve) > 1 and self._holds(sleeve[1], start):
            sleeve = sleeve[1:]
        while len(sleeve) > 1 and self._holds(sleeve[-2], end):
            sleeve = sleeve[:-1]
        left, right = [start], [start]
        for s, t in itertools.pairwise(sleeve):
            k = nbr[s].index(t)
            tri = tris[s]
            # Leaving a counter-clockwise triangle through edge k, vertex k is on the right.
            right.append(pts[tri[k]])
            left.append(pts[tri[(k + 1) % 3]])
        left.append(end)
        right.append(end)
        return pulled(left, right)

    def _near(self, t: int, q, slack: float) -> bool:
        return slack > 0 and shapely.dwithin(Polygon(self.points[self.triangles[t]]),
                                             shapely.points(q), slack)


def _exit(side: list[float], came: int) -> int:
    """The edge of a triangle through which a line leaves it (not ``came``, the edge it
    entered by), from ``side``: each vertex's side of the line (> 0 left, none on it). The
    edge's start is on the line's right, its end on the left; -1 where no edge is."""
    for k in range(3):
        if k != came and side[k] < 0 < side[(k + 1) % 3]:
            return k
    return -1


def pulled(left: list[tuple[float, float]],
           right: list[tuple[float, float]]) -> np.ndarray:
    """The shortest path through a sleeve's portals, ``(k, 2)``: ``left[i]``, ``right[i]``
    are the ends of the i-th portal as the path crosses it (the first and the last portals are
    the path's two ends, both sides alike). The funnel from the apex to the last portal's
    two ends narrows portal by portal; where one side would cross the other, the path bends
    round that side's end, which becomes the apex. (Plain floats: a portal costs a few
    multiplications, not a dozen array calls.)"""
    path = [left[0]]
    apex = lp = rp = left[0]
    ai = li = ri = 0
    i, n = 1, len(left)
    while i < n:
        pl, pr = left[i], right[i]
        if turn(apex, rp, pr) >= 0:  # the right side moves in (or stays)
            if apex == rp or turn(apex, lp, pr) < 0:
                rp, ri = pr, i
            else:  # past the left side: the path bends round its end
                if path[-1] != lp:  # (a vertex that ends several portals bends it once)
                    path.append(lp)
                apex = rp = lp
                ai = ri = li
                i = ai + 1
                continue
        if turn(apex, lp, pl) <= 0:  # the left side moves in (or stays)
            if apex == lp or turn(apex, rp, pl) > 0:
                lp, li = pl, i
            else:
                if path[-1] != rp:
                    path.append(rp)
                apex = lp = rp
                ai = li = ri
                i = ai + 1
                continue
        i += 1
    if len(path) == 1 or path[-1] != left[-1]:
        path.append(left[-1])
    return np.array(path, float)


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _neighbours(tri: np.ndarray) -> np.ndarray:
    """For each triangle and edge k (vertex k to k + 1), the triangle sharing that edge, or
    -1: edges matched by their sorted vertex pair."""
    m = len(tri)
    a, b = tri, np.roll(tri, -1, axis=1)
    key = np.minimum(a, b).astype(np.int64) * (int(tri.max()) + 1) + np.maximum(a, b)
    flat = key.ravel()
    order = np.argsort(flat, kind="stable")
    same = flat[order[1:]] == flat[order[:-1]]
    out = np.full(3 * m, -1, np.int64)
    i, j = order[:-1][same], order[1:][same]
    out[i], out[j] = j // 3, i // 3
    return out.reshape(m, 3)


def _rooted(neighbours: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each triangle's parent (-1 at a root) and depth in a breadth-first tree of the
    adjacency from triangle 0 (a root per piece the adjacency does not join)."""
    m = len(neighbours)
    parent = np.full(m, -1, np.int64)
    depth = np.full(m, -1, np.int64)
    nbr = neighbours.tolist()
    for root in range(m):
        if depth[root] >= 0:
            continue
        depth[root] = 0
        queue = [root]
        for t in queue:
            for u in nbr[t]:
                if u >= 0 and depth[u] < 0:
                    depth[u] = depth[t] + 1
                    parent[u] = t
                    queue.append(u)
    return parent, depth


__all__ = ["WALK_STEPS", "Mesh", "pulled"]
