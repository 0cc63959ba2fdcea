"""The whole flight: from the launch point (home) to the survey and back, inside the airspace,
clear of every zone's margin; where the survey starts; and where a straight return to launch
would cross a zone.

Geometry in local metres (the planning frame). The *airspace* is where the aircraft may fly
at all: given, or by default the field's outline when home lies in it, else the outline and
the convex hull of the outline and home (the smallest convex area holding both). The *home
space* is the airspace less every zone grown by its margin (zones outside the field count
too): the home transits are shortest paths inside it (the planner computes it once per
airspace, :meth:`boustro.planner.Spaces.clear`).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point
from shapely.geometry.base import BaseGeometry

from .errors import InfeasiblePlan, InvalidSettings
from .freespace import simplify_tolerance, within_area
from .geometry import CHECK_TOL, as_multipolygon, polygons_of, polyline_length
from .model import FINISHES, Launch, Region, Settings

#: Compass directions ``--entry`` takes, as unit vectors (x east, y north).
ENTRIES = {name: (math.sin(math.radians(b)), math.cos(math.radians(b))) for name, b in (
    ("N", 0), ("NE", 45), ("E", 90), ("SE", 135), ("S", 180), ("SW", 225), ("W", 270),
    ("NW", 315))}
#: Farthest a launch point may be from the field (metres): farther is a coordinate mistake.
MAX_HOME_DISTANCE = 10_000.0
#: Above this many vertices an airspace is simplified before its fence is grown from it.
FENCE_VERTICES = 2000
#: Path samples per metre at most, and at least, for the straight-RTL share.
RTL_STEP = 1.0
RTL_MAX_SAMPLES = 20_000


def launch_for(region: Region, settings: Settings, home: tuple[float, float],
               airspace: BaseGeometry | None = None, finish: str = "land") -> Launch:
    """The launch of a survey of ``region`` from ``home`` (local metres), checked: home inside
    the airspace and clear of every zone's margin, the field inside the airspace.

    A given ``airspace`` is the inclusion fence, never flown outside: the aircraft flies in it
    shrunk by ``settings.fence_margin``, which must hold home. By default the airspace is
    the field's outline, with the convex hull of outline and home when home is outside it.

    Parameters
    ----------
    region : Region
        The field, local metres.
    settings : Settings
        Its margins (the fence margin among them).
    home : tuple of float
        The launch point, local metres.
    airspace : shapely geometry, optional
        Where the aircraft may fly (local metres); default as above.
    finish : {"land", "rtl"}
        Land at home, or return to launch.

    Returns
    -------
    Launch

    Raises
    ------
    InvalidSettings
        Home not finite, in a zone's margin, or outside the airspace (``home``), or an
        airspace that does not hold the field (``airspace``).

    Examples
    --------
    From 20 m west of the field's south-west corner, to there and back:

    >>> import boustro
    >>> field = boustro.region_from_polygon([(0, 0), (200, 0), (200, 120), (0, 120)])
    >>> s = boustro.Settings(spacing=20, margin=5, angle=90)
    >>> p = boustro.plan(field, s, launch=launch_for(field, s, (-20.0, 0.0)))
    >>> p.parts[0][0].tolist(), p.parts[0][-1].tolist()
    ([-20.0, 0.0], [-20.0, 0.0])
    """
    x, y = (float(v) for v in home)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InvalidSettings("home", f"must be two finite coordinates, got {home!r}")
    pt = Point(x, y)
    outline = region.outline
    far = float(outline.distance(pt))
    if far > MAX_HOME_DISTANCE:
        raise InvalidSettings("home", f"the launch point is {far / 1000:,.1f} km from the "
                              "field; give it in the input's CRS (lon,lat for lon/lat input, "
                              "metres for local or projected)")
    if airspace is None:
        space = outline if outline.buffer(CHECK_TOL).covers(pt) else shapely.union_all(
            [outline, shapely.convex_hull(shapely.union_all([outline, pt]))])
    else:
        space = airspace
        if not space.buffer(CHECK_TOL).covers(pt):
            raise InvalidSettings("home", "the launch point lies outside the airspace")
        if outline.difference(space.buffer(CHECK_TOL)).area > 1e-6 * outline.area:
            raise InvalidSettings("airspace", "the airspace must hold the whole field")
        fence, m = as_multipolygon(space), settings.fence_margin
        space = as_multipolygon(space.buffer(-m, join_style="mitre")) if m > 0 else fence
        edge = float(fence.boundary.distance(pt))
        if not space.buffer(CHECK_TOL).covers(pt):
            raise InvalidSettings("home", f"the launch point is {edge:.1f} m from the "
                                  f"airspace's edge, inside the fence margin ({m:g} m): take "
                                  "off farther in, or give a larger airspace")
    for z in region.zones:
        m = settings.zone_margin(z)
        d = float(z.polygon.distance(pt))
        if d < m - CHECK_TOL:
            where = "inside" if d == 0 else f"{d:.1f} m from"
            raise InvalidSettings("home", f"the launch point is {where} exclusion zone "
                                  f"{z.ring.label} (margin {m:g} m): take off elsewhere")
    return Launch((x, y), as_multipolygon(space), finish, airspace is not None,
                  fence if airspace is not None else None)


def fence_for(outline: MultiPolygon, launch: Launch | None, airspace: MultiPolygon | None,
              margin: float) -> MultiPolygon:
    """The inclusion fence of a flight that stays in ``airspace`` (else the field's
    ``outline``): a given airspace itself (``launch.fence``; the flight keeps ``margin``
    inside it), else the airspace grown by ``margin`` (mitred: its edges parallel to the
    airspace's, as many vertices; one of over :data:`FENCE_VERTICES` simplified first), so
    that the flight keeps that room from the fence."""
    if launch is not None and launch.fence is not None:
        return launch.fence
    allowed = outline if airspace is None else airspace
    if margin <= 0:
        return as_multipolygon(allowed)
    grow = margin
    if shapely.get_num_coordinates(allowed) > FENCE_VERTICES:
        # A digitised airspace: GEOS grows tens of thousands of wiggles slowly, and an
        # autopilot's fence holds far fewer points. Simplified within a quarter of the
        # margin and grown by that much more, the fence still holds the margin's room.
        allowed = shapely.simplify(allowed, margin / 4)
        grow = margin + margin / 4
    return as_multipolygon(allowed.buffer(grow, join_style="mitre", mitre_limit=2.0))


def home_space(airspace: BaseGeometry, dilated: BaseGeometry, free: BaseGeometry,
               margin: float = 0.0) -> MultiPolygon:
    """Where home transits (and a fixed-wing's turns) fly: ``airspace`` less the zones grown
    by their margins (``dilated``), with the free space added (it is offset from one
    skeleton, the zones one by one: their edges may differ by a rounding). The airspace is
    first simplified inside itself as a boundary kept ``margin`` metres from is
    (:func:`~boustro.freespace.within_area`): a digitised field's outline is its airspace."""
    inside = within_area(airspace, simplify_tolerance(margin))
    if dilated.is_empty:
        return inside
    return as_multipolygon(inside.difference(dilated).union(free))


def entry_target(free: BaseGeometry, entry: str) -> np.ndarray | None:
    """The point of the free space farthest in the compass direction ``entry`` (local metres),
    or ``None`` for ``"auto"``."""
    if entry == "auto":
        return None
    if entry not in ENTRIES:
        raise InvalidSettings("entry", f"must be auto or one of {', '.join(ENTRIES)}, got "
                              f"{entry!r}")
    u = np.array(ENTRIES[entry])
    pts = shapely.get_coordinates(free)
    return pts[int(np.argmax(pts @ u))]


def rtl_share(parts: tuple[np.ndarray, ...], home: tuple[float, float],
              dilated: BaseGeometry) -> tuple[float, list[np.ndarray]]:
    """The share of the path's length from which a straight line home crosses a zone's margin
    (``dilated``: the zones grown by their margins), and those stretches of the path.

    The path is sampled every :data:`RTL_STEP` metres (fewer on a very long path); each
    sample stands for the path around it."""
    total = sum(polyline_length(p) for p in parts)
    if total <= 0 or dilated.is_empty:
        return 0.0, []
    step = max(RTL_STEP, total / RTL_MAX_SAMPLES)
    inner = dilated.buffer(-CHECK_TOL)  # touching a margin's edge is not crossing it
    shapely.prepare(inner)
    unsafe_len, stretches = 0.0, []
    for p in parts:
        pts = _resample(p, step)
        lines = shapely.linestrings(np.stack([pts, np.broadcast_to(home, pts.shape)], axis=1))
        bad = shapely.intersects(inner, lines)
        seg = np.hypot(*np.diff(pts, axis=0).T)
        both = bad[:-1] | bad[1:]
        unsafe_len += float(seg[both].sum())
        run: list[np.ndarray] = []
        for i in range(len(seg)):
            if both[i]:
                run = run or [pts[i]]
                run.append(pts[i + 1])
            elif run:
                stretches.append(np.asarray(run))
                run = []
        if run:
            stretches.append(np.asarray(run))
    return min(1.0, unsafe_len / total), stretches


def rtl_warnings(share: float) -> list[str]:
    """The warning a straight-RTL share (:func:`rtl_share`) above zero calls for."""
    if share <= 0:
        return []
    return [f"from {100 * share:.1f} % of the path a straight return to launch (RTL, "
            "failsafe) would cross a zone's margin: set the autopilot's RTL to follow the "
            "mission (or use rally points), see the rtl_unsafe layer"]


def _resample(path: np.ndarray, step: float) -> np.ndarray:
    out = [path[:1]]
    for a, b in itertools.pairwise(path):
        k = max(1, math.ceil(math.dist(a, b) / step))
        t = (np.arange(1, k + 1) / k)[:, None]
        out.append(a + t * (b - a))
    return np.vstack(out)


def airspace_polygons(airspace, region: Region, fence=None) -> list:
    """The inclusion fences a mission carries: the plan's ``fence`` (:func:`fence_for`), or
    for a plan made without one, the airspace, or the field's boundaries."""
    if fence is not None:
        airspace = fence
    if airspace is None:
        return [b.coords for b in region.boundaries]
    return [np.asarray(p.exterior.coords)[:-1] for p in polygons_of(airspace)]


def no_route_home(what: str, a: np.ndarray, b: np.ndarray, region: Region,
                  dilated: BaseGeometry) -> InfeasiblePlan:
    """The refusal of a home transit from ``a`` to ``b`` (local metres) that no safe path
    flies; a larger airspace is advised only where it would open a way (see
    :func:`wider_helps`)."""
    advice = ("move the launch point, or give a larger airspace" if wider_helps(
        region, dilated, a, b) else "zones' margins close the way off whatever the "
              "airspace: move the launch point")
    return InfeasiblePlan(f"no safe path {what}: from {region.at(*a)} to {region.at(*b)} "
                          f"every way crosses a zone's margin or leaves the airspace ({advice})")


def wider_helps(region: Region, dilated: BaseGeometry, a: np.ndarray, b: np.ndarray) -> bool:
    """Whether some airspace joins ``a`` and ``b`` clear of the zones' margins
    (``dilated``): they lie in one piece of a wide box round the field and both points less
    the margins. Zones that close a pocket off keep it apart however wide the airspace."""
    if dilated.is_empty:
        return True
    x0, y0, x1, y1 = shapely.union_all([region.outline, Point(*a), Point(*b)]).bounds
    pad = max(x1 - x0, y1 - y0)
    room = shapely.box(x0 - pad, y0 - pad, x1 + pad, y1 + pad).difference(dilated)
    pa, pb = Point(*a), Point(*b)
    for part in polygons_of(room):
        if part.distance(pa) < 1e-6:
            return part.distance(pb) < 1e-6
    return False


__all__ = [
    "ENTRIES",
    "FENCE_VERTICES",
    "FINISHES",
    "MAX_HOME_DISTANCE",
    "RTL_MAX_SAMPLES",
    "RTL_STEP",
    "Launch",
    "airspace_polygons",
    "entry_target",
    "fence_for",
    "home_space",
    "launch_for",
    "no_route_home",
    "rtl_share",
    "rtl_warnings",
    "wider_helps",
]
