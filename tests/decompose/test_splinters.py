"""Splinters and caps (boustro.decompose.splinters), worked by hand."""

from __future__ import annotations

import numpy as np
from shapely.geometry import box

from boustro.decompose import decompose
from boustro.decompose.splinters import _splinters


def test_a_splinter_beside_a_long_interval_is_not_a_leg():
    # A 2 m piece cut off the row's end by a narrow slot (x = 96..96.5, y >= 12): the row at
    # 15 keeps [0, 96]; the piece [96.5, 98.5] is no leg of its own.
    space = box(0, 0, 98.5, 20).difference(box(96, 12, 96.5, 30))
    d = decompose(space, np.array([5.0, 15.0]), 10.0)
    rows = sorted(r.tolist() for c in d.cells for r in c.rows)
    assert rows == [[5, 0, 98.5], [15, 0, 96]]


def test_splinters_are_judged_row_by_row():
    # Spacing 10. Row 0: [0, 50] and [55, 60] (5 m, 5 m from a long piece: a splinter).
    # Row 1: [62, 64] alone on its row (no splinter: a row's only piece is its leg), though it
    # lies 2 m from row 0's last piece. Row 2: [0, 1] (under a quarter spacing: a splinter)
    # and [30, 31] (also), far apart, and [40, 48] (8 m, 9 m from [30, 31], which is short:
    # not a splinter).
    iv = np.array([[0, 50], [55, 60], [62, 64], [0, 1], [30, 31], [40, 48]], float)
    row_of = np.array([0, 0, 1, 2, 2, 2])
    assert _splinters(iv, row_of, 10.0).tolist() == [False, True, False, True, True, False]
    assert _splinters(np.zeros((0, 2)), np.zeros(0, int), 10.0).tolist() == []
