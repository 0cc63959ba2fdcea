"""QGroundControl ``.plan`` (JSON; loads in QGC for PX4 and ArduPilot, and in MAVSDK's
``import_qgroundcontrol_mission``): mission of SimpleItems, geofence with the airspace (the
boundary, or with a launch point the airspace that holds it) as an inclusion polygon and every
exclusion zone as an exclusion polygon, rally points.

Altitudes are relative to the launch point (``AltitudeMode`` 1, frame 3), or with a DEM in
QGroundControl's "calculated above terrain" form (``AltitudeMode`` 3, frame 0): ``Altitude``
the height above the ground asked for, ``AMSLAltAboveTerrain`` and ``params[6]`` the AMSL
altitude sent to the vehicle, as QGroundControl saves them (its AltMode enum: 0 mixed,
1 relative, 2 absolute, 3 calculated above terrain, 4 terrain frame; SimpleMissionItem::save
and the test plan ardupilot-copter-alt-calc-above-terrain.plan, mavlink/qgroundcontrol).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..files import atomic_write
from ..flight import airspace_polygons
from ..geo import GeoFrame
from ..mission import FRAME_GLOBAL, FRAME_RELATIVE, Item, MissionSettings
from ..model import Plan

FIRMWARE = {"px4": 12, "ardupilot": 3, "generic": 0}
#: MAV_TYPE: quadrotor, fixed wing, VTOL quadrotor.
VEHICLE = {"multirotor": 2, "fixed-wing": 1, "vtol": 20}


def _latlon(frame: GeoFrame, x: float, y: float) -> tuple[float, float]:
    lon, lat = frame.to_lonlat(np.array([[x, y]]))[0]
    return round(float(lat), 9), round(float(lon), 9)


def _item(frame: GeoFrame, it: Item, jump: int) -> dict:
    if it.frame == FRAME_RELATIVE:
        lat, lon = _latlon(frame, it.x, it.y)  # type: ignore[arg-type]
        return {
            "AMSLAltAboveTerrain": None, "Altitude": it.altitude, "AltitudeMode": 1,
            "autoContinue": True, "command": it.command, "doJumpId": jump, "frame": it.frame,
            "params": [*it.params[:3], None, lat, lon, it.altitude], "type": "SimpleItem",
        }
    if it.frame == FRAME_GLOBAL and it.agl is not None:
        lat, lon = _latlon(frame, it.x, it.y)  # type: ignore[arg-type]
        return {
            "AMSLAltAboveTerrain": it.altitude, "Altitude": it.agl, "AltitudeMode": 3,
            "autoContinue": True, "command": it.command, "doJumpId": jump, "frame": it.frame,
            "params": [*it.params[:3], None, lat, lon, it.altitude], "type": "SimpleItem",
        }
    return {"autoContinue": True, "command": it.command, "doJumpId": jump, "frame": it.frame,
            "params": [*it.params, 0, 0, 0], "type": "SimpleItem"}


def home_altitude(items: list[Item]) -> float:
    """Home's ground altitude AMSL with terrain following (the take-off item's altitude less
    its height above the ground), else 0 (altitudes relative to home)."""
    first = next(it for it in items if it.x is not None)
    return round(first.altitude - first.agl, 3) if first.agl is not None else 0.0


def _fence(frame: GeoFrame, ring: np.ndarray, inclusion: bool) -> dict:
    ll = frame.to_lonlat(np.asarray(ring)[:, :2])
    return {"inclusion": inclusion, "polygon": [[round(float(la), 9), round(float(lo), 9)]
                                                for lo, la in ll], "version": 1}


def plan_document(plan: Plan, items: list[Item], frame: GeoFrame, ms: MissionSettings,
                  firmware: str = "px4") -> dict:
    """The ``.plan`` JSON document of one flight part."""
    home = next(it for it in items if it.x is not None)
    hlat, hlon = _latlon(frame, home.x, home.y)  # type: ignore[arg-type]
    fences = [_fence(frame, ring, True) for ring in airspace_polygons(plan.airspace, plan.region,
                                                                         plan.fence)]
    fences += [_fence(frame, z.ring.coords, False) for z in plan.region.zones]
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": fences, "version": 2},
        "groundStation": "QGroundControl",
        "mission": {
            "cruiseSpeed": ms.speed,
            "firmwareType": FIRMWARE[firmware],
            "globalPlanAltitudeMode": 3 if home.agl is not None else 1,
            "hoverSpeed": ms.hover_speed,
            "items": [_item(frame, it, k + 1) for k, it in enumerate(items)],
            "plannedHomePosition": [hlat, hlon, home_altitude(items)],
            "vehicleType": VEHICLE[ms.vehicle],
            "version": 2,
        },
        "rallyPoints": {"points": [], "version": 2},
        "version": 1,
    }


def write_plan(path: str | Path, plan: Plan, items: list[Item], frame: GeoFrame,
               ms: MissionSettings) -> None:
    doc = plan_document(plan, items, frame, ms)
    atomic_write(path, lambda tmp: tmp.write_text(json.dumps(doc, indent=4), encoding="utf-8"))


__all__ = ["FIRMWARE", "VEHICLE", "home_altitude", "plan_document", "write_plan"]
