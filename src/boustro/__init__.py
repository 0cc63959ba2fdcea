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
    from .model import Cell, CheckReport, Leg, Piece, Plan, Region, Ring, Settings, Zone
    from .planner import plan
    from .region import RawRing, build_region

#: Where each public name lives: imported when first used, so that ``import boustro`` (and
#: ``boustro --help``) does not load shapely, pyproj and every stage.
_LAZY = {"plan": "planner", "RawRing": "region", "build_region": "region",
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
    """A region from an outer ring and hole rings (local metres, any orientation)."""
    import numpy as np

    from .region import RawRing, build_region

    rings = [RawRing(np.asarray(outer, float), "outer ring")]
    rings += [RawRing(np.asarray(h, float), f"hole {i + 1}") for i, h in enumerate(holes)]
    return build_region(rings)


__all__ = [
    "BoustroError",
    "Cell",
    "CheckReport",
    "InfeasiblePlan",
    "InputError",
    "InvalidRegion",
    "InvalidSettings",
    "Leg",
    "Piece",
    "Plan",
    "RawRing",
    "Region",
    "Ring",
    "SafetyCheckFailed",
    "Settings",
    "Zone",
    "build_region",
    "plan",
    "region_from_polygon",
]
__version__ = "0.1.0"
