"""Straight skeleton of a polygon with holes by wavefront propagation, and offsets from it.

Every edge of every ring moves inward at unit speed along its normal (Aichholzer and
Aurenhammer's straight skeleton; the event handling follows Felkel and Obdrzalek, 1998). The
wavefront is a set of rings of *wavefront vertices*, each moving on a straight line at the
velocity ``w`` that keeps both its edges' lines moving at unit speed (``w . n1 = w . n2 = 1``).
Its topology changes at events:

- *edge event*: an edge shrinks to nothing; its two vertices merge into one;
- *split event*: a reflex vertex runs into an edge of the wavefront (of its own ring or
  another: this is how holes join the outer ring); the ring splits or two rings join;
- *vertex event*: several reflex vertices meet at one point; it is a split event whose hit
  point is an edge's end, followed at once by the edge event of the zero-length edge;
- *collapse*: a vertex whose two edges' lines are antiparallel and coincide (a zero-width
  spike, e.g. both sides of a strip meeting) retracts at once.

Events are taken from a priority queue in time order and checked when taken (a candidate
computed earlier may have been overtaken). Topology is decided with tolerances relative to
the region's size; the construction keeps exact vertex birth points and velocities so that any
position is ``p0 + w (t - t0)``.

The result is a :class:`Skeleton`: the history of the wavefront (every vertex's birth, death
and neighbours over time), from which :meth:`Skeleton.wavefront` gives the offset at any
distance without recomputation; its arcs (vertex trajectories) and node times are exposed as
data. :func:`offset` checks its result against the mitre and round offsets (the skeleton
offset lies between them) and falls back to the mitre offset, which is a safe subset, if the
check fails.

Input convention: outer rings counter-clockwise, holes clockwise (interior on the left); the
offset distance is in the rings' units (metres).
"""

from .history import Arc, Skeleton
from .offsets import (
    MITRE_CONFIRM_VERTICES,
    UNLIMITED_MITRE,
    keeps_distance,
    mitre_offset,
    offset,
    outward,
    wavefront_area,
)
from .wavefront import TRIM_DEPTH, straight_skeleton

__all__ = ["MITRE_CONFIRM_VERTICES", "TRIM_DEPTH", "UNLIMITED_MITRE", "Arc", "Skeleton",
           "keeps_distance", "mitre_offset", "offset", "outward", "straight_skeleton",
           "wavefront_area"]
