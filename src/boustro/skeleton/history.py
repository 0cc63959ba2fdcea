r"""The straight skeleton as the wavefront's history: the wavefront's vertices as the event
loop moves them (:class:`_V`), and what it leaves (:class:`Skeleton`, its :class:`Arc`\ s),
from which the offset at any distance is read without recomputing."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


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


__all__ = ["Arc", "Skeleton"]
