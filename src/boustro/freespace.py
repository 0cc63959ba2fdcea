"""Free space: the region eroded by the safety margins.

The boundary moves inward by the boundary margin, every zone outward by its own margin (or the
plan's), both with sharp corners kept; what is left is where legs and connections may fly.
The transit space (boundary not eroded, zones dilated) is where a transition between separate
pieces of free space may fly when no path inside the free space joins them.

Offsets are straight-skeleton offsets (:mod:`boustro.skeleton`): sharp corners kept, never
self-intersecting, and larger than a mitred buffer where the wavefront changes topology
(area a mitre would fail to survey). Reflex corners with an edge shorter than the margin
(the wiggles of a digitised boundary), or sharper than 120 degrees, are bevelled toward the
round offset, and teeth narrower than the margin can see are trimmed first
(:mod:`boustro.trim`), so the noise of the input is damped in the free space instead of
carried into it as wedges. When every margin
is the same the whole region is offset at once from one skeleton; otherwise the boundary and
each zone are offset on their own and combined with booleans.
"""

from __future__ import annotations

from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.ops import unary_union

from . import skeleton
from .geometry import (
    NOISE,
    as_multipolygon,
    as_ring,
    extent,
    oriented,
    polygons_of,
    simplified_ring,
)
from .model import Region, Ring, Settings, Zone

#: A ring is simplified within this share of its margin before the offsets (at most
#: :data:`SIMPLIFY` metres), and that copy moved inward (a boundary) or outward (a zone) by
#: how far it strayed, so the spaces built from it lie inside the region's own: a digitised
#: ring's thousands of wiggles cost the offsets, the decomposition and the router nothing
#: more than the margin grown by at most that much.
SIMPLIFY_SHARE = 0.05
SIMPLIFY = 0.25
#: Rings with no more vertices than this are used as they are: they cost little.
SIMPLIFY_FROM = 256
#: A copy is used only with at most this share of its ring's vertices: with more, it would
#: save the offsets little (their bevels add vertices) and cost the margin its deviation.
SIMPLIFY_GAIN = 0.5
#: The transit space (where turnarounds run on and transits fly) is simplified within this
#: (metres): what it loses is room to turn in and to fly round, never a margin.
SIMPLIFY_TRANSIT = 1.0
#: ... and its copy used where it has at most this share of the vertices (it costs no margin).
TRANSIT_GAIN = 0.9


def within_region(region: Region, settings: Settings) -> Region:
    """The region the spaces are built from: every ring of more than :data:`SIMPLIFY_FROM`
    vertices simplified within :data:`SIMPLIFY_SHARE` of its margin (at most
    :data:`SIMPLIFY` metres, :func:`~boustro.geometry.simplified_ring`), a boundary then moved
    inward and a zone outward by the copy's deviation, so that its area lies inside
    ``region``'s and its zones hold ``region``'s zones: the free space and transit space made
    from it keep every margin of the region as given. Rings nothing is dropped from (a clean
    shape's) or too little (:data:`SIMPLIFY_GAIN`), and zones with islands, are kept as they
    are; ``region`` itself when every ring is."""
    changed = False
    boundaries: list[Ring] = []
    for b in region.boundaries:
        copy = _copy(b.coords, simplify_tolerance(settings.inner_margin), grow=False)
        changed |= copy is not None
        boundaries += [b] if copy is None else [
            Ring(oriented(as_ring(p.exterior.coords), ccw=True), b.label)
            for p in polygons_of(copy)]
    zones: list[Zone] = []
    for z in region.zones:
        within = simplify_tolerance(planned_margin(z, settings))
        copy = None if z.islands else _copy(z.ring.coords, within, grow=True)
        changed |= copy is not None
        zones.append(z if copy is None else Zone(
            Ring(oriented(as_ring(copy.exterior.coords), ccw=False), z.ring.label), (),
            z.margin))
    if not changed:
        return region
    return Region(tuple(boundaries), tuple(zones), region.warnings, region.place)


def within_area(area: BaseGeometry, tolerance: float,
                gain: float = SIMPLIFY_GAIN) -> MultiPolygon:
    """``area`` (an airspace, local metres) with its rings simplified as
    :func:`within_region` simplifies a boundary's, within ``tolerance`` metres: its outer
    rings moved inward and its holes outward by their copies' deviations, so that it lies
    inside ``area``."""
    out = []
    for poly in polygons_of(area):
        copy = _copy(as_ring(poly.exterior.coords), tolerance, grow=False, gain=gain)
        holes = [_copy(as_ring(h.coords), tolerance, grow=True, gain=gain)
                 for h in poly.interiors]
        if copy is None and all(h is None for h in holes):
            out.append(poly)
            continue
        part: BaseGeometry = Polygon(poly.exterior) if copy is None else copy
        grown = [Polygon(h) if c is None else c for h, c in zip(poly.interiors, holes,
                                                                 strict=True)]
        out += polygons_of(part.difference(unary_union(grown)) if grown else part)
    return as_multipolygon(MultiPolygon(out))


def simplify_tolerance(margin: float) -> float:
    """How far a ring kept ``margin`` metres from may be simplified (metres)."""
    return min(SIMPLIFY, SIMPLIFY_SHARE * margin)


def _copy(coords, tolerance: float, grow: bool,
          gain: float = SIMPLIFY_GAIN) -> BaseGeometry | None:
    """The simplified copy of the ring ``coords`` (:func:`within_region`), within
    ``tolerance`` when it has over :data:`SIMPLIFY_FROM` vertices: its area moved inward by
    the deviation (inside the ring's area), or with ``grow`` outward, as one polygon, its
    holes filled (a bay the growth closed is zone too, on the safe side), so that it holds the
    ring's area; ``None`` where the copy does not pay."""
    if len(coords) <= SIMPLIFY_FROM:
        return None
    ring, d = simplified_ring(coords, tolerance)
    if d < NOISE or len(ring) > gain * len(coords):
        return None
    if not grow:
        return inward(Polygon(ring), d)
    return Polygon(max(polygons_of(outward(Polygon(ring), d)), key=lambda p: p.area).exterior)


def inward(area: BaseGeometry, d: float) -> BaseGeometry:
    """Every boundary of ``area`` moved ``d`` metres into it (straight skeleton)."""
    if d <= 0:
        return area
    return skeleton.offset(area, d, bevel=True)


def outward(area: BaseGeometry, d: float) -> BaseGeometry:
    """Every boundary of ``area`` moved ``d`` metres out of it (straight skeleton)."""
    if d <= 0:
        return area
    return skeleton.outward(area, d, bevel=True)


def dilated_zones(region: Region, settings: Settings, zones=None) -> BaseGeometry:
    """The union of the zones (``zones``, default all of the region's), each grown by its
    margin and the tracking allowance (:attr:`~boustro.model.Settings.tracking`)."""
    return unary_union(
        [outward(z.polygon, planned_margin(z, settings))
         for z in (region.zones if zones is None else zones)]
    )


def planned_margin(zone, settings: Settings) -> float:
    """How far the plan keeps from ``zone``: its margin (its own, else the settings') and
    the room the autopilot's tracking takes (``settings.tracking``)."""
    return settings.zone_margin(zone) + settings.tracking


def free_space(region: Region, settings: Settings,
               dilated: BaseGeometry | None = None) -> MultiPolygon:
    """Where legs may fly: boundary eroded by the boundary margin, less the dilated zones
    (``dilated``: every zone grown, :func:`dilated_zones`, when computed before).

    Result in the region's frame (metres), shrunk by a sub-millimetre tolerance (at least 1.5
    :data:`~boustro.geometry.NOISE`) so touching pieces come apart and the decomposition may
    snap heights within ``NOISE`` and stay inside the true free space; slivers are dropped.
    """
    inside = [z for z in region.zones if z.polygon.intersects(region.outline)]
    outside = [z for z in region.zones if not z.polygon.intersects(region.outline)]
    margins = {planned_margin(z, settings) for z in inside}
    if margins <= {settings.inner_margin}:
        # One distance everywhere: boundary inward and zones outward at once, one skeleton.
        inner = inward(region.survey_area, settings.inner_margin)
    else:
        inner = inward(region.outline, settings.inner_margin)
        if inside and dilated is not None:  # every zone's, those outside too
            return _clean(inner.difference(dilated), region)
        if inside:
            inner = inner.difference(dilated_zones(region, settings, inside))
    if outside:  # a zone just beyond the boundary still has its margin
        inner = inner.difference(dilated_zones(region, settings, outside))
    return _clean(inner, region)


def transit_space(region: Region, settings: Settings,
                  dilated: BaseGeometry | None = None) -> MultiPolygon:
    """Where a transit may fly: inside the boundary, clear of every zone's margin
    (``dilated``: every zone grown, when computed before)."""
    space: BaseGeometry = region.outline
    if region.zones:
        space = space.difference(dilated if dilated is not None
                                 else dilated_zones(region, settings))
    return _clean(space, region)


def _clean(geom: BaseGeometry, region: Region) -> MultiPolygon:
    eps = max(1e-7 * extent(region.outline), 1.5 * NOISE)
    geom = skeleton.mitre_offset(geom, eps)
    keep = [p for p in polygons_of(geom) if p.area > (100 * eps) ** 2]
    return as_multipolygon(MultiPolygon(keep)) if keep else MultiPolygon()


__all__ = [
    "SIMPLIFY",
    "SIMPLIFY_FROM",
    "SIMPLIFY_GAIN",
    "SIMPLIFY_SHARE",
    "SIMPLIFY_TRANSIT",
    "TRANSIT_GAIN",
    "dilated_zones",
    "free_space",
    "inward",
    "outward",
    "planned_margin",
    "simplify_tolerance",
    "transit_space",
    "within_area",
    "within_region",
]
