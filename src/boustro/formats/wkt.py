"""WKT input: POLYGON, MULTIPOLYGON (holes are zones), LINESTRING/MULTILINESTRING rings."""

from __future__ import annotations

import numpy as np
import shapely.wkt

from ..errors import InputError
from ..region import RawRing, Rings


def parse_wkt(text: str, name: str) -> Rings:
    try:
        geom = shapely.wkt.loads(text.strip())
    except Exception as e:  # shapely raises GEOSException or ValueError on bad text
        raise InputError(f"{name}: not valid WKT ({e})") from None
    rings: list[RawRing] = []
    parts = list(getattr(geom, "geoms", [geom]))
    for k, g in enumerate(parts):
        where = f"{name}: geometry {k}" if len(parts) > 1 else name
        if g.geom_type == "Polygon":
            rings.append(RawRing(np.asarray(g.exterior.coords)[:, :2], f"{where}, ring 0 (outer)",
                                 group=k))
            for j, h in enumerate(g.interiors, start=1):
                rings.append(RawRing(np.asarray(h.coords)[:, :2], f"{where}, ring {j} (hole {j})",
                                     group=k, hole=True))
        elif g.geom_type in ("LineString", "LinearRing"):
            rings.append(RawRing(np.asarray(g.coords)[:, :2], f"{where}, ring"))
    if not rings:
        raise InputError(f"{name}: no polygon or ring in the WKT ({geom.geom_type})")
    return Rings(tuple(rings), None)


__all__ = ["parse_wkt"]
