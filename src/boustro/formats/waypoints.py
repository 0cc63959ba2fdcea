"""QGC WPL 110 ``.waypoints`` (Mission Planner, ArduPilot, QGC): TAB-separated, 12 columns
``index current frame command p1 p2 p3 p4 lat lon alt autocontinue``; row 0 is home.

Altitudes are relative to home (frame 3), or with a DEM global AMSL ones (frame 0), home's row
then carrying its ground altitude from the DEM."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..files import atomic_write
from ..geo import GeoFrame
from ..mission import Item


def waypoints_text(items: list[Item], frame: GeoFrame) -> str:
    home = next(it for it in items if it.x is not None)
    rows = ["QGC WPL 110"]

    def ll(it: Item) -> tuple[float, float]:
        lon, lat = frame.to_lonlat(np.array([[it.x, it.y]]))[0]
        return float(lat), float(lon)

    hlat, hlon = ll(home)
    ground = home.altitude - home.agl if home.agl is not None else 0.0  # AMSL with a DEM
    rows.append("\t".join(["0", "1", "0", "16", "0", "0", "0", "0", f"{hlat:.8f}", f"{hlon:.8f}",
                           f"{ground:.6f}", "1"]))
    for k, it in enumerate(items, start=1):
        lat, lon, alt = (*ll(it), it.altitude or 0.0) if it.x is not None else (0.0, 0.0, 0.0)
        p = [f"{v:.6f}" for v in it.params]
        rows.append("\t".join([str(k), "0", str(it.frame), str(it.command), *p, f"{lat:.8f}",
                               f"{lon:.8f}", f"{alt:.6f}", "1"]))
    return "\n".join(rows) + "\n"


def write_waypoints(path: str | Path, items: list[Item], frame: GeoFrame) -> None:
    text = waypoints_text(items, frame)
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


__all__ = ["waypoints_text", "write_waypoints"]
