"""Straight skeleton of a polygon with holes by wavefront propagation, and offsets from it.

Every edge of every ring moves inward at unit speed along its normal (Aichholzer and
Aurenhammer's straight skeleton; the event handling follows Felkel and Obdrzalek, 1998). The
wavefront is a set of rings of *wavefront vertices*, each moving on a straight line at the
velocity ``w`` that keeps both its edges' lines moving at unit speed (``w . n1 = w . n2 = 1``).
Its topology changes at events:

- *edge event*: an edge shrinks to nothing; its two vertices merge into one;
- *split event*: a reflex vertex runs into an edge of the wavefront (of its own ring or
  another: this is how holes join the outer ring); the ring splits or two rings join;
- *vertex event*: several reflex vertices meet at one point; it is a split event whose hit
  point is an edge's end, followed at once by the edge event of the zero-length edge;
- *collapse*: a vertex whose two edges' lines are antiparallel and coincide (a zero-width
  spike, e.g. both sides of a strip meeting) retracts at once.

Events are taken from a priority queue in time order and checked when taken (a candidate
computed earlier may have been overtaken). Topology is decided with tolerances relative to
the region's size; the construction keeps exact vertex birth points and velocities so that any
position is ``p0 + w (t - t0)``.

The result is a :class:`Skeleton`: the history of the wavefront (every vertex's birth, death
and neighbours over time), from which :meth:`Skeleton.wavefront` gives the offset at any
distance without recomputation; its arcs (vertex trajectories) and node times are exposed as
data. :func:`offset` checks its result against the mitre and round offsets (the skeleton
offset lies between them) and falls back to the mitre offset, which is a safe subset, if the
check fails.

Input convention: outer rings counter-clockwise, holes clockwise (interior on the left); the
offset distance is in the rings' units (metres).
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field
from itertools import pairwise

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

from .geometry import as_ring, drop_degenerate, linework_distance, polygons_of, signed_area
from .trim import trim_teeth, width

_EDGE, _SPLIT = 0, 1

#: With bevels on, teeth are trimmed (:mod:`boustro.trim`) where the cut moves the offset in
#: by at most this fraction of the distance: the teeth of a digitised edge, a few metres wide.
TRIM_DEPTH = 0.05


class _V:
    """A wavefront vertex: position ``p0`` at time ``t0``, velocity ``w`` (both ``(x, y)``
    tuples of floats: the event loop does scalar arithmetic on a few of them at a time, where
    numpy's per-call overhead would be most of the cost)."""

    __slots__ = ("alive", "id", "line_in", "line_out", "next", "p0", "prev", "t0", "version", "w")

    def __init__(self, vid: int, p0: tuple[float, float], t0: float, line_in: int,
                 line_out: int):
        self.id = vid
        self.p0 = p0
        self.t0 = t0
        self.line_in = line_in
        self.line_out = line_out
        self.w = (0.0, 0.0)
        self.prev: _V = self
        self.next: _V = self
        self.alive = True
        self.version = 0

    def at(self, t: float) -> tuple[float, float]:
        dt = t - self.t0
        return (self.p0[0] + self.w[0] * dt, self.p0[1] + self.w[1] * dt)


@dataclass(frozen=True)
class Arc:
    """A skeleton arc: the trajectory of one wavefront vertex from ``start`` (at time
    ``t_start``) to ``end`` (at ``t_end``); times are offset distances."""

    start: tuple[float, float]
    end: tuple[float, float]
    t_start: float
    t_end: float


@dataclass(eq=False)
class Skeleton:
    """The straight skeleton as the wavefront's history.

    ``births[i]``, ``deaths[i]``: time span of vertex ``i``; ``p0[i]``, ``w[i]``: its birth
    point and velocity; ``links``: ``(time, i, j)`` records that vertex ``j`` follows ``i``
    on the wavefront from ``time`` on. ``events``: times of all events (node times).
    """

    p0: np.ndarray
    w: np.ndarray
    births: np.ndarray
    deaths: np.ndarray
    links: list[tuple[float, int, int]]
    events: list[float] = field(default_factory=list)
    ok: bool = True

    @property
    def arcs(self) -> list[Arc]:
        out = []
        for i in range(len(self.p0)):
            t1 = self.deaths[i]
            if not math.isfinite(t1):
                continue
            a = self.p0[i]
            b = a + self.w[i] * (t1 - self.births[i])
            out.append(Arc((float(a[0]), float(a[1])), (float(b[0]), float(b[1])),
                           float(self.births[i]), float(t1)))
        return out

    @property
    def node_times(self) -> np.ndarray:
        return np.unique(np.asarray(self.events, float))

    def wavefront(self, t: float) -> list[np.ndarray]:
        """Rings of the wavefront at time (offset distance) ``t``, each ``(k, 2)``."""
        alive = np.flatnonzero((self.births <= t) & (t < self.deaths))
        if not len(alive):
            return []
        nxt: dict[int, int] = {}
        for time_, i, j in self.links:
            if time_ > t:
                break
            nxt[i] = j
        pos = self.p0[alive] + self.w[alive] * (t - self.births[alive])[:, None]
        where = {int(v): k for k, v in enumerate(alive.tolist())}
        seen: set[int] = set()
        rings = []
        for v in alive.tolist():
            if v in seen:
                continue
            ring = []
            u = v
            while u not in seen:
                seen.add(u)
                if u not in where:
                    ring = []
                    break
                ring.append(pos[where[u]])
                u = nxt.get(u, -1)
                if u < 0:
                    ring = []
                    break
            if len(ring) >= 3:
                rings.append(np.asarray(ring))
        return rings


#: Largest turn (radians) a bevelled vertex keeps: sharper reflex vertices get bevel lines
#: that split their turn into pieces no larger, tangent to the round offset's arc.
_BEVEL_TURN = math.radians(45.0)

#: Largest turn (radians) a reflex vertex with long edges keeps as a mitre when bevels are on:
#: its wedge reaches ``d / cos(turn / 2)``, 2 d at 120 degrees; a sharper notch's wedge (14 d
#: at 172 degrees, as digitising makes them) would cut the offset far beyond what the corner
#: explains. Right-angle corners, the common case, stay clear of the threshold.
_MITRE_TURN = math.radians(120.0)


class _Scheduler:
    """Event scheduling of the wavefront: when each edge collapses and where each reflex
    vertex will hit a line, earliest first (the part CGAL's builder keeps apart from the
    topology updates). Mixed into :class:`_Wavefront`, whose state it reads."""

    # -- event scheduling --------------------------------------------------------------------
    def _schedule_edge(self, a: _V, t_now: float) -> None:
        b = a.next
        if b is a or not a.alive or not b.alive:
            return
        nx, ny = self.normals[a.line_out]
        (ax, ay), (bx, by) = a.at(t_now), b.at(t_now)
        length = ny * (bx - ax) - nx * (by - ay)  # along u = (ny, -nx), the edge's direction
        rate = ny * (a.w[0] - b.w[0]) - nx * (a.w[1] - b.w[1])
        if rate <= 1e-15:
            if length <= self.eps and rate > -1e-12:  # a zero-length edge that does not grow
                heapq.heappush(self.queue, (t_now, _EDGE, a.id, b.id, a.version))
            return
        t = t_now + max(length, 0.0) / rate
        heapq.heappush(self.queue, (t, _EDGE, a.id, b.id, a.version))

    def _hit_times(self, p: np.ndarray, w: np.ndarray, t_now: float,
                   own: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        """Times from ``t_now`` at which points at ``p`` moving at ``w`` (rows) reach each
        line (columns); ``inf`` where never, where the line is behind, is one of the vertex's
        own (``own``: per row, its two lines), or the hit falls outside the region's box."""
        dt = self._times(p @ self.N.T - (self.C[None, :] + t_now), w @ self.N.T - 1.0,
                         (p[:, :1], p[:, 1:]), (w[:, :1], w[:, 1:]))
        rows = np.arange(len(p))
        dt[rows, own[0]] = np.inf
        dt[rows, own[1]] = np.inf
        return dt

    def _times(self, d0: np.ndarray, rate: np.ndarray, p: tuple, w: tuple) -> np.ndarray:
        """Time to reach each line from its signed distance ``d0`` and closing ``rate``
        (``inf`` where never or behind), also ``inf`` where the hit, ``p + dt w`` (x and y
        parts, broadcast against ``d0``), falls outside the region's box. One rule for the
        matrix of every line and for culled (vertex, line) pairs."""
        lo, hi = self.box
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            dt = np.where(rate < -1e-12, d0 / -rate, np.inf)
            dt[d0 < -self.tol] = np.inf
            hx, hy = p[0] + dt * w[0], p[1] + dt * w[1]
            inside = ((hx >= lo[0] - self.tol) & (hx <= hi[0] + self.tol)
                      & (hy >= lo[1] - self.tol) & (hy <= hi[1] + self.tol))
        dt[~inside] = np.inf
        return dt

    def _schedule_initial_splits(self, vs: list[_V], siblings: dict[int, list[int]],
                                 keep: int = 24, chunk: int = 256) -> None:
        """The first split candidates of the input's reflex vertices. With a finite horizon
        only the lines near each vertex's path are tried (:meth:`_near_lines`); otherwise
        every line, in blocks (one numpy pass per block instead of one per vertex), the
        ``keep`` earliest per vertex sorted and the rest computed if a vertex runs out."""
        if not vs:
            return
        near = self._near_lines(vs)
        if near is not None:
            self._schedule_from_pairs(vs, siblings, *near)
            return
        n = len(self.normals)
        for s in range(0, len(vs), chunk):
            block = vs[s : s + chunk]
            p = np.array([v.p0 for v in block])
            w = np.array([v.w for v in block])
            own = (np.array([v.line_in for v in block]), np.array([v.line_out for v in block]))
            dt = self._hit_times(p, w, 0.0, own)
            for r, v in enumerate(block):  # a bevelled vertex starts on its siblings' lines
                if v.id in siblings:
                    dt[r, siblings[v.id]] = np.inf
            k = min(keep, n - 1)
            part = np.argpartition(dt, k, axis=1)[:, :k] if n > k else np.tile(np.arange(n),
                                                                                 (len(block), 1))
            finite_count = np.isfinite(dt).sum(axis=1)
            for i, v in enumerate(block):
                cand = part[i][np.isfinite(dt[i, part[i]])]
                order = cand[np.argsort(dt[i, cand], kind="stable")]
                partial = set(order.tolist()) if finite_count[i] > len(order) else None
                self.candidates[v.id] = (0.0, dt[i, order], order, 0, partial)
                self._push_next(v)

    def _near_lines(self, vs: list[_V]) -> tuple[np.ndarray, np.ndarray, tuple] | None:
        """Pairs (index in ``vs``, line) such that the vertex's path up to the horizon comes
        within the horizon of the line's input segment stretched at both ends (by envelopes:
        a superset), and the stretched segments (start, unit direction, length, stretch) that
        bound where along its line a hit can be; or ``None``
        without a horizon, when asked not to cull, or when the stretch is as large as the
        region (sharp unbevelled notches).

        A hit at time ``t`` is a point of the line's wavefront edge: ``t`` from the line, and
        along it within the input segment stretched at each end by the tangential speed of the
        reflex vertex there (``tan(turn / 2)``; a convex end shrinks the edge). Edge events
        never make a reflex turn sharper than the sharpest of the input (a collapsing edge has
        a convex end), so the input's largest tangential speed bounds every stretch: with
        bevels on, 1.73 (``tan(60)``, the sharpest unbevelled notch). A hit missed all the same
        leaves the wavefront crossing itself or gone, which :func:`offset` catches, and it
        then builds the skeleton again without culling."""
        if not (self.cull and math.isfinite(self.until)):
            return None
        tangential = max(abs(v.w[0] * self.normals[v.line_out][1]
                             - v.w[1] * self.normals[v.line_out][0]) for v in vs)
        stretch = self.until * tangential
        lo, hi = self.box
        if stretch + self.until >= 0.25 * float(max(hi - lo)):
            return None
        a, b = np.array(self.seg_a), np.array(self.seg_b)
        u = b - a
        length = np.hypot(u[:, 0], u[:, 1])
        u = np.divide(u, length[:, None], out=np.zeros_like(u), where=length[:, None] > 0)
        # A bevel line's segment is a point: stretched along the line's direction too.
        u[length == 0] = np.column_stack([self.N[length == 0, 1], -self.N[length == 0, 0]])
        p = np.array([v.p0 for v in vs])
        paths = shapely.linestrings(np.stack([p, p + self.until * np.array([v.w for v in vs])],
                                             axis=1))
        tree = shapely.STRtree(shapely.linestrings(np.stack([a - stretch * u, b + stretch * u],
                                                            axis=1)))
        # Boxes round each path, grown by the horizon: a superset of the pairs within reach
        # (a pair too many costs one more hit time in the vectorised pass, which rejects it),
        # found by envelopes alone, several times faster than an exact distance per pair.
        reach = self.until + 10 * self.tol
        x0, y0, x1, y1 = shapely.bounds(paths).T
        rows, lines = tree.query(shapely.box(x0 - reach, y0 - reach, x1 + reach, y1 + reach))
        return rows, lines, (a, u, length, stretch)

    def _schedule_from_pairs(self, vs: list[_V], siblings: dict[int, list[int]],
                             rows: np.ndarray, lines: np.ndarray, segments: tuple) -> None:
        """Candidates from (vertex, line) pairs: every hit within the horizon that falls on
        the line's stretched input segment (``segments``, see :meth:`_near_lines`), earliest
        first, so each vertex's list is complete."""
        p = np.array([v.p0 for v in vs])[rows]
        w = np.array([v.w for v in vs])[rows]
        nrm = self.N[lines]
        dt = self._times(np.einsum("ij,ij->i", p, nrm) - self.C[lines],
                         np.einsum("ij,ij->i", w, nrm) - 1.0, (p[:, 0], p[:, 1]),
                         (w[:, 0], w[:, 1]))
        own_in = np.array([v.line_in for v in vs])[rows]
        own_out = np.array([v.line_out for v in vs])[rows]
        dt[(lines == own_in) | (lines == own_out)] = np.inf
        keep = np.isfinite(dt) & (dt <= self.until + self.tol)
        rows, lines, dt, p, w = rows[keep], lines[keep], dt[keep], p[keep], w[keep]
        start, u, length, stretch = segments
        along = np.einsum("ij,ij->i", p + dt[:, None] * w - start[lines], u[lines])
        slack = stretch + 10 * self.tol
        keep = (along >= -slack) & (along <= length[lines] + slack)
        rows, lines, dt = rows[keep], lines[keep], dt[keep]
        if siblings:  # a bevelled vertex starts on its siblings' lines: never a hit
            n = len(self.normals)
            fan = np.array([r * n + line for r, v in enumerate(vs)
                            for line in siblings.get(v.id, ())], dtype=np.int64)
            ok = ~np.isin(rows.astype(np.int64) * n + lines, fan)
            rows, lines, dt = rows[ok], lines[ok], dt[ok]
        order = np.lexsort((lines, dt, rows))
        rows, lines, dt = rows[order], lines[order], dt[order]
        starts = np.searchsorted(rows, np.arange(len(vs) + 1))
        for r, v in enumerate(vs):
            a, b = starts[r], starts[r + 1]
            self.candidates[v.id] = (0.0, dt[a:b], lines[a:b], 0, None)
            self._push_next(v)

    def _schedule_split(self, v: _V, t_now: float, skip: set | None = None) -> None:
        """Queue the first of ``v``'s candidate hits: every line it will cross (inside the
        region's box), earliest first. Whether the line's wavefront edge is really there is
        decided when the candidate comes up, against the wavefront as it is then; a miss
        queues the next candidate, so no hit is skipped because an edge grew later."""
        if not v.alive or not self._reflex(v):
            return
        dt = self._hit_times(np.array([v.at(t_now)]), np.array([v.w]), t_now,
                             (np.array([v.line_in]), np.array([v.line_out])))[0]
        if skip:
            dt[list(skip)] = np.inf
        finite = np.flatnonzero(np.isfinite(dt))
        keep, partial = 24, None
        if len(finite) > keep:  # sort only the earliest few; the rest if they run out
            finite = finite[np.argpartition(dt[finite], keep)[:keep]]
            partial = set(finite.tolist()) | (skip or set())
        order = finite[np.argsort(dt[finite], kind="stable")]
        self.candidates[v.id] = (t_now, dt[order], order, 0, partial)
        self._push_next(v)

    def _push_next(self, v: _V) -> None:
        t_now, dts, lines, k, partial = self.candidates[v.id]
        while k < len(lines):
            t = t_now + max(float(dts[k]), 0.0)
            line = int(lines[k])
            k += 1
            fresh = float(dts[k - 1]) <= self.eps and v.t0 == t_now
            if fresh and self._hit_edge(v, line, t, True) is None:
                continue
            self.candidates[v.id] = (t_now, dts, lines, k, partial)
            heapq.heappush(self.queue, (t, _SPLIT, v.id, line, v.version))
            return
        if partial is not None:
            # The earliest few ran out: the rest, from the same start, without those tried.
            self._schedule_split(v, t_now, partial)
            return
        self.candidates[v.id] = (t_now, dts, lines, k, partial)

    def _schedule_vertex(self, v: _V, t: float) -> None:
        self._schedule_edge(v, t)
        self._schedule_split(v, t)


class _Topology:
    """Topology updates of the wavefront at its events: edge, split and vertex events and
    collapses (the visitor half). Mixed into :class:`_Wavefront`, whose state it changes."""

    def _edge_event(self, a: _V, b: _V, t: float) -> None:
        pa, pb = a.at(t), b.at(t)
        if math.hypot(pa[0] - pb[0], pa[1] - pb[1]) > 100 * self.tol + 1e-6 * max(1.0, abs(t)):
            self._schedule_edge(a, t)  # not yet: recompute (numerical drift)
            return
        self.events.append(t)
        prev, nxt = a.prev, b.next
        self._kill(a, t)
        self._kill(b, t)
        if prev is b or nxt is a or prev is nxt:
            # The ring had three vertices or fewer: it vanishes here.
            for v in (prev, nxt):
                self._kill(v, t)
            return
        c = self._new(self._corner(a.line_in, b.line_out, t, pa, pb), t, a.line_in, b.line_out)
        self._link(prev, c, t)
        self._link(c, nxt, t)
        self._settle(c, t)

    def _corner(self, li: int, lo: int, t: float, pa: tuple[float, float],
                pb: tuple[float, float]) -> tuple[float, float]:
        """Where the lines ``li`` and ``lo``, each moved ``t`` inward, cross: the exact birth
        point of the vertex an edge event makes from ``pa`` and ``pb`` (which meet only to
        the event's tolerance, and whose midpoint would carry that error on to every later
        position of the vertex), or their midpoint where the lines are nearly parallel."""
        (n1x, n1y), (n2x, n2y) = self.normals[li], self.normals[lo]
        det = n1x * n2y - n1y * n2x
        mid = ((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2)
        if abs(det) < 1e-6:
            return mid
        c1, c2 = self.offsets[li] + t, self.offsets[lo] + t
        x, y = (c1 * n2y - c2 * n1y) / det, (n1x * c2 - n2x * c1) / det
        return (x, y) if math.hypot(x - mid[0], y - mid[1]) <= 100 * self.tol else mid

    def _settle(self, c: _V, t: float) -> None:
        """Schedule a new vertex's events, retracting zero-width spikes first."""
        if self._antiparallel(c):
            self._collapse(c, t)
            return
        self._schedule_edge(c.prev, t)
        self._schedule_vertex(c, t)

    def _collapse(self, c: _V, t: float) -> None:
        prev, nxt = c.prev, c.next
        self.events.append(t)
        self._kill(c, t)
        if prev is nxt or prev is c or nxt is c:
            for v in (prev, nxt):
                self._kill(v, t)
            return
        # The spike's two sides lie on one line: keep the longer side as the edge prev->nxt.
        nx, ny = self.normals[c.line_out]
        sp, sn, sc = (ny * x - nx * y for x, y in (prev.at(t), nxt.at(t), c.at(t)))
        keep_line = c.line_out if abs(sn - sc) >= abs(sp - sc) else c.line_in
        if keep_line == c.line_out:
            prev = self._replace_out(prev, c.line_out, t)
        else:
            nxt = self._replace_in(nxt, c.line_in, t)
        self._link(prev, nxt, t)
        for v in (prev, nxt):
            if self._antiparallel(v):
                self._collapse(v, t)
                return
        self._schedule_edge(prev, t)
        self._schedule_edge(nxt.prev, t)
        self._schedule_vertex(prev, t)
        self._schedule_vertex(nxt, t)

    def _replace_out(self, v: _V, line_out: int, t: float) -> _V:
        """``v`` with its outgoing line changed (a new vertex from time ``t``)."""
        self._kill(v, t)
        nv = self._new(v.at(t), t, v.line_in, line_out)
        self._link(v.prev, nv, t)
        return nv

    def _replace_in(self, v: _V, line_in: int, t: float) -> _V:
        self._kill(v, t)
        nv = self._new(v.at(t), t, line_in, v.line_out)
        self._link(nv, v.next, t)
        return nv

    def _split_event(self, v: _V, line: int, t: float) -> None:
        hit = self._hit_edge(v, line, t, fresh=v.t0 == t)
        if hit is None:
            self._push_next(v)
            return
        a, where = hit
        if where != "in":
            self._meet(v, a if where == "a" else a.next, t)
            return
        b = a.next
        x = v.at(t)
        self.events.append(t)
        prev, nxt = v.prev, v.next
        self._kill(v, t)
        self._two_at(x, t, (prev, b, v.line_in, line), (a, nxt, line, v.line_out))

    def _meet(self, v: _V, u: _V, t: float) -> None:
        """Vertex event: ``v`` runs into vertex ``u``; each of the two rings through the meeting
        point gets one new vertex there."""
        if u is v.next or u is v.prev:
            self._schedule_edge(v if u is v.next else u, t)
            return
        x = v.at(t)
        self.events.append(t)
        vp, vn, up, un = v.prev, v.next, u.prev, u.next
        self._kill(v, t)
        self._kill(u, t)
        self._two_at(x, t, (vp, un, v.line_in, u.line_out), (up, vn, u.line_in, v.line_out))

    def _two_at(self, x: tuple[float, float], t: float, first: tuple, second: tuple) -> None:
        """After a split or vertex event: a new vertex at ``x`` in each of the two rings, each
        given as (vertex before, vertex after, incoming line, outgoing line); a ring left
        with fewer than three vertices is dropped, the new vertices' events scheduled."""
        made = []
        for before, after, line_in, line_out in (first, second):
            w = self._new(x, t, line_in, line_out)
            self._link(before, w, t)
            self._link(w, after, t)
            made.append(w)
        for w in made:
            if not w.alive:
                continue
            if self._ring_len(w, 4) < 3:
                for z in self._ring(w):
                    self._kill(z, t)
                continue
            self._settle(w, t)
            if w.alive:
                self._schedule_edge(w.prev, t)

    def _ring_len(self, v: _V, cap: int) -> int:
        n, u = 1, v.next
        while u is not v and n < cap:
            n += 1
            u = u.next
        return n

    def _ring(self, v: _V) -> list[_V]:
        out, u = [v], v.next
        while u is not v and len(out) < 10**7:
            out.append(u)
            u = u.next
        return out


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


def wavefront_area(sk: Skeleton, d: float) -> MultiPolygon:
    """The offset at distance ``d`` as polygons with holes, from a skeleton's history."""
    rings = sk.wavefront(d)
    polys = [Polygon(r) for r in rings]
    signs = [signed_area(r) for r in rings]
    outers = [p for p, a in zip(polys, signs, strict=True) if a > 0]
    holes = [p for p, a in zip(polys, signs, strict=True) if a < 0]
    # Each hole belongs to the smallest outer ring that holds it whole (islands inside holes
    # inside outers nest, so "holds a point of it" is not enough).
    owner: dict[int, list[Polygon]] = {i: [] for i in range(len(outers))}
    if len(outers) == 1:
        # One outer ring holds every hole; one that did not would make the polygon invalid,
        # which the offset's check refuses (:func:`keeps_distance`).
        owner[0] = holes
        holes = []
    grown: dict[int, BaseGeometry] = {}
    for h in holes:
        best = None
        for i, o in enumerate(outers):
            holds = o.area > h.area and o.contains(h.representative_point())
            if holds and i not in grown:
                grown[i] = o.buffer(1e-9 * math.sqrt(o.area))
            if holds and grown[i].contains(h) and (best is None or
                                                   o.area < outers[best].area):
                best = i
        if best is not None:
            owner[best].append(h)
    out = [Polygon(o.exterior.coords, [h.exterior.coords for h in owner[i]])
           for i, o in enumerate(outers)]
    return MultiPolygon([p for p in out if p.area > 0])


def keeps_distance(result: BaseGeometry, area: BaseGeometry, d: float) -> bool:
    """The safety half of the check, cheap enough to run on every offset: valid, inside the
    area, and every point at least ``d`` from its boundary (relative tolerance 1e-9)."""
    if result.is_empty:
        return True
    if not result.is_valid:
        return False
    x0, y0, x1, y1 = area.bounds
    tol = 1e-9 * max(x1 - x0, y1 - y0, 1.0)
    if not area.buffer(tol).covers(result):
        return False
    return linework_distance(result, area, within=d) >= d - tol - 1e-9 * d


#: Largest shortfall of the distance (fraction of ``d``) that :func:`offset` repairs by
#: eroding its result rather than falling back to the mitre offset.
_REPAIR = 1e-3


def _repaired(result: BaseGeometry, area: BaseGeometry, d: float) -> MultiPolygon | None:
    """The offset eroded by its shortfall when it comes closer than ``d`` to the boundary by
    at most ``_REPAIR * d`` (event points are placed to a tolerance; many events on a
    digitised edge add up). Eroding by ``e`` adds at least ``e`` to every point's distance
    to the boundary (the segment from a point to its nearest boundary point crosses the
    offset's own boundary at least ``e`` from it), so twice the shortfall is safe."""
    if result.is_empty or not result.is_valid:
        return None
    short = d - linework_distance(result, area, within=d)
    if short > _REPAIR * d:
        return None
    fixed = MultiPolygon(polygons_of(result.buffer(-2 * max(short, 0.0) - 1e-9 * d,
                                                   join_style="mitre", mitre_limit=2.0)))
    return fixed if keeps_distance(fixed, area, d) else None


def offset(area: BaseGeometry, d: float, skeleton: Skeleton | None = None,
           bevel: bool = False) -> MultiPolygon:
    """Interior offset of ``area`` by ``d`` (boundary inward and holes outward at once) along
    the straight skeleton: sharp corners kept, no self-intersection; the area may split into
    pieces or vanish.

    ``bevel``: reflex vertices with an edge shorter than ``d`` (detail finer than the offset,
    such as a digitised edge's wiggles) are bevelled, their turn split into pieces of at most
    45 degrees along lines tangent to the round offset's arc. Unbevelled, each keeps a mitre
    that cuts a wedge up to ``d / sin(angle / 2)`` deep into the offset, and a digitised edge
    carries its noise into the offset undamped; bevelled, the offset there lies within 8.2 % of
    ``d`` of the round (Euclidean) offset and still keeps the distance.

    The result is checked before it is returned (valid, inside the area, at least ``d`` from
    its boundary: :func:`keeps_distance`); if the check fails the unlimited-mitre offset is
    returned, which is a subset of the skeleton offset and so still keeps the distance.
    """
    if d <= 0:
        return MultiPolygon(polygons_of(area))
    if skeleton is not None:
        found = _checked(skeleton, area, d)
    else:
        for cull in (True, False):
            found = _checked(straight_skeleton(area, until=d, bevel=d if bevel else 0.0,
                                               cull=cull), area, d)
            if found is not None:
                break
    if found is not None:
        return found
    return MultiPolygon(polygons_of(mitre_offset(area, d)))


#: GEOS's mitre limit where an offset keeps every corner sharp: in effect none.
UNLIMITED_MITRE = 1e4


def mitre_offset(area: BaseGeometry, d: float) -> BaseGeometry:
    """GEOS's interior offset of ``area`` by ``d`` (metres) with every corner mitred: a subset
    of the skeleton offset, so its fallback and the test of an empty one."""
    return area.buffer(-d, join_style="mitre", mitre_limit=UNLIMITED_MITRE)


#: Up to this many vertices GEOS's mitre buffer confirms an empty offset; above it the round
#: offset alone does (GEOS ran out of memory here on the mitre offset of a 20,000-vertex
#: random star, whose unbevelled skeleton offset at 5 m is empty: its mitred notches cut
#: through). An empty offset flies nothing: wrongly empty costs a refusal, never a margin.
MITRE_CONFIRM_VERTICES = 5000


def _lost_event(area: BaseGeometry, d: float) -> bool:
    """Whether an empty skeleton offset of ``area`` at ``d`` lost an event: the unlimited-mitre
    offset, a subset of it, is not empty. The round offset (GEOS's, whose arcs are inscribed
    polygons: a superset of the exact round offset, itself a superset of both) answers where it
    is empty; GEOS's mitre offset decides up to :data:`MITRE_CONFIRM_VERTICES` vertices."""
    if area.buffer(-d).is_empty:
        return False
    if shapely.get_num_coordinates(area) > MITRE_CONFIRM_VERTICES:
        return False
    return not mitre_offset(area, d).is_empty


def _checked(sk: Skeleton, area: BaseGeometry, d: float) -> MultiPolygon | None:
    """The skeleton's offset at ``d`` if it keeps the distance, repaired if it falls short by
    a rounding error, else ``None``."""
    if not sk.ok:
        return None
    result = wavefront_area(sk, d)
    if result.is_empty and _lost_event(area, d):
        return None
    if keeps_distance(result, area, d):
        return result
    return _repaired(result, area, d)


def outward(ring_area: BaseGeometry, d: float, bevel: bool = False) -> MultiPolygon:
    """Outward offset of a polygon (a zone) by ``d`` along the straight skeleton of its
    outside: the interior offset of a large box with the polygon as a hole, box removed
    (``bevel`` as in :func:`offset`)."""
    if d <= 0:
        return MultiPolygon(polygons_of(ring_area))
    convex = _convex_outward(ring_area, d, bevel)
    return convex if convex is not None else _framed_outward(ring_area, d, bevel)


def _framed_outward(ring_area: BaseGeometry, d: float, bevel: bool) -> MultiPolygon:
    """:func:`outward` of any polygon: the interior offset of a frame with it as a hole."""
    x0, y0, x1, y1 = ring_area.bounds
    pad = 4 * d + max(x1 - x0, y1 - y0)
    frame = shapely.box(x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    grown = offset(frame.difference(ring_area), d, bevel=bevel)
    inner = frame.buffer(-d, join_style="mitre").difference(grown)
    return MultiPolygon(polygons_of(inner))


def _convex_outward(area: BaseGeometry, d: float, bevel: bool) -> MultiPolygon | None:
    """The outward offset of a convex polygon without holes whose every corner keeps its mitre
    (see :meth:`_Wavefront._bevels`), else ``None``.

    Outside a convex polygon the wavefront has no events (every edge only lengthens), so its
    skeleton offset is each vertex moved along its bisector to where the two edges' lines,
    each moved ``d`` outward, meet: ``v + d (n1 + n2) / (1 + n1 . n2)`` for the outward unit
    normals ``n1``, ``n2`` of its edges. Zones are mostly buildings and plots: this skips the
    frame, the event queue and the check for each of them."""
    if not isinstance(area, Polygon) or area.interiors or area.is_empty:
        return None
    x0, y0, x1, y1 = area.bounds
    ring, _ = drop_degenerate(as_ring(orient(area, 1.0).exterior.coords),
                              1e-12 * max(x1 - x0, y1 - y0, 1e-9))
    if len(ring) < 3:
        return None
    edge = np.roll(ring, -1, axis=0) - ring
    length = np.hypot(*edge.T)
    normal = np.column_stack([edge[:, 1], -edge[:, 0]]) / length[:, None]  # right of a CCW edge
    n_in, n_out = np.roll(normal, 1, axis=0), normal  # the edges before and after each vertex
    cross = n_in[:, 0] * n_out[:, 1] - n_in[:, 1] * n_out[:, 0]
    dot = np.einsum("ij,ij->i", n_in, n_out)
    if np.any(cross <= 0):
        return None  # a reflex (or straight) vertex: not convex
    turn = np.arctan2(cross, dot)
    shorter = np.minimum(length, np.roll(length, 1))
    if bevel and (np.any(shorter < d) or np.any(turn > _MITRE_TURN)):
        return None
    grown = ring + d * (n_in + n_out) / (1.0 + dot)[:, None]
    return MultiPolygon([Polygon(grown)])
