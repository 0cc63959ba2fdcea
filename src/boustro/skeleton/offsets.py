"""Offsets read from a skeleton (:func:`wavefront_area`), checked against the mitre and round
offsets that bound them (:func:`offset`, :func:`keeps_distance`), and a zone grown outward
(:func:`outward`)."""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

from ..geometry import as_ring, drop_degenerate, linework_distance, polygons_of, signed_area
from .history import Skeleton
from .scheduler import _MITRE_TURN
from .wavefront import straight_skeleton


def wavefront_area(sk: Skeleton, d: float) -> MultiPolygon:
    """The offset at distance ``d`` as polygons with holes, from a skeleton's history."""
    rings = sk.wavefront(d)
    polys = [Polygon(r) for r in rings]
    signs = [signed_area(r) for r in rings]
    outers = [p for p, a in zip(polys, signs, strict=True) if a > 0]
    holes = [p for p, a in zip(polys, signs, strict=True) if a < 0]
    # Each hole belongs to the smallest outer ring that holds it whole (islands inside holes
    # inside outers nest, so "holds a point of it" is not enough).
    owner: dict[int, list[Polygon]] = {i: [] for i in range(len(outers))}
    if len(outers) == 1:
        # One outer ring holds every hole; one that did not would make the polygon invalid,
        # which the offset's check refuses (:func:`keeps_distance`).
        owner[0] = holes
        holes = []
    grown: dict[int, BaseGeometry] = {}
    for h in holes:
        best = None
        for i, o in enumerate(outers):
            holds = o.area > h.area and o.contains(h.representative_point())
            if holds and i not in grown:
                grown[i] = o.buffer(1e-9 * math.sqrt(o.area))
            if holds and grown[i].contains(h) and (best is None or
                                                   o.area < outers[best].area):
                best = i
        if best is not None:
            owner[best].append(h)
    out = [Polygon(o.exterior.coords, [h.exterior.coords for h in owner[i]])
           for i, o in enumerate(outers)]
    return MultiPolygon([p for p in out if p.area > 0])


def keeps_distance(result: BaseGeometry, area: BaseGeometry, d: float) -> bool:
    """The safety half of the check, cheap enough to run on every offset: valid, inside the
    area, and every point at least ``d`` from its boundary (relative tolerance 1e-9)."""
    if result.is_empty:
        return True
    if not result.is_valid:
        return False
    x0, y0, x1, y1 = area.bounds
    tol = 1e-9 * max(x1 - x0, y1 - y0, 1.0)
    if not area.buffer(tol).covers(result):
        return False
    return linework_distance(result, area, within=d) >= d - tol - 1e-9 * d


#: Largest shortfall of the distance (fraction of ``d``) that :func:`offset` repairs by
#: eroding its result rather than falling back to the mitre offset.
_REPAIR = 1e-3


def _repaired(result: BaseGeometry, area: BaseGeometry, d: float) -> MultiPolygon | None:
    """The offset eroded by its shortfall when it comes closer than ``d`` to the boundary by
    at most ``_REPAIR * d`` (event points are placed to a tolerance; many events on a
    digitised edge add up). Eroding by ``e`` adds at least ``e`` to every point's distance
    to the boundary (the segment from a point to its nearest boundary point crosses the
    offset's own boundary at least ``e`` from it), so twice the shortfall is safe."""
    if result.is_empty or not result.is_valid:
        return None
    short = d - linework_distance(result, area, within=d)
    if short > _REPAIR * d:
        return None
    fixed = MultiPolygon(polygons_of(result.buffer(-2 * max(short, 0.0) - 1e-9 * d,
                                                   join_style="mitre", mitre_limit=2.0)))
    return fixed if keeps_distance(fixed, area, d) else None


def offset(area: BaseGeometry, d: float, skeleton: Skeleton | None = None,
           bevel: bool = False) -> MultiPolygon:
    """Interior offset of ``area`` by ``d`` (boundary inward and holes outward at once) along
    the straight skeleton: sharp corners kept, no self-intersection; the area may split into
    pieces or vanish.

    ``bevel``: reflex vertices with an edge shorter than ``d`` (detail finer than the offset,
    such as a digitised edge's wiggles) are bevelled, their turn split into pieces of at most
    45 degrees along lines tangent to the round offset's arc. Unbevelled, each keeps a mitre
    that cuts a wedge up to ``d / sin(angle / 2)`` deep into the offset, and a digitised edge
    carries its noise into the offset undamped; bevelled, the offset there lies within 8.2 % of
    ``d`` of the round (Euclidean) offset and still keeps the distance.

    The result is checked before it is returned (valid, inside the area, at least ``d`` from
    its boundary: :func:`keeps_distance`); if the check fails the unlimited-mitre offset is
    returned, which is a subset of the skeleton offset and so still keeps the distance.

    Parameters
    ----------
    area : shapely geometry
        Polygons with holes, metres.
    d : float
        The offset distance, metres.
    skeleton : Skeleton, optional
        One computed before (:func:`straight_skeleton`) to read the offset off.
    bevel : bool
        Bevel the reflex vertices with edges shorter than ``d``.

    Returns
    -------
    MultiPolygon
        Every point at least ``d`` from the area's boundary, corners kept sharp.

    Examples
    --------
    An L with arms 10 m wide, 3 m in: the arms 4 m wide, the inner corner still square.

    >>> from shapely.geometry import Polygon
    >>> L = Polygon([(0, 0), (20, 0), (20, 10), (10, 10), (10, 30), (0, 30)])
    >>> inner = offset(L, 3.0)
    >>> inner.area, (7.0, 7.0) in inner.geoms[0].exterior.coords
    (136.0, True)
    """
    if d <= 0:
        return MultiPolygon(polygons_of(area))
    if skeleton is not None:
        found = _checked(skeleton, area, d)
    else:
        for cull in (True, False):
            found = _checked(straight_skeleton(area, until=d, bevel=d if bevel else 0.0,
                                               cull=cull), area, d)
            if found is not None:
                break
    if found is not None:
        return found
    return MultiPolygon(polygons_of(mitre_offset(area, d)))


#: GEOS's mitre limit where an offset keeps every corner sharp: in effect none.
UNLIMITED_MITRE = 1e4


def mitre_offset(area: BaseGeometry, d: float) -> BaseGeometry:
    """GEOS's interior offset of ``area`` by ``d`` (metres) with every corner mitred: a subset
    of the skeleton offset, so its fallback and the test of an empty one."""
    return area.buffer(-d, join_style="mitre", mitre_limit=UNLIMITED_MITRE)


#: Up to this many vertices GEOS's mitre buffer confirms an empty offset; above it the round
#: offset alone does (GEOS ran out of memory here on the mitre offset of a 20,000-vertex
#: random star, whose unbevelled skeleton offset at 5 m is empty: its mitred notches cut
#: through). An empty offset flies nothing: wrongly empty costs a refusal, never a margin.
MITRE_CONFIRM_VERTICES = 5000


def _lost_event(area: BaseGeometry, d: float) -> bool:
    """Whether an empty skeleton offset of ``area`` at ``d`` lost an event: the unlimited-mitre
    offset, a subset of it, is not empty. The round offset (GEOS's, whose arcs are inscribed
    polygons: a superset of the exact round offset, itself a superset of both) answers where it
    is empty; GEOS's mitre offset decides up to :data:`MITRE_CONFIRM_VERTICES` vertices."""
    if area.buffer(-d).is_empty:
        return False
    if shapely.get_num_coordinates(area) > MITRE_CONFIRM_VERTICES:
        return False
    return not mitre_offset(area, d).is_empty


def _checked(sk: Skeleton, area: BaseGeometry, d: float) -> MultiPolygon | None:
    """The skeleton's offset at ``d`` if it keeps the distance, repaired if it falls short by
    a rounding error, else ``None``."""
    if not sk.ok:
        return None
    result = wavefront_area(sk, d)
    if result.is_empty and _lost_event(area, d):
        return None
    if keeps_distance(result, area, d):
        return result
    return _repaired(result, area, d)


def outward(ring_area: BaseGeometry, d: float, bevel: bool = False) -> MultiPolygon:
    """Outward offset of a polygon (a zone) by ``d`` along the straight skeleton of its
    outside: the interior offset of a large box with the polygon as a hole, box removed
    (``bevel`` as in :func:`offset`)."""
    if d <= 0:
        return MultiPolygon(polygons_of(ring_area))
    convex = _convex_outward(ring_area, d, bevel)
    return convex if convex is not None else _framed_outward(ring_area, d, bevel)


def _framed_outward(ring_area: BaseGeometry, d: float, bevel: bool) -> MultiPolygon:
    """:func:`outward` of any polygon: the interior offset of a frame with it as a hole."""
    x0, y0, x1, y1 = ring_area.bounds
    pad = 4 * d + max(x1 - x0, y1 - y0)
    frame = shapely.box(x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    grown = offset(frame.difference(ring_area), d, bevel=bevel)
    inner = frame.buffer(-d, join_style="mitre").difference(grown)
    return MultiPolygon(polygons_of(inner))


def _convex_outward(area: BaseGeometry, d: float, bevel: bool) -> MultiPolygon | None:
    """The outward offset of a convex polygon without holes whose every corner keeps its mitre
    (see :meth:`_Wavefront._bevels`), else ``None``.

    Outside a convex polygon the wavefront has no events (every edge only lengthens), so its
    skeleton offset is each vertex moved along its bisector to where the two edges' lines,
    each moved ``d`` outward, meet: ``v + d (n1 + n2) / (1 + n1 . n2)`` for the outward unit
    normals ``n1``, ``n2`` of its edges. Zones are mostly buildings and plots: this skips the
    frame, the event queue and the check for each of them."""
    if not isinstance(area, Polygon) or area.interiors or area.is_empty:
        return None
    x0, y0, x1, y1 = area.bounds
    ring, _ = drop_degenerate(as_ring(orient(area, 1.0).exterior.coords),
                              1e-12 * max(x1 - x0, y1 - y0, 1e-9))
    if len(ring) < 3:
        return None
    edge = np.roll(ring, -1, axis=0) - ring
    length = np.hypot(*edge.T)
    normal = np.column_stack([edge[:, 1], -edge[:, 0]]) / length[:, None]  # right of a CCW edge
    n_in, n_out = np.roll(normal, 1, axis=0), normal  # the edges before and after each vertex
    cross = n_in[:, 0] * n_out[:, 1] - n_in[:, 1] * n_out[:, 0]
    dot = np.einsum("ij,ij->i", n_in, n_out)
    if np.any(cross <= 0):
        return None  # a reflex (or straight) vertex: not convex
    turn = np.arctan2(cross, dot)
    shorter = np.minimum(length, np.roll(length, 1))
    if bevel and (np.any(shorter < d) or np.any(turn > _MITRE_TURN)):
        return None
    grown = ring + d * (n_in + n_out) / (1.0 + dot)[:, None]
    return MultiPolygon([Polygon(grown)])


__all__ = ["MITRE_CONFIRM_VERTICES", "UNLIMITED_MITRE", "keeps_distance", "mitre_offset",
           "offset", "outward", "wavefront_area"]
