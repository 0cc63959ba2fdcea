"""The wavefront's event scheduling (boustro.skeleton.scheduler), worked by hand: when each edge
collapses, and when a reflex vertex reaches each line."""

from __future__ import annotations

import heapq

import numpy as np
import pytest

from boustro.skeleton.scheduler import _EDGE, _SPLIT
from boustro.skeleton.wavefront import _Wavefront


def ccw(*pts) -> np.ndarray:
    return np.array(pts, float)


def test_a_rectangles_short_edges_collapse_first_and_it_has_no_split_event():
    """A 20 x 10 rectangle: every corner moves at (+-1, +-1), so a 10 m edge shrinks at 2 m
    per metre of offset and collapses at t = 5, the 20 m ones would at t = 10; a convex ring
    has no reflex vertex and no split event."""
    wf = _Wavefront([ccw((0, 0), (20, 0), (20, 10), (0, 10))], 20.0)
    events = sorted(wf.queue)
    assert all(kind == _EDGE for _, kind, *_ in events)
    times = sorted(t for t, *_ in events)
    assert times == pytest.approx([5.0, 5.0, 10.0, 10.0])
    assert heapq.nsmallest(1, wf.queue)[0][0] == pytest.approx(5.0)


def test_a_reflex_vertex_reaches_each_line_when_worked_by_hand():
    """An L: a bottom arm 1 m tall, a left arm 2 m wide. Its reflex corner (2, 1) moves at
    (-1, -1) (both its edges' lines at unit speed). The bottom line y = t meets it where
    1 - t = t, at t = 0.5; the left line x = t where 2 - t = t, at t = 1; its own two lines
    never; and its first split event is the earlier, 0.5."""
    ring = ccw((0, 0), (6, 0), (6, 1), (2, 1), (2, 6), (0, 6))
    wf = _Wavefront([ring], 6.0)
    v = next(v for v in wf.verts if v.p0 == (2.0, 1.0))
    assert v.w == pytest.approx((-1.0, -1.0))
    dt = wf._hit_times(np.array([v.p0]), np.array([v.w]), 0.0,
                       (np.array([v.line_in]), np.array([v.line_out])))[0]
    normals = np.array(wf.normals)
    bottom = int(np.flatnonzero(np.all(np.isclose(normals, (0, 1)), axis=1))[0])
    left = int(np.flatnonzero(np.all(np.isclose(normals, (1, 0)), axis=1))[0])
    assert dt[bottom] == pytest.approx(0.5) and dt[left] == pytest.approx(1.0)
    assert np.isinf(dt[v.line_in]) and np.isinf(dt[v.line_out])
    splits = [(t, j) for t, kind, i, j, _ in wf.queue if kind == _SPLIT and i == v.id]
    assert min(splits)[0] == pytest.approx(0.5)
