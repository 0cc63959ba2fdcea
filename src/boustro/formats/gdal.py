"""Vector GIS files through GDAL (pyogrio, the ``gis`` extra): Shapefile, GeoPackage, GML,
FlatGeobuf, GeoJSONSeq and whatever else GDAL reads; GeoJSON and KML too when it is installed
(:func:`read_geojson`, :func:`read_kml`).

Each feature becomes a GeoJSON feature in the layer's own CRS (its ``name``, ``kind`` and
``margin`` attributes carried over when the layer has them) and goes through the GeoJSON
reader's rules, so a zone is a ``kind: exclusion`` feature or a polygon's hole in every format.
A layer with no CRS (a Shapefile without its ``.prj``) is an error unless ``crs`` says what it
is; lon/lat layers (EPSG:4326, CRS84) read as lon/lat.
"""

from __future__ import annotations

import datetime
import importlib.util
import json
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import mapping

from ..errors import InputError, MissingExtra
from ..geometry import polygons_of
from ..region import Rings
from .geojson import parse_geojson
from .kml import is_home, kind_of

#: Extensions only GDAL reads (GeoJSON and KML have boustro's own readers as well, WKT only
#: those).
GDAL_EXTENSIONS = (".shp", ".gpkg", ".gml", ".fgb", ".geojsonl", ".geojsons", ".sqlite",
                   ".gdb", ".tab", ".mif")


def available() -> bool:
    """Whether GDAL (pyogrio, the ``gis`` extra) is installed."""
    return importlib.util.find_spec("pyogrio") is not None


def read_geojson(path: str | Path, text: str) -> Rings | None:
    """A GeoJSON file through GDAL, its features under boustro's rules (see
    :mod:`boustro.formats.geojson`). GDAL ignores the document's ``crs_proj4`` member (boustro's
    own output carries one); it is taken from ``text``, the file's contents.

    ``None`` where GDAL cannot open the file, finds no feature, or reads a feature without a
    geometry (none, or one it could not parse): boustro's own reader then reads it, and where
    something is wrong says what and where (the line and column of bad JSON, the feature and
    ring of a bad geometry)."""
    try:
        features, crs = layer_features(path)
    except InputError:
        return None
    if any(f["geometry"] is None for f in features):
        return None
    if '"crs_proj4"' in text:  # a cheap test before parsing the document for one member
        own = json.loads(text).get("crs_proj4")
        crs = own if isinstance(own, str) else crs
    doc: dict = {"type": "FeatureCollection", "features": features}
    if crs is not None:
        doc["crs_proj4"] = crs
    return parse_geojson(json.dumps(doc), str(path))


def read_kml(path: str | Path) -> Rings | None:
    """The polygons of every layer (folder) of a KML or KMZ file through GDAL, placemarks
    numbered across the layers in order; a placemark named or described as an exclusion zone
    is a zone (see :mod:`boustro.formats.kml`), its lines and points are not rings. ``None``
    where GDAL cannot read it or finds no polygon (boustro's own reader then says why)."""
    try:
        import pyogrio
        import pyogrio.raw

        layers = [str(row[0]) for row in pyogrio.list_layers(path)]
        read = [pyogrio.raw.read(path, layer=name) for name in layers]
    except Exception:  # GDAL's own errors: boustro's reader names the problem
        return None
    features = []
    for meta, _, geoms, values in read:
        fields = {str(f).lower(): i for i, f in enumerate(meta["fields"])}

        def text(field: str, k: int, _fields=fields, _values=values) -> str:
            i = _fields.get(field)
            v = None if i is None else _values[i][k]
            return v.strip() if isinstance(v, str) else ""

        for k, wkb in enumerate(geoms):
            geom = shapely.from_wkb(wkb) if wkb is not None else None
            title = text("name", k)
            if geom is not None and geom.geom_type == "Point" and is_home(title, text("kind", k)):
                features.append({"type": "Feature", "properties": {"kind": "home"},
                                 "geometry": mapping(geom)})
                continue
            polys = polygons_of(geom) if geom is not None else []
            if not polys:
                continue
            props = {"name": title} if title else {}
            kind = kind_of(title, text("description", k))
            if kind:
                props["kind"] = kind
            features.append({"type": "Feature", "properties": props,
                             "geometry": mapping(shapely.MultiPolygon(polys))})
    if not features:
        return None
    return parse_geojson(json.dumps({"type": "FeatureCollection", "features": features}),
                         str(path))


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
        raise MissingExtra(f"{path}: reading this format (through GDAL)", "gis") from None
    p = Path(path)
    try:
        layers = [str(row[0]) for row in pyogrio.list_layers(p)]
    except Exception as e:  # GDAL's errors carry their own message
        raise InputError(f"{p}: GDAL cannot open it ({e})") from None
    if layer is not None and layer not in layers:
        raise InputError(f"{p}: no layer {layer!r} (layers: {', '.join(layers)}) (`layer`)")
    try:
        meta, _, geoms, values = pyogrio.raw.read(p, layer=layer, where=where)
    except Exception as e:
        what = f" with `where` {where!r}" if where else ""
        raise InputError(f"{p}: GDAL cannot read it{what} ({e})") from None
    layer_crs = meta.get("crs")
    if layer_crs is None and crs in (None, "auto"):
        raise InputError(f"{p}: the layer has no CRS (a Shapefile without its .prj?): say "
                         "what it is with `crs` EPSG:...")
    fields = [str(f) for f in meta["fields"]]
    features = []
    for k, wkb in enumerate(geoms):
        props = {a: _plain(values[i][k]) for i, a in enumerate(fields)}
        props = {a: v for a, v in props.items() if v is not None}
        with np.errstate(invalid="ignore"):  # NaN coordinates: the rules name them later
            geom = None if wkb is None else mapping(shapely.from_wkb(wkb))
        features.append({"type": "Feature", "properties": props, "geometry": geom})
    if not features:
        raise InputError(f"{p}: no features" + (f" where {where}" if where else ""))
    return features, (None if layer_crs is None or _lonlat(layer_crs) else layer_crs)


def _plain(v):
    """An attribute as a JSON value: numpy scalars as Python ones, dates and times as ISO 8601
    text, NaN and NaT as nothing."""
    if isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, float) and not np.isfinite(v):
        return None
    if isinstance(v, datetime.date | datetime.time):
        return v.isoformat()
    if isinstance(v, bytes):
        return v.hex()
    return v


def _lonlat(crs: str) -> bool:
    from pyproj import CRS

    c = CRS.from_user_input(crs)
    if not c.is_geographic:
        return False
    # EPSG:4326's datum is "World Geodetic System 1984 ensemble", CRS84's "WGS 84".
    return c.to_epsg() == 4326 or (c.ellipsoid is not None and any(
        k in (c.datum.name or "") for k in ("WGS 84", "World Geodetic System 1984")))


__all__ = ["GDAL_EXTENSIONS", "available", "layer_features", "read_gdal", "read_geojson",
           "read_kml"]
