"""Shortest paths inside a polygonal domain (metres), for connections, transitions and transits.

Shortest paths in a polygonal domain bend only at reflex vertices, so the search runs A* over
the visibility graph of the domain's reflex vertices (visibility decided by shapely's
``covers`` against the domain grown by a sub-millimetre slack), with rows of the graph computed
only for the vertices the search expands; the search is confined to an ellipse around the two
end points (exact, see :meth:`Router.path`), and in a crowded field first to the vertices
nearest the straight line (a path found there may be a hair longer than the shortest).
"""

from __future__ import annotations

import heapq
import math

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.geometry.polygon import orient

from .geometry import as_ring, polygons_of, polyline_length, turn_cross

#: Grow the routing domain by this much (metres) so paths along its walls count as inside.
SLACK = 1e-5
#: Above this many candidate vertices a search first tries the ones nearest the straight line.
CROWD = 200
#: Up to this many reflex vertices, sight between them is cached in a matrix (25 MB at most).
DENSE = 5000
#: A domain with more reflex vertices than ``CROWD`` (a digitised wall's wiggles) is searched
#: first over the reflex vertices of a smoothed copy, when that has under 3/4 as many:
#: simplified within half of this (metres), eroded by it, simplified within a quarter of it.
#: The copy lies inside the domain, so sight between its vertices is decided against the copy
#: (far fewer walls) and sight from the path's ends against the domain, and a path found that
#: way lies in the domain; then it is tightened over the domain's own reflex vertices within
#: twice the erosion of it.
SMOOTH = 1.0
#: Nodes tested at a time when asking whether a path's end sees any node.
SEE_ROUND = 64
#: The erosions tried for that copy, least first (metres).
SMOOTHS = (1.0, 2.0, 4.0, 8.0)


class Router:
    """Shortest paths inside one polygonal domain (a MultiPolygon in metres)."""

    def __init__(self, space: MultiPolygon, _grown=None, _nodes=None, _sight=None) -> None:
        self.space = space
        if _grown is None:
            _grown = space.buffer(SLACK, join_style="mitre")
            shapely.prepare(_grown)
        self.grown = _grown
        # Where sight between two nodes is decided: the domain, or for the smoothed copy's
        # router that copy (it lies inside the domain, so what it sees the domain sees, and
        # it has a fraction of the walls); sight from the path's two ends is the domain's.
        self._sight_space = _grown if _sight is None else _sight
        self.nodes = _reflex(space) if _nodes is None else _nodes
        self._coarse: Router | None = None
        self._smooth = SMOOTH
        self._node_tree = None
        if _nodes is None and len(self.nodes) > CROWD:
            found = _smoothed(space, self.grown, len(self.nodes))
            if found is not None:
                self._smooth, self._coarse = found
        self._seen = _Sight(self.nodes)
        # Paths asked for before: the planner routes the same leg ends again in each round
        # (gap legs, shallower bridges), and a path depends only on its two ends.
        self._paths: dict[bytes, np.ndarray | None] = {}
        x0, y0, x1, y1 = space.bounds if not space.is_empty else (0, 0, 1, 1)
        self._reach = 0.02 * max(x1 - x0, y1 - y0)
        self._parts = list(space.geoms)
        self._tree = shapely.STRtree(self._parts)

    def component(self, p: np.ndarray) -> int:
        """Index of the piece of the domain containing ``p`` (nearest piece if on none)."""
        pt = Point(p)
        hits = self._tree.query(pt, predicate="intersects")
        if len(hits):
            return int(hits[0])
        return int(self._tree.nearest(pt))

    def visible(self, p: np.ndarray, targets: np.ndarray, domain=None) -> np.ndarray:
        """Whether each segment from ``p`` to a target lies in the domain (``domain``: the
        domain clipped to a box holding every segment tested, for speed)."""
        return segments_inside(self.grown if domain is None else domain, p, targets)

    def path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        """Shortest path from ``a`` to ``b`` inside the domain as an ``(k, 2)`` array, or
        ``None`` when they lie in pieces that do not touch.

        The search is confined to the reflex vertices inside an ellipse with foci ``a`` and
        ``b``; every vertex of a path no longer than the ellipse's major axis lies inside it,
        so a path found within that length is the shortest. Otherwise the ellipse grows.
        """
        a = np.asarray(a, float)
        b = np.asarray(b, float)
        key = a.tobytes() + b.tobytes()
        if key not in self._paths:
            self._paths[key] = self._path(a, b)
        found = self._paths[key]
        return None if found is None else found.copy()

    def paths_from(self, a: np.ndarray) -> PathTree | None:
        """Shortest paths from ``a`` to many points (:class:`PathTree`), each as short as
        :meth:`path` finds, or ``None`` where there are too many reflex vertices (over
        :data:`CROWD`) for a search over all of them to pay."""
        if len(self.nodes) > CROWD:
            return None
        return PathTree(self, np.asarray(a, float))

    def _path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        if self.visible(a, b[None, :])[0]:
            return np.array([a, b])
        if not self._parts:
            return None
        piece = self.component(a)
        if piece != self.component(b):
            return None
        found = along_wall(self._parts[piece], a, b, self.grown)
        if found is not None:
            return found
        if self._coarse is not None:
            found = self._coarse._searched(a, b)
            if found is not None:
                return self._tightened(a, b, found)
        return self._searched(a, b)

    def _searched(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        """The search of :meth:`path` over this router's nodes, for two ends in one piece
        that do not see each other."""
        if not len(self.nodes):
            return None
        if not _sees_a_node(self, a) or not _sees_a_node(self, b):
            return None  # (an end that sees no vertex has no path but the straight one)
        da = np.hypot(*(self.nodes - a).T)
        db = np.hypot(*(self.nodes - b).T)
        span = float(np.hypot(*(a - b)))
        limit = 1.5 * span + self._reach
        # Distance of each node from the segment a-b: in a dense field of zones the shortest
        # path hugs the segment, so a search over the nearest nodes finds it (or one within a
        # hair of it) at a fraction of the cost; a miss falls back to every node.
        ab = b - a
        tpar = np.clip(((self.nodes - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        off = np.hypot(*(self.nodes - (a + tpar[:, None] * ab)).T)
        while True:
            inside = np.flatnonzero(da + db <= limit)
            if len(inside) > CROWD:
                near = inside[np.argsort(off[inside], kind="stable")[:CROWD]]
                found = self._search(a, b, near, da, db)
                if found is not None:
                    return found
            found = self._search(a, b, inside, da, db)
            if found is not None and path_length(found) <= limit:
                return found
            if len(inside) == len(self.nodes):
                return found
            limit *= 2.0

    def _tightened(self, a: np.ndarray, b: np.ndarray, rough: np.ndarray) -> np.ndarray:
        """``rough`` (a path over the smoothed copy's vertices) or, if shorter, the shortest
        path over the domain's own reflex vertices within twice the copy's erosion of it."""
        if self._node_tree is None:  # (made once: a digitised wall has thousands of nodes)
            self._node_tree = shapely.STRtree(shapely.points(self.nodes))
        near = np.sort(self._node_tree.query(shapely.linestrings(rough), predicate="dwithin",
                                             distance=2 * self._smooth))
        if not len(near):
            return rough
        da = np.hypot(*(self.nodes - a).T)
        db = np.hypot(*(self.nodes - b).T)
        found = self._search(a, b, near, da, db)
        return found if found is not None and path_length(found) < path_length(rough) else rough

    def _search(self, a, b, idx: np.ndarray, da: np.ndarray, db: np.ndarray):
        pts = np.vstack([self.nodes[idx], a, b])
        (x0, y0), (x1, y1) = pts.min(axis=0) - 1.0, pts.max(axis=0) + 1.0
        # Segments between points of the box lie in the box: the clipped domain decides their
        # visibility exactly, and faster than the whole domain.
        local = shapely.clip_by_rect(self.grown, x0, y0, x1, y1)
        shapely.prepare(local)
        sight = local
        if self._sight_space is not self.grown:
            sight = shapely.clip_by_rect(self._sight_space, x0, y0, x1, y1)
            shapely.prepare(sight)
        return self._astar(a, b, idx, da, db, local, sight)

    def _astar(self, a, b, idx: np.ndarray, da: np.ndarray, db: np.ndarray,
               domain=None, sight=None) -> np.ndarray | None:
        """A* over the nodes ``idx``: sight from ``a`` and to ``b`` decided by ``domain``,
        between nodes by ``sight`` (``domain`` if not given)."""
        if not len(idx):
            return None
        nodes = self.nodes[idx]
        n = len(idx)
        to_b = self.visible(b, nodes, domain)
        from_a = self.visible(a, nodes, domain)
        h = db[idx]
        g = np.full(n, math.inf)
        parent = np.full(n, -1)
        g[from_a] = da[idx][from_a]
        heap = [(g[i] + h[i], i) for i in np.flatnonzero(from_a).tolist()]
        heapq.heapify(heap)
        best, best_last = math.inf, -1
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
            cand = np.flatnonzero(~done)
            if not len(cand):
                continue
            w = g[u] + np.hypot(*(nodes[cand] - nodes[u]).T)
            promising = w + h[cand] < best
            cand, w = cand[promising], w[promising]
            if not len(cand):
                continue
            vis = self._seen.between(int(idx[u]), idx[cand], domain if sight is None else sight)
            cand, w = cand[vis], w[vis]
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


class PathTree:
    """Shortest paths from one point ``a`` of a router's domain to many: Dijkstra over every
    reflex vertex once (each one's distance from ``a`` and the vertex before it), after which
    the path to a point ``b`` is the straight line when ``a`` sees ``b``, else the way to the
    vertex ``b`` sees that makes it shortest, and on to ``b``."""

    def __init__(self, router: Router, a: np.ndarray) -> None:
        self.router, self.a = router, a
        nodes = router.nodes
        self.dist = np.full(len(nodes), math.inf)
        self.parent = np.full(len(nodes), -1)
        if not len(nodes):
            return
        seen = router.visible(a, nodes)
        self.dist[seen] = np.hypot(*(nodes[seen] - a).T)
        heap = [(float(self.dist[i]), i) for i in np.flatnonzero(seen).tolist()]
        heapq.heapify(heap)
        done = np.zeros(len(nodes), bool)
        while heap:
            d, u = heapq.heappop(heap)
            if done[u]:
                continue
            done[u] = True
            cand = np.flatnonzero(~done)
            w = d + np.hypot(*(nodes[cand] - nodes[u]).T)
            better = w < self.dist[cand]
            cand, w = cand[better], w[better]
            if not len(cand):
                continue
            vis = router._seen.between(u, cand, router.grown)
            for j, wj in zip(cand[vis].tolist(), w[vis].tolist(), strict=True):
                self.dist[j] = wj
                self.parent[j] = u
                heapq.heappush(heap, (wj, j))

    def path(self, b: np.ndarray) -> np.ndarray | None:
        """The shortest path from ``a`` to ``b`` as a ``(k, 2)`` array, or ``None`` when none
        lies in the domain."""
        b = np.asarray(b, float)
        r = self.router
        if r.visible(self.a, b[None, :])[0]:
            return np.array([self.a, b])
        reached = np.flatnonzero(np.isfinite(self.dist))
        vis = reached[r.visible(b, r.nodes[reached])] if len(reached) else reached
        if not len(vis):
            return None
        u = int(vis[np.argmin(self.dist[vis] + np.hypot(*(r.nodes[vis] - b).T))])
        chain = []
        while u >= 0:
            chain.append(r.nodes[u])
            u = int(self.parent[u])
        return np.vstack([self.a[None, :], np.array(chain[::-1]), b[None, :]])


def segments_inside(domain, p: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Whether each segment from ``p`` to a row of ``targets`` lies in ``domain`` (prepared,
    grown by :data:`SLACK`)."""
    if not len(targets):
        return np.zeros(0, bool)
    src = np.broadcast_to(p, targets.shape)
    return shapely.covers(domain, shapely.linestrings(np.stack([src, targets], axis=1)))


class _Sight:
    """Which segments between a router's reflex vertices lie in its domain, each pair tested
    once: in a matrix (-1 not yet known) up to ``DENSE`` vertices, looked up for all the
    candidates of an expansion at once, else in a dictionary."""

    def __init__(self, nodes: np.ndarray) -> None:
        self.nodes = nodes
        self._matrix: np.ndarray | None = None
        self._pairs: dict[tuple[int, int], bool] = {}

    def between(self, u: int, cand: np.ndarray, domain) -> np.ndarray:
        """Sight from vertex ``u`` to each of ``cand`` (``domain`` as :func:`segments_inside`
        takes it, holding every segment asked about)."""
        if len(self.nodes) > DENSE:
            return self._sparse(u, cand, domain)
        if self._matrix is None:
            self._matrix = np.full((len(self.nodes), len(self.nodes)), -1, np.int8)
        row = self._matrix[u, cand]
        todo = np.flatnonzero(row < 0)
        if len(todo):
            vis = segments_inside(domain, self.nodes[u], self.nodes[cand[todo]])
            row[todo] = vis
            self._matrix[u, cand[todo]] = vis
            self._matrix[cand[todo], u] = vis
        return row.astype(bool)

    def _sparse(self, u: int, cand: np.ndarray, domain) -> np.ndarray:
        cache = self._pairs
        out = np.empty(len(cand), bool)
        todo = []
        for k, v in enumerate(cand.tolist()):
            hit = cache.get((u, v) if u < v else (v, u))
            if hit is None:
                todo.append(k)
            else:
                out[k] = hit
        if todo:
            idx = np.asarray(todo)
            vis = segments_inside(domain, self.nodes[u], self.nodes[cand[idx]])
            out[idx] = vis
            for k, ok in zip(idx.tolist(), vis.tolist(), strict=True):
                v = int(cand[k])
                cache[(u, v) if u < v else (v, u)] = ok
        return out


def _sees_a_node(router: Router, p: np.ndarray) -> bool:
    """Whether ``p`` sees any of ``router``'s nodes (nearest first, :data:`SEE_ROUND` at a
    time: most ends see one of their nearest). Where none, a search need not grow its
    ellipse round the whole domain to learn that there is no path."""
    order = np.argsort(np.hypot(*(router.nodes - p).T), kind="stable")
    for k in range(0, len(order), SEE_ROUND):
        if router.visible(p, router.nodes[order[k:k + SEE_ROUND]]).any():
            return True
    return False


def _smoothed(space: MultiPolygon, grown, count: int) -> tuple[float, Router] | None:
    """The erosion and the router over a smoothed copy of ``space`` (see :data:`SMOOTH`;
    ``grown``: the domain grown by the slack, ``count``: its reflex vertices): eroded by the
    least of :data:`SMOOTHS` that leaves at most :data:`CROWD` reflex vertices (a wall
    digitised with metres of noise keeps its wiggles through a one-metre erosion), or by the
    largest where none does; kept only with under 3/4 as many as the domain. Tried from the
    largest down: a noisy domain's copies cost a GEOS erosion each."""
    best = None
    for smooth in sorted(SMOOTHS, reverse=True):
        # Simplified within half the erosion d first (GEOS erodes a digitised wall of tens
        # of thousands of vertices slowly): a shape within d / 2 of the domain, eroded by d
        # and simplified within d / 4, still lies d / 4 inside it.
        rough = shapely.simplify(space, smooth / 2)
        copy = MultiPolygon(polygons_of(shapely.simplify(
            rough.buffer(-smooth, join_style="mitre"), smooth / 4)))
        coarse = _reflex(copy)
        if not 0 < len(coarse) < 0.75 * count:
            break
        if best is not None and len(coarse) > CROWD:
            break
        best = (smooth, copy, coarse)
        if len(coarse) > CROWD:
            break
    if best is None:
        return None
    smooth, copy, coarse = best
    sight = copy.buffer(SLACK, join_style="mitre")
    shapely.prepare(sight)
    return smooth, Router(space, grown, coarse, sight)


def _reflex(space: MultiPolygon) -> np.ndarray:
    """The reflex vertices of every ring of ``space``, ``(k, 2)``."""
    nodes = []
    for poly in space.geoms:
        poly = orient(poly, 1.0)
        for ring in [poly.exterior, *poly.interiors]:
            r = as_ring(ring.coords)
            nodes.append(r[turn_cross(r) < 0])
    return np.vstack(nodes) if nodes else np.zeros((0, 2))


def path_length(p: np.ndarray | None) -> float:
    """Length of a polyline (metres); infinite for ``None`` (no path)."""
    return math.inf if p is None else polyline_length(p)


def along_wall(area: Polygon, a: np.ndarray, b: np.ndarray, domain) -> np.ndarray | None:
    """The shortest path from ``a`` to ``b`` inside ``area``, a polygon without holes
    (metres, any orientation) with both points on its ring: the string pulled taut along the
    ring's chains between them (the shorter first). ``None`` when ``area`` has a hole, either
    point lies off the ring (by over 1e-9 of its size), or the string leaves ``domain`` (a
    prepared, slightly grown area holding ``area``).

    The string bends only at the chain's vertices, each turn towards the wall (a Graham scan
    along the chain, the area's interior on the string's other side), and the result is
    checked against ``domain``. A path inside a simple polygon that bends only round its
    reflex vertices is the shortest path there (either chain gives it where the scan does
    not fold over itself), found in time linear in the chain: the connection between two rows
    along a digitised wall, without a visibility search over its hundreds of wiggles."""
    if area.interiors:
        return None
    ring = as_ring(orient(area, 1.0).exterior.coords)  # counter-clockwise: interior on the left
    x0, y0, x1, y1 = area.bounds
    tol = 1e-9 * max(x1 - x0, y1 - y0, 1.0)
    ring, ia = _through(ring, np.asarray(a, float), tol)
    if ring is None:
        return None
    n = len(ring)
    ring, ib = _through(ring, np.asarray(b, float), tol)
    if ring is None:
        return None
    if len(ring) > n and ia >= ib:
        ia += 1  # b went into the ring before a
    if ia == ib:
        return None
    n = len(ring)
    forward = ring[np.arange(ia, ia + (ib - ia) % n + 1) % n]
    backward = ring[np.arange(ia, ia - (ia - ib) % n - 1, -1) % n]
    tries = [(forward, 1.0), (backward, -1.0)]
    if polyline_length(backward) < polyline_length(forward):
        tries.reverse()
    for chain, side in tries:
        path = _taut(chain, side)
        if shapely.covers(domain, shapely.linestrings(path)):
            return path
    return None


def _through(ring: np.ndarray, p: np.ndarray,
             tol: float) -> tuple[np.ndarray, int] | tuple[None, None]:
    """``ring`` with ``p`` as a vertex, and that vertex's index: as it is when ``p`` is one,
    with ``p`` put into the edge it lies on, or ``(None, None)`` when it lies on none (all
    within ``tol``)."""
    k = _vertex_at(ring, p, tol)
    if k is not None:
        return ring, k
    q = np.roll(ring, -1, axis=0)
    e = q - ring
    s = np.clip(((p - ring) * e).sum(axis=1) / np.maximum((e * e).sum(axis=1), 1e-300), 0, 1)
    d = np.hypot(*(ring + s[:, None] * e - p).T)
    k = int(np.argmin(d))
    return (np.insert(ring, k + 1, p, axis=0), k + 1) if d[k] <= tol else (None, None)


def _vertex_at(ring: np.ndarray, p: np.ndarray, tol: float) -> int | None:
    """Index of the vertex of ``ring`` at ``p`` (within ``tol``), else ``None``."""
    d = np.hypot(*(ring - np.asarray(p, float)).T)
    k = int(np.argmin(d))
    return k if d[k] <= tol else None


def _taut(chain: np.ndarray, side: float) -> np.ndarray:
    """The chain pulled taut from its first point to its last: a vertex stays only where the
    string turns towards the wall there (right, ``side`` = 1, with the interior on the
    chain's left; left for ``side`` = -1)."""
    out = [chain[0]]
    for p in chain[1:]:
        while len(out) >= 2:
            (ax, ay), (bx, by) = out[-2], out[-1]
            if side * ((bx - ax) * (p[1] - by) - (by - ay) * (p[0] - bx)) < 0:
                break
            out.pop()
        out.append(p)
    return np.array(out)


__all__ = [
    "CROWD",
    "DENSE",
    "SEE_ROUND",
    "SLACK",
    "SMOOTH",
    "SMOOTHS",
    "PathTree",
    "Router",
    "along_wall",
    "path_length",
    "segments_inside",
]
