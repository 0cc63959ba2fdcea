"""boustro: boustrophedon survey planning for concave regions with exclusion zones.

>>> import boustro
>>> region = boustro.region_from_polygon([(0, 0), (200, 0), (200, 120), (0, 120)])
>>> p = boustro.plan(region, boustro.Settings(spacing=10, margin=5, angle=90))
>>> len(p.legs)
11
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from .errors import (
    BoustroError,
    InfeasiblePlan,
    InputError,
    InvalidRegion,
    InvalidSettings,
    SafetyCheckFailed,
)

if TYPE_CHECKING:
    from .angle import choose_angle
    from .app import SurveyOptions, SurveyRequest, SurveyResult, plan_survey, write_survey
    from .camera import Camera, preset
    from .check import check_plan
    from .flight import launch_for
    from .formats import read_rings, write_output
    from .mission import MissionSettings, mission_items
    from .model import Cell, CheckReport, Leg, Piece, Plan, Region, Ring, Settings, Zone
    from .photos import overlap, photos_of
    from .planner import plan
    from .region import RawRing, build_region, prepare_region
    from .sorties import Battery, Budget, split_sorties
    from .terrain import Following, follow
    from .wind import Vehicle, Wind, flight_time

#: Where each public name lives: imported when first used, so that ``import boustro`` (and
#: ``boustro --help``) does not load shapely, pyproj and every stage.
_LAZY = {"plan": "planner", "RawRing": "region", "build_region": "region",
         "prepare_region": "region", "read_rings": "formats", "write_output": "formats",
         "choose_angle": "angle", "flight_time": "wind", "Wind": "wind", "Vehicle": "wind",
         "launch_for": "flight", "split_sorties": "sorties", "Battery": "sorties",
         "Budget": "sorties", "follow": "terrain", "Following": "terrain",
         "Camera": "camera", "preset": "camera", "MissionSettings": "mission",
         "mission_items": "mission", "photos_of": "photos", "overlap": "photos",
         "check_plan": "check",
         **{n: "app" for n in ("SurveyOptions", "SurveyRequest", "SurveyResult", "plan_survey",
                               "write_survey")},
         **{n: "model" for n in ("Cell", "CheckReport", "Leg", "Piece", "Plan", "Region", "Ring",
                                 "Settings", "Zone")}}


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'boustro' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)


def region_from_polygon(outer, holes=()) -> Region:
    """A region from an outer ring and hole rings (local metres, any orientation).

    Parameters
    ----------
    outer : sequence of (x, y)
        The boundary, metres.
    holes : sequence of sequences of (x, y)
        The exclusion zones inside it.

    Returns
    -------
    Region
        Boundary counter-clockwise, zones clockwise, cleaned.

    Raises
    ------
    InvalidRegion
        A ring that crosses itself or another, or has no area (naming it and the vertex).

    Examples
    --------
    >>> r = region_from_polygon([(0, 0), (0, 100), (100, 100), (100, 0)],
    ...                         [[(40, 40), (60, 40), (60, 60), (40, 60)]])
    >>> r.outline.area, r.survey_area.area, len(r.zones)
    (10000.0, 9600.0, 1)
    """
    import numpy as np

    from .region import RawRing, build_region

    rings = [RawRing(np.asarray(outer, float), "outer ring")]
    rings += [RawRing(np.asarray(h, float), f"hole {i + 1}") for i, h in enumerate(holes)]
    return build_region(rings)


__all__ = ["Battery", "BoustroError", "Budget", "Camera", "Cell", "CheckReport", "Following",
           "InfeasiblePlan", "InputError", "InvalidRegion", "InvalidSettings", "Leg",
           "MissionSettings", "Piece", "Plan", "RawRing", "Region", "Ring", "SafetyCheckFailed",
           "Settings", "SurveyOptions", "SurveyRequest", "SurveyResult", "Vehicle", "Wind", "Zone",
           "build_region", "check_plan", "choose_angle", "flight_time", "follow", "launch_for",
           "mission_items", "overlap", "photos_of", "plan", "plan_survey", "prepare_region",
           "preset", "read_rings", "region_from_polygon", "split_sorties", "write_output",
           "write_survey"]
__version__ = "0.1.0"
