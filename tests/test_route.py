"""Routing: entry corners and order by dynamic programming, in metres or in seconds (wind)."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import MultiPolygon, Polygon, box

from boustro.decompose import SweepCell
from boustro.model import PieceKind
from boustro.paths import Router
from boustro.route import HopKind, _corners, _cost, cost_bound, route
from boustro.sweep import Zigzag, connect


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


def _cells(space: Polygon, *cells) -> list:
    """``connect`` of cells given as rows ``(y, x_left, x_right)``, in ``space``."""
    sweep = [SweepCell(np.asarray(rows, float), tuple(space for _ in range(len(rows) - 1)))
             for rows in cells]
    return connect(sweep, Router(MultiPolygon([space])))


def test_bound_is_the_route_where_every_hop_is_straight():
    # Two cells of one leg each in a 100 x 20 box: legs (0..40, 10) and (60..100, 10). By
    # hand the best is both legs flown east with the 20 m hop between them straight: 100 m.
    space = box(0, 0, 100, 20)
    legs = _cells(space, [[10, 0, 40]], [[10, 60, 100]])
    rt = route(legs, Router(MultiPolygon([space])))
    assert rt.cost == pytest.approx(100.0)
    assert cost_bound(legs) == pytest.approx(100.0)
    # A route that cannot beat 99 m is not routed at all.
    assert route(legs, Router(MultiPolygon([space])), bound=99.0).cost == np.inf
    assert route(legs, Router(MultiPolygon([space])), bound=100.5).cost == pytest.approx(100.0)


def test_bound_is_below_the_route_round_a_wall():
    # A wall 2 m thick from x = 49 to 51, up to y = 15, between the legs at y = 5: the hop
    # from (40, 5) to (60, 5) goes over the wall's top corners (49, 15) and (51, 15),
    # 2 sqrt(9^2 + 10^2) + 2 m, where the bound takes the straight 20 m. Bound: 100 m.
    space = Polygon([(0, 0), (49, 0), (49, 15), (51, 15), (51, 0), (100, 0), (100, 20),
                     (0, 20)])
    legs = _cells(space, [[5, 0, 40]], [[5, 60, 100]])
    rt = route(legs, Router(MultiPolygon([space])))
    hop = 2 * np.hypot(9, 10) + 2  # round the wall's two top corners, (49, 15) and (51, 15)
    assert rt.cost == pytest.approx(80 + hop)
    assert cost_bound(legs) == pytest.approx(100.0) and cost_bound(legs) < rt.cost
    (h,) = rt.hops  # inside the free space: a transition, written as the piece kind
    assert h.kind == HopKind.TRANSITION == PieceKind.TRANSITION == "transition"
    assert np.round(h.coords, 9).tolist() == [[40, 5], [49, 15], [51, 15], [60, 5]]
