"""What the decomposition makes: strips between rows (:class:`Strip`), the cells one
zig-zag covers (:class:`SweepCell`) and the whole (:class:`Decomposition`), in the sweep
frame (legs along +x, metres)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import Polygon, box

from ..geometry import polygons_of

#: A leg shorter than this fraction of the spacing is not worth flying.
MIN_LEG = 1e-6
#: A piece of free space that no row meets gets a leg of its own at mid-height, unless it is
#: thinner than this fraction of the spacing: its neighbours' swaths cover such a sliver.
SLIVER = 0.05


@dataclass(frozen=True, eq=False)
class Strip:
    """A connected piece of the free space between two neighbouring rows (or below the first,
    above the last); ``below`` and ``above`` are the ids of the intervals it touches."""

    polygon: Polygon
    below: tuple[int, ...]
    above: tuple[int, ...]
    #: Between rows ``k - 1`` and ``k`` (``k = 0``: below the first row).
    k: int = 0
    #: Whether a strip that touches no interval gets a leg of its own (not when a moved row
    #: covers it, see :func:`_caps`).
    lone: bool = True


@dataclass(frozen=True, eq=False)
class SweepCell:
    """A cell: ``rows`` ``(k, 3)`` as ``(y, x_left, x_right)`` sorted by ``y``, one leg each;
    ``links[i]`` is the piece of free space in which row ``i`` is joined to row ``i + 1``."""

    rows: np.ndarray
    links: tuple[Polygon, ...]

    @property
    def ybot(self) -> float:
        return float(self.rows[0, 0])

    @property
    def ytop(self) -> float:
        return float(self.rows[-1, 0])

    @cached_property
    def polygon(self) -> Polygon:
        """The area the cell's zig-zag sweeps: its links, or a thin box round a single leg."""
        if self.links:
            # Strips tile the free space (no overlaps, shared edges): a coverage union.
            unique = list({id(p): p for p in self.links}.values())
            try:
                merged = shapely.coverage_union_all(unique)
            except shapely.errors.GEOSException:
                merged = shapely.union_all([shapely.make_valid(p) for p in unique])
            parts = polygons_of(merged)
            return max(parts, key=lambda p: p.area) if parts else Polygon()
        y, xl, xr = self.rows[0]
        return box(xl, y, xr, y) if xr > xl else Polygon()


@dataclass(frozen=True, eq=False)
class Decomposition:
    """``raw``: the chains of intervals before merging; ``cells``: after merging, in visiting
    order; ``strips``: every strip, for placing extra legs (see :func:`decompose`)."""

    raw: tuple[SweepCell, ...]
    cells: tuple[SweepCell, ...]
    strips: tuple[Strip, ...]
    #: As :attr:`RowGraph.bridges`.
    bridges: dict = field(default_factory=dict)


__all__ = ["MIN_LEG", "SLIVER", "Decomposition", "Strip", "SweepCell"]
