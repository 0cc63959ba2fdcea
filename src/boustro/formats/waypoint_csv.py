"""CSV of waypoints: one row per positioned mission item (index, lat, lon, altitude, kind, leg)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from ..files import atomic_write
from ..geo import GeoFrame
from ..mission import Item


def csv_text(items: list[Item], frame: GeoFrame) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["index", "lat", "lon", "altitude_m", "kind", "leg"])
    k = 0
    for it in items:
        if it.x is None:
            continue
        lon, lat = frame.to_lonlat(np.array([[it.x, it.y]]))[0]
        w.writerow([k, f"{lat:.9f}", f"{lon:.9f}", f"{it.altitude:g}", it.kind,
                    "" if it.leg is None else it.leg])
        k += 1
    return out.getvalue()


def write_csv(path: str | Path, items: list[Item], frame: GeoFrame) -> None:
    text = csv_text(items, frame)
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


__all__ = ["csv_text", "write_csv"]
