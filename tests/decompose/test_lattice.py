"""The leg lattice (boustro.decompose.lattice), worked by hand."""

from __future__ import annotations

import pytest
from shapely.geometry import Polygon, box

from boustro.decompose import lattice


def test_lattice_centres_the_rows_and_counts_a_hair_as_nothing():
    # Height 112, spacing 10: 12 rows, 4 m of slack split on both sides.
    ys = lattice(box(0, 0, 50, 112), 10.0, 0.01)
    assert ys.tolist() == pytest.approx([1 + 10 * k for k in range(12)])
    ys = lattice(box(0, 0, 50, 110.005), 10.0, 0.01)
    assert len(ys) == 11


def test_lattice_drops_a_row_for_wiggle_tips():
    # A 400 x 80 field with 20 teeth 0.3 m tall along its top (80.3 m in all, so 9 rows by
    # height): 8 rows of 10 m reach 80; the teeth (20 x 20 x 0.3 / 2 = 60 m2, 0.19 % of the
    # area, under the 0.25 % allowed) are left to the swaths.
    top = [(400 - 20 * i - dx, 80 + h) for i in range(20) for dx, h in ((0, 0), (10, 0.3))]
    space = Polygon([(0, 0), (400, 0), *top, (0, 80)])
    assert len(lattice(space, 10.0, 0.01)) == 8
