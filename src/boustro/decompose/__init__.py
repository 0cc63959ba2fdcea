"""Boustrophedon decomposition on the leg lattice, in the sweep frame (legs horizontal).

The legs lie on horizontal *rows* ``y0 + (k + 1/2) d``. Each row meets the free space in
*intervals* (the longest legs it allows), and between two neighbouring rows the free space
falls into *strips*: the connected pieces of the free space between the two heights. A strip
touched by one interval below and one above, each touching no other strip on that side, joins
the two: the zig-zag can go from one leg to the next inside it. Cells are the chains of
intervals joined that way; a cell ends only where the topology *seen by the rows* changes (a
strip touching two intervals: a split or a merge, as in Choset's boustrophedon cellular
decomposition, or none: the end of a piece). An event whose effect lies between two rows (a
wiggle of a digitised boundary, a pond thinner than the spacing) creates no cell, no leg break
and no connection.

The cells form an adjacency graph (a cell's top interval and another's bottom interval touch a
common strip); a depth-first search orders them so that consecutive cells are neighbours where
possible, and a cell stacked on the one before it is merged into it, the strip between them
joining the two legs.

Intervals are those of the closed free space: on a row exactly at a flat edge of a zone's
margin the leg runs along the edge (the union of the intervals just above and just below).
Input rings follow the library convention (outer counter-clockwise, holes clockwise); units
are metres.
"""

from __future__ import annotations

from .cells import MIN_LEG, SLIVER, Decomposition, Strip, SweepCell
from .intervals import band, row_intervals, row_widths
from .lattice import TIP_WIDTH, intervals_at, lattice, snap_heights, swath_cover
from .order import decompose
from .rows import RowGraph, row_graphs, rows_of
from .settle import BRIDGE, SETTLE, SHALLOWER, settled_or_bridged
from .splinters import CAP_LOSS, SPLINTER

__all__ = ["BRIDGE", "CAP_LOSS", "MIN_LEG", "SETTLE", "SHALLOWER", "SLIVER", "SPLINTER",
           "TIP_WIDTH", "Decomposition", "RowGraph", "Strip", "SweepCell", "band", "decompose",
           "intervals_at", "lattice", "row_graphs", "row_intervals", "row_widths", "rows_of",
           "settled_or_bridged", "snap_heights", "swath_cover"]
