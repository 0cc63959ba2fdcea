"""Vector GIS files through GDAL (pyogrio, the ``gis`` extra): Shapefile, GeoPackage, GML,
FlatGeobuf, GeoJSONSeq and whatever else GDAL reads.

Each feature becomes a GeoJSON feature in the layer's own CRS (its ``name``, ``kind`` and
``margin`` attributes carried over when the layer has them) and goes through the GeoJSON
reader's rules, so a zone is a ``kind: exclusion`` feature or a polygon's hole in every format.
A layer with no CRS (a Shapefile without its ``.prj``) is an error unless ``crs`` says what it
is; lon/lat layers (EPSG:4326, CRS84) read as lon/lat.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import mapping

from ..errors import InputError
from ..region import Rings
from .geojson import parse_geojson

#: Extensions read through GDAL (GeoJSON, KML and WKT keep boustro's own readers).
GDAL_EXTENSIONS = (".shp", ".gpkg", ".gml", ".fgb", ".geojsonl", ".geojsons", ".sqlite",
                   ".gdb", ".tab", ".mif")


def read_gdal(path: str | Path, layer: str | None = None, where: str | None = None,
              crs: str | None = None) -> Rings:
    """The rings of one layer of a GIS file (``layer``: its name, default the first), of the
    features ``where`` (an SQL condition on the attributes) selects."""
    features, layer_crs = layer_features(path, layer, where, crs)
    doc: dict = {"type": "FeatureCollection", "features": features}
    if layer_crs is not None:
        doc["crs_proj4"] = layer_crs
    return parse_geojson(json.dumps(doc), str(path))


def layer_features(path: str | Path, layer: str | None = None, where: str | None = None,
                   crs: str | None = None) -> tuple[list[dict], str | None]:
    """The features of a layer as GeoJSON feature dicts in the layer's CRS (their ``name``,
    ``kind`` and ``margin`` attributes, and every other attribute, as properties), and that
    CRS (``None`` for lon/lat)."""
    try:
        import pyogrio
        import pyogrio.raw
    except ImportError:
        raise InputError(f"{path}: reading this format needs GDAL: pip install "
                         "'boustro[gis]'") from None
    p = Path(path)
    try:
        layers = [str(row[0]) for row in pyogrio.list_layers(p)]
    except Exception as e:  # GDAL's errors carry their own message
        raise InputError(f"{p}: GDAL cannot open it ({e})") from None
    if layer is not None and layer not in layers:
        raise InputError(f"{p}: no layer {layer!r} (layers: {', '.join(layers)}) (--layer)")
    try:
        meta, _, geoms, values = pyogrio.raw.read(p, layer=layer, where=where)
    except Exception as e:
        what = f" with --where {where!r}" if where else ""
        raise InputError(f"{p}: GDAL cannot read it{what} ({e})") from None
    layer_crs = meta.get("crs")
    if layer_crs is None and crs in (None, "auto"):
        raise InputError(f"{p}: the layer has no CRS (a Shapefile without its .prj?): say "
                         "what it is with --crs EPSG:...")
    fields = [str(f) for f in meta["fields"]]
    features = []
    for k, wkb in enumerate(geoms):
        props = {a: _plain(values[i][k]) for i, a in enumerate(fields)}
        props = {a: v for a, v in props.items() if v is not None}
        geom = None if wkb is None else mapping(shapely.from_wkb(wkb))
        features.append({"type": "Feature", "properties": props, "geometry": geom})
    if not features:
        raise InputError(f"{p}: no features" + (f" where {where}" if where else ""))
    return features, (None if layer_crs is None or _lonlat(layer_crs) else layer_crs)


def _plain(v):
    if isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, float) and not np.isfinite(v):
        return None
    return v


def _lonlat(crs: str) -> bool:
    from pyproj import CRS

    c = CRS.from_user_input(crs)
    return c.is_geographic and c.ellipsoid is not None and "WGS 84" in (c.datum.name or "")
