"""Routing: entry corners and order by dynamic programming, in metres or in seconds (wind)."""

from __future__ import annotations

import numpy as np
import pytest

from boustro.route import _corners, _cost
from boustro.sweep import Zigzag


def _z(*pts) -> Zigzag:
    pts = np.asarray(pts, float)
    return Zigzag(pts, ((tuple(pts[0]), tuple(pts[-1])),), ())


def slow_east(u: np.ndarray) -> np.ndarray:
    """Into a head wind going east: 0.2 s/m east, 0.1 s/m otherwise."""
    return np.where(u[:, 0] > 0.9, 0.2, 0.1)


def test_cost_in_metres_and_seconds():
    d = np.array([[3.0, 4.0], [-10.0, 0.0]])
    assert _cost(d).tolist() == [5.0, 10.0]
    assert _cost(d, slow_east).tolist() == pytest.approx([0.5, 1.0])  # (3,4) is not east


def test_entry_by_time_in_the_wind():
    # One leg of 100 m, flown east or west: the same length, but east takes 20 s and west 10 s.
    east, west = _z((0, 0), (100, 0)), _z((100, 0), (0, 0))
    assert _corners([[east, west]], None, None) == (100.0, [0])
    total, chosen = _corners([[east, west]], None, None, slow_east)
    assert chosen == [1] and total == pytest.approx(10.0)


def test_start_and_end_count_in_the_choice():
    # From home at (-50, 0) and back, by hand. East first: home -> (0, 0) east 50 m (10 s),
    # the leg east 100 m (20 s), (100, 0) -> home west 150 m (15 s): 45 s, 300 m. West first:
    # home -> (100, 0) east 150 m (30 s), the leg west 100 m (10 s), (0, 0) -> home west 50 m
    # (5 s): 45 s, 300 m. A tie either way (a round trip flies as far each way whichever
    # corner it takes): the first option stays.
    east, west = _z((0, 0), (100, 0)), _z((100, 0), (0, 0))
    home = np.array([-50.0, 0.0])
    assert _corners([[east, west]], home, home, slow_east) == (pytest.approx(45.0), [0])
    assert _corners([[east, west]], home, home) == (pytest.approx(300.0), [0])
    # Flown out from (150, 0) with no way back: west first is 5 s (50 m west) + 10 s = 15 s;
    # east first 15 s (150 m west) + 20 s = 35 s.
    start = np.array([150.0, 0.0])
    assert _corners([[east, west]], start, None, slow_east) == (pytest.approx(15.0), [1])
    assert _corners([[east, west]], start, None) == (pytest.approx(150.0), [1])
