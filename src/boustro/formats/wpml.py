"""DJI WPML mission (``.kmz`` holding ``wpmz/template.kml`` and ``wpmz/waylines.wpml``) for DJI
enterprise drones (Pilot 2, FlightHub 2): a waypoint route at a height relative to the start
point, taking photos every trigger distance along each leg.

With a DEM (terrain following), heights stay ``relativeToStartPoint`` and are the AMSL
altitudes the terrain stage computed less the ground's altitude at the take-off point: the
aircraft flies the DEM's profile without the geoid (``WGS84`` execute heights are
ellipsoidal, which a DEM's AMSL heights are not) and without a DSM loaded in DJI Pilot (the
``aboveGroundLevel`` template mode) or its own sensors (``realTimeFollowSurface``).

Element names follow DJI's WPML reference (namespace ``http://www.dji.com/wpmz/1.0.2``).
"""

from __future__ import annotations

import time
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np

from ..files import atomic_write
from ..geo import GeoFrame
from ..mission import TRIGGER, WAYPOINT, Item, MissionSettings

KML = "http://www.opengis.net/kml/2.2"
WPML = "http://www.dji.com/wpmz/1.0.2"
ET.register_namespace("", KML)
ET.register_namespace("wpml", WPML)


def _k(tag: str) -> str:
    return f"{{{KML}}}{tag}"


def _w(tag: str) -> str:
    return f"{{{WPML}}}{tag}"


def _sub(parent: ET.Element, tag: str, text: object | None = None) -> ET.Element:
    e = ET.SubElement(parent, tag)
    if text is not None:
        e.text = str(text)
    return e


def _mission_config(doc: ET.Element, ms: MissionSettings, items: list[Item],
                    frame: GeoFrame) -> None:
    cfg = _sub(doc, _w("missionConfig"))
    _sub(cfg, _w("flyToWaylineMode"), "safely")
    # With a launch point the planned transit ends over home: land there (autoLand), or go
    # home (goHome) as without one.
    _sub(cfg, _w("finishAction"), "autoLand" if any(it.kind == "land" for it in items)
         else "goHome")
    takeoff = next((it for it in items if it.kind == "takeoff"), None)
    if takeoff is not None and any(it.kind in ("land", "home_transit") for it in items):
        lon, lat = frame.to_lonlat(np.array([[takeoff.x, takeoff.y]]))[0]
        _sub(cfg, _w("takeOffRefPoint"), f"{lat:.9f},{lon:.9f},0")
    _sub(cfg, _w("exitOnRCLost"), "executeLostAction")
    _sub(cfg, _w("executeRCLostAction"), "goBack")
    _sub(cfg, _w("takeOffSecurityHeight"), f"{min(max(ms.altitude, 1.5), 1500):g}")
    _sub(cfg, _w("globalTransitionalSpeed"), f"{ms.speed:g}")
    drone = _sub(cfg, _w("droneInfo"))
    _sub(drone, _w("droneEnumValue"), 77)  # Mavic 3 Enterprise series
    _sub(drone, _w("droneSubEnumValue"), 0)


def _waypoints(items: list[Item]) -> list[tuple[Item, bool]]:
    """Positioned waypoints and whether photos start there (a leg start with a trigger)."""
    return [(it, trigger > 0) for it, trigger in _triggered(items)]


def _triggered(items: list[Item]) -> list[tuple[Item, float]]:
    """Positioned waypoints and the trigger distance set right after each (0: photos stop
    there, -1: no trigger item follows). A trigger set at the take-off point (photos from
    where the flight's first run in starts) goes to the first waypoint: a wayline starts
    there."""
    out: list[list] = []
    pending = None
    for k, it in enumerate(items):
        if it.command == TRIGGER:
            if k and items[k - 1].command == WAYPOINT and out:
                out[-1][1] = float(it.params[0])
            else:
                pending = float(it.params[0])
        elif it.command == WAYPOINT:
            out.append([it, -1.0 if pending is None else pending])
            pending = None
    return [(it, t) for it, t in out]


def _photo_ends(items: list[Item]) -> dict[int, int]:
    """For each waypoint index where photos start, the index where they stop (the
    waypoint the trigger is turned off at: a leg's end, past the steps a leg takes off its
    line)."""
    flags = [t for _, t in _triggered(items)]
    ends, start = {}, None
    for i, t in enumerate(flags):
        if t > 0:
            start = i
        elif t == 0 and start is not None:
            ends[start], start = i, None
    return ends


def _document(items: list[Item], frame: GeoFrame, ms: MissionSettings, template: bool) -> bytes:
    root = ET.Element(_k("kml"))
    doc = _sub(root, _k("Document"))
    if template:
        now = str(int(time.time() * 1000))
        _sub(doc, _w("author"), "boustro")
        _sub(doc, _w("createTime"), now)
        _sub(doc, _w("updateTime"), now)
    _mission_config(doc, ms, items, frame)
    folder = _sub(doc, _k("Folder"))
    if template:
        _sub(folder, _w("templateType"), "waypoint")
        _sub(folder, _w("templateId"), 0)
        sys_param = _sub(folder, _w("waylineCoordinateSysParam"))
        _sub(sys_param, _w("coordinateMode"), "WGS84")
        _sub(sys_param, _w("heightMode"), "relativeToStartPoint")
        _sub(folder, _w("autoFlightSpeed"), f"{ms.speed:g}")
    else:
        _sub(folder, _w("templateId"), 0)
        _sub(folder, _w("executeHeightMode"), "relativeToStartPoint")
        _sub(folder, _w("waylineId"), 0)
        _sub(folder, _w("autoFlightSpeed"), f"{ms.speed:g}")
    wps = _waypoints(items)
    stops = _photo_ends(items)
    first = next(it for it in items if it.x is not None)
    start = first.altitude - first.agl if first.agl is not None else 0.0  # ground at take-off
    lonlat = frame.to_lonlat(np.array([[it.x, it.y] for it, _ in wps], float).reshape(-1, 2))
    for idx, ((it, shoots), (lon, lat)) in enumerate(zip(wps, lonlat, strict=True)):
        pm = _sub(folder, _k("Placemark"))
        point = _sub(pm, _k("Point"))
        _sub(point, _k("coordinates"), f"{lon:.9f},{lat:.9f}")
        _sub(pm, _w("index"), idx)
        if template:
            _sub(pm, _w("height"), f"{it.altitude - start:g}")
            _sub(pm, _w("useGlobalHeight"), 0)
            _sub(pm, _w("useGlobalSpeed"), 1)
            _sub(pm, _w("useGlobalHeadingParam"), 1)
            _sub(pm, _w("useGlobalTurnParam"), 1)
        else:
            _sub(pm, _w("executeHeight"), f"{it.altitude - start:g}")
            _sub(pm, _w("waypointSpeed"), f"{ms.speed:g}")
            heading = _sub(pm, _w("waypointHeadingParam"))
            _sub(heading, _w("waypointHeadingMode"), "followWayline")
            turn = _sub(pm, _w("waypointTurnParam"))
            _sub(turn, _w("waypointTurnMode"), "toPointAndStopWithDiscontinuityCurvature")
            _sub(turn, _w("waypointTurnDampingDist"), 0)
        if shoots and ms.trigger_distance:
            group = _sub(pm, _w("actionGroup"))
            _sub(group, _w("actionGroupId"), idx)
            _sub(group, _w("actionGroupStartIndex"), idx)
            _sub(group, _w("actionGroupEndIndex"), stops.get(idx, min(idx + 1, len(wps) - 1)))
            _sub(group, _w("actionGroupMode"), "sequence")
            trig = _sub(group, _w("actionTrigger"))
            _sub(trig, _w("actionTriggerType"), "multipleDistance")
            _sub(trig, _w("actionTriggerParam"), f"{ms.trigger_distance:g}")
            action = _sub(group, _w("action"))
            _sub(action, _w("actionId"), 0)
            _sub(action, _w("actionActuatorFunc"), "takePhoto")
            params = _sub(action, _w("actionActuatorFuncParam"))
            _sub(params, _w("payloadPositionIndex"), 0)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True)


def write_wpml(path: str | Path, items: list[Item], frame: GeoFrame,
               ms: MissionSettings) -> None:
    template = _document(items, frame, ms, template=True)
    waylines = _document(items, frame, ms, template=False)

    def write(tmp: Path) -> None:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("wpmz/template.kml", template)
            z.writestr("wpmz/waylines.wpml", waylines)

    atomic_write(path, write)


__all__ = ["KML", "WPML", "write_wpml"]
