"""The wavefront's topology changes at its events: vertices merged at an edge event, rings
split or joined at a split event, spikes retracted (:class:`_Topology`, mixed into
:class:`boustro.skeleton.wavefront._Wavefront`)."""

from __future__ import annotations

import math

from .history import _V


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


__all__: list[str] = []
