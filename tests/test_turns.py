"""Fixed-wing turns (turns.py): Dubins paths on cases worked by hand."""

from __future__ import annotations

import math

import pytest

from boustro.turns import dubins_paths
from conftest import tightest_radius


def test_dubins_turns_worked_by_hand():
    # Straight ahead 100 m: the shortest word is the straight line.
    length, pts = dubins_paths((0, 0), 0.0, (100, 0), 0.0, 25)[0]
    assert length == pytest.approx(100)
    # Reverse onto a line two radii to the left: a half circle, pi r.
    length, pts = dubins_paths((0, 0), 0.0, (0, 50), math.pi, 25)[0]
    assert length == pytest.approx(math.pi * 25)
    assert pts[-1] == pytest.approx([0, 50])
    assert tightest_radius(pts) == pytest.approx(25)
    # Lines 10 m apart (under two radii): still no turn tighter than the radius.
    for _, pts in dubins_paths((0, 0), 0.0, (0, 10), math.pi, 25):
        assert tightest_radius(pts) >= 25 * (1 - 1e-9)
        assert pts[0] == pytest.approx([0, 0]) and pts[-1] == pytest.approx([0, 10])


def test_a_fixed_wings_arc_counts_as_one_turn():
    """An arc drawn as flown (many vertices turning the same way) is one turn; a multirotor's
    corners each count."""
    import boustro

    r = boustro.region_from_polygon([(0, 0), (400, 0), (400, 200), (0, 200)])
    s = boustro.Settings(spacing=20, margin=5, angle=90)
    fw = boustro.plan(r, s, turn_radius=25.0, turnaround=30.0)
    vertices = sum(len(p) for p in fw.parts)
    assert fw.turns < vertices / 4
    # Each leg ends in a turn (or two, an omega or an alternate line): about the legs' count.
    assert len(fw.legs) - 1 <= fw.turns <= 4 * len(fw.legs)
    mr = boustro.plan(r, s)  # each U-turn between legs is two corners, each counted
    assert mr.turns >= 2 * (len(mr.legs) - 1)
