"""What the decomposition makes (boustro.decompose.cells): a cell's extent and the area its
zig-zag sweeps, worked by hand."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import box

from boustro.decompose import SweepCell


def test_a_cell_sweeps_its_links_and_a_lone_leg_a_line():
    """Two rows at 5 and 15 from x = 0 to 100 joined by the strip between them (a 100 x 10
    box) sweep that box; a cell of one leg sweeps its line (a zero-area box)."""
    strip = box(0, 5, 100, 15)
    cell = SweepCell(np.array([[5.0, 0, 100], [15.0, 0, 100]]), (strip,))
    assert (cell.ybot, cell.ytop) == (5.0, 15.0)
    assert cell.polygon.symmetric_difference(strip).area == pytest.approx(0.0)
    lone = SweepCell(np.array([[7.0, 10, 30]]), ())
    assert lone.polygon.bounds == (10.0, 7.0, 30.0, 7.0) and lone.polygon.area == 0.0
