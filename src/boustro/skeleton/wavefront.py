"""The wavefront itself: rings of vertices moving inward at unit speed, run event by event
until a distance (:class:`_Wavefront`), and :func:`straight_skeleton`, which builds it from a
polygon's rings."""

from __future__ import annotations

import heapq
import math
from itertools import pairwise

import numpy as np
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

from ..geometry import as_ring, drop_degenerate, polygons_of
from ..trim import trim_teeth, width
from .history import _V, Skeleton
from .scheduler import _BEVEL_TURN, _EDGE, _MITRE_TURN, _Scheduler
from .topology import _Topology

#: With bevels on, teeth are trimmed (:mod:`boustro.trim`) where the cut moves the offset in
#: by at most this fraction of the distance: the teeth of a digitised edge, a few metres wide.
TRIM_DEPTH = 0.05


class _Wavefront(_Scheduler, _Topology):
    def __init__(self, rings: list[np.ndarray], scale: float, bevel: float = 0.0,
                 until: float = math.inf, cull: bool = True) -> None:
        self.until = until
        self.cull = cull
        self.seg_a: list[np.ndarray] = []  # per line, its input segment (a point for a bevel)
        self.seg_b: list[np.ndarray] = []
        self.eps = 1e-9 * scale
        self.tol = 1e-7 * scale
        self.normals: list[tuple[float, float]] = []  # unit, to the interior
        self.offsets: list[float] = []
        self.line_edges: dict[int, set[int]] = {}
        self.verts: list[_V] = []
        self.queue: list[tuple[float, int, int, int, int]] = []
        self.links: list[tuple[float, int, int]] = []
        self.births: list[float] = []
        self.deaths: list[float] = []
        self.events: list[float] = []
        # Per vertex: (time computed, dt of each candidate, its line, next index, the lines of
        # a partial list or None when the list is complete).
        self.candidates: dict[int, tuple] = {}
        self.ok = True
        allp = np.vstack(rings) if rings else np.zeros((1, 2))
        self.box = (allp.min(axis=0), allp.max(axis=0))
        siblings: dict[int, list[int]] = {}  # bevelled vertex -> every line through it
        for ring in rings:
            n = len(ring)
            lines = []
            for i in range(n):
                a, b = ring[i], ring[(i + 1) % n]
                dx, dy = float(b[0] - a[0]), float(b[1] - a[1])
                length = math.hypot(dx, dy)
                lines.append(self._line((-dy / length, dx / length), a, b))
            lengths = np.hypot(*(np.roll(ring, -1, axis=0) - ring).T)
            vs: list[_V] = []
            for i in range(n):
                chain = [lines[i - 1], *self._bevels(lines[i - 1], lines[i], ring[i],
                                                      min(lengths[i - 1], lengths[i]), bevel),
                         lines[i]]
                corner = (float(ring[i][0]), float(ring[i][1]))
                fan = [self._new(corner, 0.0, li, lo)
                       for li, lo in pairwise(chain)]
                if len(fan) > 1:
                    for v in fan:
                        siblings[v.id] = chain
                vs.extend(fan)
            for i in range(len(vs)):
                self._link(vs[i], vs[(i + 1) % len(vs)], 0.0)
        self.N = np.array(self.normals)
        self.C = np.array(self.offsets)
        for v in list(self.verts):
            self._schedule_edge(v, 0.0)
        self._schedule_initial_splits([v for v in self.verts if self._reflex(v)], siblings)

    def _line(self, normal: tuple[float, float], through: np.ndarray,
              to: np.ndarray | None = None) -> int:
        self.seg_a.append(through)
        self.seg_b.append(through if to is None else to)
        self.normals.append(normal)
        self.offsets.append(normal[0] * float(through[0]) + normal[1] * float(through[1]))
        return len(self.normals) - 1

    def _bevels(self, li: int, lo: int, at: np.ndarray, shorter: float,
                bevel: float) -> list[int]:
        """Bevel lines at a reflex vertex whose shorter edge is shorter than ``bevel``: detail
        finer than the offset (a digitised edge's wiggle), whose mitre would cut a wedge
        into the offset; its turn is split into pieces of at most ``_BEVEL_TURN``, each a line
        tangent to the round offset's arc there."""
        n1, n2 = self.normals[li], self.normals[lo]
        cross = n1[0] * n2[1] - n1[1] * n2[0]
        if bevel <= 0 or cross >= -1e-12:  # no bevels, or not reflex
            return []
        turn = math.atan2(-cross, n1[0] * n2[0] + n1[1] * n2[1])  # the normal turns clockwise
        if shorter >= bevel and turn <= _MITRE_TURN:
            return []
        k = math.ceil(turn / _BEVEL_TURN)
        out = []
        for j in range(1, k):
            a = -turn * j / k
            c, s_ = math.cos(a), math.sin(a)
            out.append(self._line((c * n1[0] - s_ * n1[1], s_ * n1[0] + c * n1[1]), at))
        return out

    # -- bookkeeping -----------------------------------------------------------------------
    def _new(self, p: tuple[float, float], t: float, line_in: int, line_out: int) -> _V:
        v = _V(len(self.verts), p, t, line_in, line_out)
        v.w = self._velocity(line_in, line_out)
        self.verts.append(v)
        self.births.append(t)
        self.deaths.append(math.inf)
        return v

    def _link(self, a: _V, b: _V, t: float) -> None:
        if a.next is not None and a.next is not a:
            self.line_edges.get(a.line_out, set()).discard(a.id)
        a.next = b
        b.prev = a
        self.line_edges.setdefault(a.line_out, set()).add(a.id)
        self.links.append((t, a.id, b.id))

    def _kill(self, v: _V, t: float) -> None:
        if v.alive:
            v.alive = False
            self.deaths[v.id] = t
            self.line_edges.get(v.line_out, set()).discard(v.id)

    def _velocity(self, li: int, lo: int) -> tuple[float, float]:
        n1, n2 = self.normals[li], self.normals[lo]
        det = n1[0] * n2[1] - n1[1] * n2[0]
        if abs(det) < 1e-12:
            if n1[0] * n2[0] + n1[1] * n2[1] > 0:  # collinear edges: it moves with them
                return n1
            return (0.0, 0.0)  # antiparallel: handled as a collapse
        # Solve [n1; n2] w = [1, 1].
        return ((n2[1] - n1[1]) / det, (n1[0] - n2[0]) / det)

    def _antiparallel(self, v: _V) -> bool:
        n1, n2 = self.normals[v.line_in], self.normals[v.line_out]
        return (abs(n1[0] * n2[1] - n1[1] * n2[0]) < 1e-12
                and n1[0] * n2[0] + n1[1] * n2[1] < 0)

    def _reflex(self, v: _V) -> bool:
        # The edge directions u = (ny, -nx) turn clockwise at a reflex vertex; their cross
        # product equals the normals'.
        n1, n2 = self.normals[v.line_in], self.normals[v.line_out]
        return n1[0] * n2[1] - n1[1] * n2[0] < -1e-12

    def _hit_edge(self, v: _V, line: int, t: float,
                  fresh: bool = False) -> tuple[_V, str] | None:
        """The live wavefront edge on ``line`` that ``v`` reaches at time ``t``, as (its start
        vertex, where: ``"in"`` its interior, ``"a"`` its start, ``"b"`` its end), or
        ``None``. ``fresh``: ``v`` was born at ``t`` at this very point, so touching an edge's
        end there is the event just handled, not a new one."""
        x, y = v.at(t)
        nx, ny = self.normals[line]
        sx = ny * x - nx * y  # along the line's direction u = (ny, -nx)
        tol = self.tol
        for aid in list(self.line_edges.get(line, ())):
            a = self.verts[aid]
            b = a.next
            if not a.alive or a is v or b is v:
                continue
            (ax, ay), (bx, by) = a.at(t), b.at(t)
            sa, sb = ny * ax - nx * ay, ny * bx - nx * by
            if sb - sa < -tol:
                continue
            if not sa - tol <= sx <= sb + tol:
                continue
            near_a = math.hypot(x - ax, y - ay) <= 10 * tol
            near_b = math.hypot(x - bx, y - by) <= 10 * tol
            if fresh and (near_a or near_b):
                continue
            return a, ("a" if near_a else "b" if near_b else "in")
        return None

    # -- event handling ----------------------------------------------------------------------
    def run(self, until: float = math.inf) -> None:
        guard = 50 * (len(self.verts) + 10) ** 1.5
        steps = 0
        while self.queue:
            t, kind, i, j, version = self.queue[0]
            if t > until:
                break
            heapq.heappop(self.queue)
            steps += 1
            if steps > guard:
                self.ok = False
                return
            if kind == _EDGE:
                a, b = self.verts[i], self.verts[j]
                if not (a.alive and b.alive and a.next is b):
                    continue
                self._edge_event(a, b, t)
            else:
                v = self.verts[i]
                if not v.alive or v.version != version:
                    continue
                self._split_event(v, j, t)

    def result(self) -> Skeleton:
        p0 = np.array([v.p0 for v in self.verts])
        w = np.array([v.w for v in self.verts])
        links = sorted(self.links, key=lambda r: r[0])
        return Skeleton(p0, w, np.array(self.births), np.array(self.deaths), links,
                        self.events, self.ok)


def _rings_of(geom: BaseGeometry, eps: float) -> list[np.ndarray]:
    rings = []
    for poly in polygons_of(geom):
        poly = orient(poly, 1.0)
        for r in [poly.exterior, *poly.interiors]:
            ring, _ = drop_degenerate(as_ring(r.coords), eps)
            if len(ring) >= 3:
                rings.append(ring)
    return rings


def straight_skeleton(area: BaseGeometry, until: float = math.inf,
                      bevel: float = 0.0, cull: bool = True) -> Skeleton:
    """The straight skeleton of a polygon (or several) with holes; with ``until`` the wavefront
    is propagated only that far. ``bevel`` > 0 bevels the reflex vertices with an edge shorter
    than that (see :func:`offset`). ``cull``: with a finite ``until``, a reflex vertex's first
    split candidates are only the lines it can reach by then (an R-tree query instead of
    every line; see ``_Wavefront._near_lines``)."""
    x0, y0, x1, y1 = area.bounds if not area.is_empty else (0, 0, 1, 1)
    scale = max(x1 - x0, y1 - y0, 1e-9)
    rings = _rings_of(area, 1e-12 * scale)
    if bevel > 0 and math.isfinite(until):
        rings = trim_teeth(rings, width(until, TRIM_DEPTH * until))
    wf = _Wavefront(rings, scale, bevel, until, cull)
    wf.run(until)
    return wf.result()


__all__ = ["TRIM_DEPTH", "straight_skeleton"]
