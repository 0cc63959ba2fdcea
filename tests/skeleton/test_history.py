"""The skeleton as the wavefront's history (boustro.skeleton.history): arcs and node times, and the
wavefront read back at any distance from a history written by hand."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import box

from boustro.skeleton import (
    straight_skeleton,
    wavefront_area,
)


def test_arcs_and_node_times_are_exposed():
    sk = straight_skeleton(box(0, 0, 20, 10))
    arcs = sk.arcs
    assert len(arcs) >= 4
    corner = next(a for a in arcs if a.start == (0.0, 0.0))
    assert corner.end == pytest.approx((5.0, 5.0)) and corner.t_end == pytest.approx(5.0)


def test_the_wavefront_is_read_back_from_a_history_written_by_hand():
    """A 2 x 2 square's history: its four corners born at t = 0 move at (1, 1), (-1, 1),
    (-1, -1), (1, -1) and die together at the centre at t = 1, each followed by the next
    counter-clockwise. At t = 0.25 the wavefront is the square from 0.25 to 1.75 (its area
    1.5^2), at 1 it is gone; each arc runs from a corner to (1, 1)."""
    from boustro.skeleton import Skeleton

    p0 = np.array([(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)])
    w = np.array([(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)])
    links = [(0.0, i, (i + 1) % 4) for i in range(4)]
    sk = Skeleton(p0, w, np.zeros(4), np.ones(4), links, [1.0, 1.0])
    (ring,) = sk.wavefront(0.25)
    assert np.allclose(ring, [(0.25, 0.25), (1.75, 0.25), (1.75, 1.75), (0.25, 1.75)])
    assert wavefront_area(sk, 0.25).area == pytest.approx(1.5 ** 2)
    assert sk.wavefront(1.0) == []
    assert all(a.end == pytest.approx((1.0, 1.0)) and a.t_end == 1.0 for a in sk.arcs)
    assert sk.node_times.tolist() == [1.0]
