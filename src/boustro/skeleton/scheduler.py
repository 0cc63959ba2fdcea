"""When each wavefront edge collapses and where each reflex vertex will hit a line, earliest
first: the event scheduling of the wavefront (:class:`_Scheduler`, mixed into
:class:`boustro.skeleton.wavefront._Wavefront`)."""

from __future__ import annotations

import heapq
import math

import numpy as np
import shapely

from .history import _V

_EDGE, _SPLIT = 0, 1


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


__all__: list[str] = []
