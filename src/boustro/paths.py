"""Shortest paths inside a polygonal domain (metres), for connections, transitions and transits.

Shortest paths in a polygonal domain bend only at reflex vertices, and leave each one along a
line that touches the wall there (both of its wall edges on one side): so the search runs A*
over the tangent visibility graph of the domain's reflex vertices (tangency decided first, by
cross products, and only a tangent segment's visibility by shapely's ``covers`` against the
domain grown by a sub-millimetre slack), with rows of the graph computed only for the vertices
the search expands; the search is confined to an ellipse around the two
end points (exact, see :meth:`Router.path`), and in a crowded field first to the vertices
nearest the straight line (a path found there may be a hair longer than the shortest).
"""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
import shapely
import shapely.errors
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.geometry.polygon import orient

from .funnel import Mesh
from .geometry import as_ring, polygons_of, polyline_length, turn, turn_cross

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
        corners = _reflex(space) if _nodes is None else _nodes
        self.nodes = corners[0]
        # The smoothed copy's router, made when a search first needs it (a domain whose
        # pieces have no holes never does: the funnel finds its paths).
        self._coarse: Router | bool | None = False if _nodes is None else None
        self._smooth = SMOOTH
        self._node_tree = None
        self._meshes: dict[int, Mesh | None] = {}
        self._seen = _Sight(*corners)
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
        # An end outside the domain (a turnaround's end, past the free space) has no path in
        # it: said here at once, not after a search from it that sees no vertex.
        if not shapely.covers(self.grown, shapely.points([a, b])).all():
            return None
        if self.visible(a, b[None, :])[0]:
            return np.array([a, b])
        if not self._parts:
            return None
        piece = self.component(a)
        if piece != self.component(b):
            return None
        if not self._parts[piece].interiors:  # one sleeve of triangles joins a and b
            found = self._funnel(piece, a, b)
            if found is not None:
                return found
        coarse = self._coarse_router()
        if coarse is not None:
            rough = coarse._searched(a, b)
            if rough is not None:
                found = self._funnel(piece, a, b, rough)
                return found if found is not None else self._tightened(a, b, rough)
        return self._searched(a, b)

    def _coarse_router(self) -> Router | None:
        """The smoothed copy's router (see :data:`SMOOTH`), made once, where the domain has
        more reflex vertices than :data:`CROWD` and the copy has far fewer; else ``None``."""
        if self._coarse is False:
            self._coarse = None
            if len(self.nodes) > CROWD:
                found = _smoothed(self.space, self.grown, len(self.nodes))
                if found is not None:
                    self._smooth, self._coarse = found
        return self._coarse

    def _funnel(self, piece: int, a: np.ndarray, b: np.ndarray,
                rough: np.ndarray | None = None) -> np.ndarray | None:
        """:meth:`~boustro.funnel.Mesh.path` in the piece's mesh (made once), checked against
        the domain; ``None`` where it finds none or, along ``rough``, none shorter."""
        if piece not in self._meshes:
            try:
                self._meshes[piece] = Mesh(self._parts[piece])
            except shapely.errors.GEOSException:  # (never seen: then the search finds it)
                self._meshes[piece] = None
        mesh = self._meshes[piece]
        if mesh is None:
            return None
        path = mesh.path(a, b, rough, SLACK)
        if path is None or (rough is not None and path_length(path) > path_length(rough)):
            return None
        return path if shapely.covers(self.grown, shapely.linestrings(path)) else None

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
        return _astar(self, a, b, idx, da, db, local, sight)


def _astar(router: Router, a, b, idx: np.ndarray, da: np.ndarray, db: np.ndarray,
           domain=None, sight=None) -> np.ndarray | None:
    """A* over ``router``'s nodes ``idx`` (``da``, ``db``: every node's distance from ``a``
    and ``b``): sight from ``a`` and to ``b`` decided by ``domain``, between nodes by
    ``sight`` (``domain`` if not given)."""
    if not len(idx):
        return None
    nodes = router.nodes[idx]
    n = len(idx)
    to_b = router.visible(b, nodes, domain)
    from_a = router.visible(a, nodes, domain)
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
        vis = router._seen.between(int(idx[u]), idx[cand], domain if sight is None else sight)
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
    """Which segments between a router's reflex vertices are edges of the tangent visibility
    graph: tangent to the wall at both ends (:func:`tangent`) and inside the domain, each pair
    decided once: in a matrix (-1 not yet known) up to ``DENSE`` vertices, looked up for all
    the candidates of an expansion at once, else in a dictionary."""

    def __init__(self, nodes: np.ndarray, before: np.ndarray, after: np.ndarray) -> None:
        self.nodes, self.before, self.after = nodes, before, after
        self._matrix: np.ndarray | None = None
        self._pairs: dict[tuple[int, int], bool] = {}

    def between(self, u: int, cand: np.ndarray, domain) -> np.ndarray:
        """Whether the segment from vertex ``u`` to each of ``cand`` is a graph edge
        (``domain`` as :func:`segments_inside` takes it, holding every segment asked about)."""
        if len(self.nodes) > DENSE:
            return self._sparse(u, cand, domain)
        if self._matrix is None:
            self._matrix = np.full((len(self.nodes), len(self.nodes)), -1, np.int8)
        row = self._matrix[u, cand]
        todo = np.flatnonzero(row < 0)
        if len(todo):
            edge = self._edges(u, cand[todo], domain)
            row[todo] = edge
            self._matrix[u, cand[todo]] = edge
            self._matrix[cand[todo], u] = edge
        return row.astype(bool)

    def _edges(self, u: int, cand: np.ndarray, domain) -> np.ndarray:
        """The graph edges from ``u`` to ``cand``: tangency first (cross products), then
        sight of the tangent segments only (a GEOS test each)."""
        nodes = self.nodes
        out = tangent(nodes[u], self.before[u], self.after[u], nodes[cand]) & tangent(
            nodes[cand], self.before[cand], self.after[cand], nodes[u])
        touch = np.flatnonzero(out)
        if len(touch):
            out[touch] = segments_inside(domain, nodes[u], nodes[cand[touch]])
        return out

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
            edge = self._edges(u, cand[idx], domain)
            out[idx] = edge
            for k, ok in zip(idx.tolist(), edge.tolist(), strict=True):
                v = int(cand[k])
                cache[(u, v) if u < v else (v, u)] = ok
        return out


def tangent(v: np.ndarray, before: np.ndarray, after: np.ndarray,
            other: np.ndarray) -> np.ndarray:
    """Whether the line from each vertex ``v`` towards ``other`` touches the wall at ``v``:
    its two wall neighbours ``before`` and ``after`` are not strictly on opposite sides of it
    (beyond a rounding of 1e-9 of the lengths). Arrays broadcast, ``(..., 2)``.

    A shortest path bends round a reflex vertex with the wall on the inside of the bend, so
    each of its segments at that vertex touches the wall there; a segment that crosses the
    wall's corner (its neighbours on both sides) is never part of one."""
    d = other - v
    p, q = before - v, after - v
    sp = d[..., 0] * p[..., 1] - d[..., 1] * p[..., 0]
    sq = d[..., 0] * q[..., 1] - d[..., 1] * q[..., 0]
    dn = np.hypot(d[..., 0], d[..., 1])
    tol_p = 1e-9 * dn * np.hypot(p[..., 0], p[..., 1])
    tol_q = 1e-9 * dn * np.hypot(q[..., 0], q[..., 1])
    return ~(((sp > tol_p) & (sq < -tol_q)) | ((sp < -tol_p) & (sq > tol_q)))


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
        if not 0 < len(coarse[0]) < 0.75 * count:
            break
        if best is not None and len(coarse[0]) > CROWD:
            break
        best = (smooth, copy, coarse)
        if len(coarse[0]) > CROWD:
            break
    if best is None:
        return None
    smooth, copy, coarse = best
    sight = copy.buffer(SLACK, join_style="mitre")
    shapely.prepare(sight)
    return smooth, Router(space, grown, coarse, sight)


def _reflex(space: MultiPolygon) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The reflex vertices of every ring of ``space``, ``(k, 2)``, and each one's neighbours
    on its ring, before and after it (``(k, 2)`` each)."""
    nodes, before, after = [], [], []
    for poly in space.geoms:
        poly = orient(poly, 1.0)
        for ring in [poly.exterior, *poly.interiors]:
            r = as_ring(ring.coords)
            keep = turn_cross(r) < 0
            nodes.append(r[keep])
            before.append(np.roll(r, 1, axis=0)[keep])
            after.append(np.roll(r, -1, axis=0)[keep])
    if not nodes:
        return np.zeros((0, 2)), np.zeros((0, 2)), np.zeros((0, 2))
    return np.vstack(nodes), np.vstack(before), np.vstack(after)


def path_length(p: np.ndarray | None) -> float:
    """Length of a polyline (metres); infinite for ``None`` (no path)."""
    return math.inf if p is None else polyline_length(p)


def along_wall(area: Polygon, a: np.ndarray, b: np.ndarray, domain,
               wall: Wall | None = None) -> np.ndarray | None:
    """The shortest path from ``a`` to ``b`` inside ``area``, a polygon without holes
    (metres, any orientation) with both points on its ring: the string pulled taut along the
    ring's chains between them (the shorter first). ``None`` when ``area`` has a hole, either
    point lies off the ring (by over 1e-9 of its size), or the string leaves ``domain`` (a
    prepared, slightly grown area holding ``area``). ``wall``: :func:`wall_of` the area, when
    several strings are pulled along it.

    The string bends only at the chain's vertices, each turn towards the wall (a Graham scan
    along the chain, the area's interior on the string's other side), and the result is
    checked against ``domain``. A path inside a simple polygon that bends only round its
    reflex vertices is the shortest path there (either chain gives it where the scan does
    not fold over itself), found in time linear in the chain: the connection between two rows
    along a digitised wall, without a visibility search over its hundreds of wiggles."""
    wall = wall_of(area) if wall is None else wall
    if wall is None:
        return None
    pts, tol = wall
    ends = [[float(a[0]), float(a[1])], [float(b[0]), float(b[1])]]
    at = [_on_ring(pts, e, tol) for e in ends]
    if None in at or math.dist(*ends) <= tol:
        return None
    forward, backward = _chains(pts, ends, at, tol)
    tries = [(forward, 1.0), (backward, -1.0)]
    if _length(backward) < _length(forward):
        tries.reverse()
    for chain, side in tries:
        path = _taut(chain, side)
        if shapely.covers(domain, shapely.linestrings(path)):
            return path
    return None


#: A polygon's ring as :func:`along_wall` walks it: ``[x, y]`` pairs counter-clockwise
#: (interior on the left), and the tolerance of "on the ring" (metres).
Wall = tuple[list, float]


def wall_of(area: Polygon) -> Wall | None:
    """``area``'s ring for :func:`along_wall`, or ``None`` for an area with a hole."""
    if area.interiors:
        return None
    ring = as_ring(orient(area, 1.0).exterior.coords)
    return ring.tolist(), 1e-9 * max(float(np.ptp(ring, axis=0).max()), 1.0)


def _on_ring(pts: list, p: list, tol: float) -> tuple[int, float] | None:
    """Where ``p`` lies on the ring ``pts`` (``[x, y]`` pairs): the edge from vertex ``k`` and
    how far along it (0 to 1; 0 at a vertex within ``tol``), or ``None`` when it lies on no
    edge (within ``tol``). (Plain floats: the rings walked are a strip's or a band's, tens
    of vertices, where a loop costs less than array calls.)"""
    px, py = p
    best, at = math.inf, None
    n = len(pts)
    for k in range(n):
        (ax, ay), (bx, by) = pts[k], pts[(k + 1) % n]
        if (max(ax, bx) < px - tol or min(ax, bx) > px + tol
                or max(ay, by) < py - tol or min(ay, by) > py + tol):
            continue  # (the edge's box is farther than tol)
        if abs(ax - px) <= tol and abs(ay - py) <= tol and math.hypot(ax - px, ay - py) <= tol:
            return k, 0.0
        ex, ey = bx - ax, by - ay
        ee = ex * ex + ey * ey
        t = min(1.0, max(0.0, ((px - ax) * ex + (py - ay) * ey) / ee)) if ee > 0 else 0.0
        gap = math.hypot(ax + t * ex - px, ay + t * ey - py)
        if gap < best:
            best, at = gap, (k, t)
    return at if best <= tol else None


def _chains(pts: list, ends: list, at: list, tol: float) -> tuple[list, list]:
    """The two chains of the ring ``pts`` from ``ends[0]`` to ``ends[1]`` (on its edges
    ``at``, as :func:`_on_ring` gives them): forward along the ring's order, and backward;
    each from the first end through the vertices between to the second, without a vertex
    where an end is."""
    n = len(pts)
    a, b = ends
    (ka, sa), (kb, sb) = at
    ahead = (kb - ka) % n if ka != kb else (0 if sb > sa else n)
    behind = (ka - kb) % n if ka != kb else (0 if sb < sa else n)
    out = []
    for idx in ([(ka + 1 + i) % n for i in range(ahead)], [(ka - i) % n for i in range(behind)]):
        inner = [pts[i] for i in idx]
        if inner and math.dist(inner[0], a) <= tol:
            inner = inner[1:]
        if inner and math.dist(inner[-1], b) <= tol:
            inner = inner[:-1]
        out.append([a, *inner, b])
    return out[0], out[1]


def _length(pts: list) -> float:
    return sum(math.dist(p, q) for p, q in itertools.pairwise(pts))


def _taut(pts: list, side: float) -> np.ndarray:
    """The chain ``pts`` (``[x, y]`` pairs) pulled taut from its first point to its last: a
    vertex stays only where the string turns towards the wall there (right, ``side`` = 1,
    with the interior on the chain's left; left for ``side`` = -1). (Floats: a vertex costs a
    few multiplications, not array calls.)"""
    out = [pts[0]]
    for px, py in pts[1:]:
        while len(out) >= 2:
            if side * turn(out[-2], out[-1], (px, py)) < 0:
                break
            out.pop()
        out.append([px, py])
    return np.array(out, float)


__all__ = [
    "CROWD",
    "DENSE",
    "SEE_ROUND",
    "SLACK",
    "SMOOTH",
    "SMOOTHS",
    "PathTree",
    "Router",
    "Wall",
    "along_wall",
    "path_length",
    "segments_inside",
    "tangent",
    "wall_of",
]
