"""Plain data passed between the stages: small frozen dataclasses, numpy arrays, shapely shapes.

Units are metres and degrees; every geometry here is in the planning frame (local metres),
except where a field says otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from enum import StrEnum
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
from shapely.geometry import LineString, MultiPolygon, Polygon
from shapely.ops import unary_union

from .errors import InvalidSettings
from .geometry import polyline_length

if TYPE_CHECKING:  # (types only: the stage that makes it imports this module)
    from .terrain import Profile


@dataclass(frozen=True, eq=False)
class Ring:
    """A closed ring: ``coords`` is ``(n, 2)`` without the closing point; ``label`` says where it
    came from in the input (``"feature 1, ring 0 (outer)"``)."""

    coords: np.ndarray
    label: str = ""


@dataclass(frozen=True, eq=False)
class Zone:
    """An exclusion zone: clockwise ``ring``; ``islands`` are counter-clockwise rings of survey
    area inside it; ``margin`` (metres) overrides the plan's margin when not ``None``."""

    ring: Ring
    islands: tuple[Ring, ...] = ()
    margin: float | None = None

    @cached_property
    def polygon(self) -> Polygon:
        return Polygon(self.ring.coords, [i.coords for i in self.islands])


@dataclass(frozen=True, eq=False)
class Region:
    """What to survey: the union of the ``boundaries`` (counter-clockwise outer rings) less the
    ``zones``. ``warnings`` carries what cleaning changed or ignored, for the user to read.
    ``place`` says a point of the planning frame in the user's terms (the input's CRS, see
    :meth:`boustro.geo.GeoFrame.place`); without it messages give local metres."""

    boundaries: tuple[Ring, ...]
    zones: tuple[Zone, ...] = ()
    warnings: tuple[str, ...] = ()
    place: Callable[[float, float], str] | None = field(default=None, repr=False)

    def at(self, x: float, y: float) -> str:
        """The point ``(x, y)`` (local metres) as messages name it: :attr:`place`, else
        ``(x, y)`` in metres."""
        if self.place is not None:
            return self.place(float(x), float(y))
        return f"({float(x):.2f}, {float(y):.2f})"

    @cached_property
    def outline(self) -> MultiPolygon:
        """The area inside the boundaries, zones not removed."""
        from .geometry import as_multipolygon

        return as_multipolygon(unary_union([Polygon(b.coords) for b in self.boundaries]))

    @cached_property
    def survey_area(self) -> MultiPolygon:
        """The area to survey: inside the boundaries and outside every zone."""
        from .geometry import as_multipolygon

        if not self.zones:
            return self.outline
        zones = unary_union([z.polygon for z in self.zones])
        return as_multipolygon(self.outline.difference(zones))


def _positive(option: str, value: float, allow_zero: bool = False) -> None:
    ok = math.isfinite(value) and (value >= 0 if allow_zero else value > 0)
    if not ok:
        need = "a finite number >= 0" if allow_zero else "a finite number > 0"
        raise InvalidSettings(option, f"must be {need} (metres), got {value!r}")


@dataclass(frozen=True)
class Settings:
    """Survey settings.

    spacing: distance between neighbouring legs (metres), the swath width.
    margin: clearance kept from every exclusion zone (metres); a zone may carry its own.
    boundary_margin: clearance kept inside the boundary; ``None`` means the zone margin.
    angle: heading of the legs in degrees clockwise from north (0 = north-south legs,
        90 = east-west legs); ``None`` lets the planner choose (fewest legs).
    fence_margin: room for position error (metres) between every point the aircraft flies
        and the missions' inclusion fence (ArduPilot's FENCE_MARGIN, whose default is 2 m).
    tracking: room for the autopilot's tracking error (metres): the plan keeps every zone's
        margin and this more (ArduCopter in SITL swings 0.3-0.5 m off its track past a
        corner); the self-check holds the margin itself.
    """

    spacing: float
    margin: float = 5.0
    boundary_margin: float | None = None
    angle: float | None = None
    fence_margin: float = 3.0
    tracking: float = 0.0

    def __post_init__(self) -> None:
        _positive("spacing", float(self.spacing))
        _positive("margin", float(self.margin), allow_zero=True)
        if self.boundary_margin is not None:
            _positive("boundary_margin", float(self.boundary_margin), allow_zero=True)
        _positive("fence_margin", float(self.fence_margin), allow_zero=True)
        _positive("tracking", float(self.tracking), allow_zero=True)
        if self.angle is not None and not math.isfinite(self.angle):
            raise InvalidSettings("angle", f"must be a finite number of degrees, got "
                                  f"{self.angle!r}")

    def zone_margin(self, zone: Zone) -> float:
        """The clearance kept from ``zone``: its own margin, else :attr:`margin`."""
        return self.margin if zone.margin is None else zone.margin

    @property
    def inner_margin(self) -> float:
        """The clearance kept inside the boundary."""
        return self.margin if self.boundary_margin is None else self.boundary_margin


@dataclass(frozen=True, eq=False)
class Leg:
    """One sweep leg, flown from ``start`` to ``end`` (local metres), in cell ``cell``;
    ``index`` counts legs in flight order over the whole plan."""

    start: tuple[float, float]
    end: tuple[float, float]
    cell: int
    index: int
    part: int = 0
    #: Points flown between ``start`` and ``end`` where the leg steps off its line past a
    #: wiggle of a digitised edge (by at most 3/8 of the spacing); empty for a straight leg.
    via: tuple[tuple[float, float], ...] = ()

    @property
    def points(self) -> np.ndarray:
        """The leg as flown, ``(k, 2)`` from ``start`` to ``end``."""
        return np.array([self.start, *self.via, self.end], float)

    @property
    def length(self) -> float:
        if not self.via:
            return math.dist(self.start, self.end)
        return polyline_length(self.points)

    @property
    def line(self) -> LineString:
        return LineString(self.points)

    def reversed(self) -> Leg:
        """The same leg flown the other way."""
        return replace(self, start=self.end, end=self.start, via=self.via[::-1])


@dataclass(frozen=True, eq=False)
class Cell:
    """A cell of the decomposition: every line along the legs meets it in one interval.
    ``index`` is its place in the visiting order (-1: no legs, not visited), ``leg_count`` the
    legs flown in it (the plan's legs are :attr:`Plan.legs`) and :attr:`polygon` its area in
    local metres, made when first asked for (the writers and pictures ask; the candidates of
    an angle search never do) from ``source`` (anything with a ``polygon``: the cell in the
    sweep frame) by ``to_local`` (the sweep frame's geometry back to local metres)."""

    index: int
    leg_count: int
    source: object = field(repr=False)
    to_local: object = field(repr=False)
    #: The heading of its legs (degrees from true north) where it is swept in a direction of
    #: its own (:mod:`boustro.directions`); ``None``: the plan's angle.
    angle: float | None = None

    @cached_property
    def polygon(self) -> Polygon:
        return self.to_local(self.source.polygon)  # type: ignore[attr-defined,operator]


class PieceKind(StrEnum):
    """What a piece of flight between legs is (a string, as written in the GeoJSON)."""

    #: Between two legs of one cell, inside the strip that joins them.
    CONNECTION = "connection"
    #: Between cells, inside the free space.
    TRANSITION = "transition"
    #: Between pieces of free space, inside the boundary and clear of every zone's margin.
    TRANSIT = "transit"
    #: Between the launch point and the survey, inside the airspace, clear of every margin.
    HOME_TRANSIT = "home_transit"
    #: A leg carried on past its end (or into its start), camera off, clear of every margin.
    TURNAROUND = "turnaround"


@dataclass(frozen=True, eq=False)
class Piece:
    """A piece of flight between legs (see :class:`PieceKind`), ``coords`` in metres."""

    kind: str
    coords: np.ndarray
    part: int = 0

    @property
    def line(self) -> LineString:
        return LineString(self.coords)

    @property
    def length(self) -> float:
        return polyline_length(self.coords)


#: How a flight from a launch point ends: landing at home, or a return to launch.
FINISHES = ("land", "rtl")


@dataclass(frozen=True, eq=False)
class Launch:
    """Where the flight starts and ends: ``home`` (local metres), the ``airspace`` it may fly
    in, and how it ends (``finish``: ``"land"`` at home, or ``"rtl"``)."""

    home: tuple[float, float]
    airspace: MultiPolygon
    finish: str = "land"
    #: Whether the airspace was given (``--airspace``), not derived from field and home.
    given: bool = False
    #: With a given airspace, that airspace: the missions' inclusion fence, ``airspace``
    #: being it shrunk by the fence margin (where the aircraft flies). ``None``: the fence
    #: is ``airspace`` grown by the margin (:func:`fence_for`).
    fence: MultiPolygon | None = None

    def __post_init__(self) -> None:
        if self.finish not in FINISHES:
            raise InvalidSettings("finish", f"must be land or rtl, got {self.finish!r}")


@dataclass(frozen=True, eq=False)
class CheckReport:
    """What the independent self-check measured (metres, fractions)."""

    ok: bool
    failures: tuple[str, ...]
    min_zone_clearance: float | None
    min_boundary_clearance: float | None
    coverage: float
    free_area: float
    covered_area: float
    gaps: tuple[tuple[float, float, float], ...] = ()  # (x, y, area) of the largest gaps
    checked: bool = True
    #: The least distance from the path to the inclusion fence's edge (``None``: no fence).
    min_fence_clearance: float | None = None


@dataclass(frozen=True, eq=False)
class Plan:
    """A complete survey plan in local metres (see ``boustro.geo`` to go back to lon/lat)."""

    region: Region
    settings: Settings
    angle: float
    free_space: MultiPolygon
    cells: tuple[Cell, ...]
    cells_before_merge: int
    legs: tuple[Leg, ...]
    pieces: tuple[Piece, ...]
    parts: tuple[np.ndarray, ...]
    check: CheckReport
    warnings: tuple[str, ...] = field(default=())
    #: Flight order: ``("leg", i)`` for ``legs[i]`` and ``("piece", j)`` for ``pieces[j]``.
    flight: tuple[tuple[str, int], ...] = field(default=())
    #: More summary entries from later stages (estimated time, wind, camera), JSON-ready.
    info: tuple[tuple[str, object], ...] = field(default=())
    #: The launch (:class:`boustro.flight.Launch`) when a home was given, else ``None``.
    launch: Launch | None = None
    #: Stretches of the path from which a straight return to launch crosses a zone's margin.
    rtl_unsafe: tuple[np.ndarray, ...] = field(default=())
    #: Where the aircraft may fly when that is more than the field (a launch point, or a
    #: fixed-wing's room to turn): the missions' inclusion fence. ``None``: the field.
    airspace: MultiPolygon | None = None
    #: The terrain-following profile (:class:`boustro.terrain.Profile`) with a DEM, else
    #: ``None`` (altitudes relative to the launch point, flat ground assumed).
    terrain: Profile | None = None
    #: The missions' inclusion fence (MultiPolygon): every point flown lies at least
    #: ``settings.fence_margin`` inside it (see :func:`boustro.flight.fence_for`).
    fence: MultiPolygon | None = None
    #: The field by how many photos see it (with a camera): ``(photos, MultiPolygon)`` for
    #: 0 to 4 photos and for 5 or more (:meth:`boustro.photos.Overlap.classes`).
    overlap: tuple[tuple[int, MultiPolygon], ...] = field(default=())
    #: Every zone grown by its margin (local metres), as the planner kept out of it: the later
    #: stages (sorties, a crosshatch's join) route and check against the same. ``None``: a
    #: plan made by hand, whose stages compute it (:func:`boustro.freespace.dilated_zones`).
    dilated: MultiPolygon | None = None

    @property
    def length(self) -> float:
        return float(sum(polyline_length(p) for p in self.parts))

    @property
    def turns(self) -> int:
        """Vertices of the flight path where the heading changes (more than 1 degree); a
        fixed-wing's arc (its turns drawn as flown: consecutive vertices turning the same way)
        counts once."""
        arcs = any(k == "turn_radius_m" for k, _ in self.info)
        n = 0
        for p in self.parts:
            d = np.diff(p, axis=0)
            d = d[np.hypot(*d.T) > 1e-9]
            if len(d) < 2:
                continue
            a = np.arctan2(d[:, 1], d[:, 0])
            turn = (np.diff(a) + np.pi) % (2 * np.pi) - np.pi
            turning = np.abs(turn) > math.radians(1.0)
            if not arcs:
                n += int(np.count_nonzero(turning))
                continue
            side = np.sign(turn) * turning  # -1, 0 or 1 at each vertex
            starts = turning & np.r_[True, side[1:] != side[:-1]]
            n += int(np.count_nonzero(starts))
        return n

    def summary(self) -> dict[str, object]:
        """The key numbers, as plain JSON-ready values."""
        c = self.check
        return {
            "path_length_m": round(self.length, 3),
            "legs": len(self.legs),
            "turns": self.turns,
            "cells": len(self.cells),
            "cells_before_merge": self.cells_before_merge,
            "parts": len(self.parts),
            "coverage": round(c.coverage, 5),
            "free_area_m2": round(c.free_area, 2),
            "region_area_m2": round(self.region.survey_area.area, 2),
            "min_zone_clearance_m": None
            if c.min_zone_clearance is None
            else round(c.min_zone_clearance, 4),
            "min_boundary_clearance_m": None
            if c.min_boundary_clearance is None
            else round(c.min_boundary_clearance, 4),
            "min_fence_clearance_m": None
            if c.min_fence_clearance is None
            else round(c.min_fence_clearance, 4),
            "angle_deg": round(self.angle, 4),
            "spacing_m": self.settings.spacing,
            "margin_m": self.settings.margin,
            "boundary_margin_m": self.settings.inner_margin,
            "fence_margin_m": self.settings.fence_margin,
            "camera_off_m": round(sum(p.length for p in self.pieces), 3),
            "self_check": "passed" if c.ok else ("not run" if not c.checked else "failed"),
            "warnings": list(self.warnings),
            **dict(self.info),
        }


__all__ = ["FINISHES", "Cell", "CheckReport", "Launch", "Leg", "Piece", "PieceKind", "Plan",
           "Region", "Ring", "Settings", "Zone"]
