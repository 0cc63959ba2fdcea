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

from shapely.geometry import MultiPolygon
from shapely.geometry.base import BaseGeometry
from shapely.ops import unary_union

from . import skeleton
from .geometry import NOISE, as_multipolygon, extent, polygons_of
from .model import Region, Settings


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


def free_space(region: Region, settings: Settings) -> MultiPolygon:
    """Where legs may fly: boundary eroded by the boundary margin, less the dilated zones.

    Result in the region's frame (metres), shrunk by a sub-millimetre tolerance (at least 1.5
    :data:`~boustro.geometry.NOISE`) so touching pieces come apart and the decomposition may
    snap heights within ``NOISE`` and stay inside the true free space; slivers are dropped.
    """
    inside = [z for z in region.zones if z.polygon.intersects(region.outline)]
    margins = {planned_margin(z, settings) for z in inside}
    if margins <= {settings.inner_margin}:
        # One distance everywhere: boundary inward and zones outward at once, one skeleton.
        inner = inward(region.survey_area, settings.inner_margin)
    else:
        inner = inward(region.outline, settings.inner_margin)
        if inside:
            inner = inner.difference(dilated_zones(region, settings, inside))
    outside = [z for z in region.zones if not z.polygon.intersects(region.outline)]
    if outside:  # a zone just beyond the boundary still has its margin
        inner = inner.difference(dilated_zones(region, settings, outside))
    return _clean(inner, region)


def transit_space(region: Region, settings: Settings) -> MultiPolygon:
    """Where a transit may fly: inside the boundary, clear of every zone's margin."""
    space: BaseGeometry = region.outline
    if region.zones:
        space = space.difference(dilated_zones(region, settings))
    return _clean(space, region)


def _clean(geom: BaseGeometry, region: Region) -> MultiPolygon:
    eps = max(1e-7 * extent(region.outline), 1.5 * NOISE)
    geom = skeleton.mitre_offset(geom, eps)
    keep = [p for p in polygons_of(geom) if p.area > (100 * eps) ** 2]
    return as_multipolygon(MultiPolygon(keep)) if keep else MultiPolygon()


__all__ = ["dilated_zones", "free_space", "inward", "outward", "planned_margin", "transit_space"]
