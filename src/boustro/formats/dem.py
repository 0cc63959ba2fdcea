"""Digital elevation models (GeoTIFF or any raster rasterio reads), as a
:class:`boustro.terrain.Terrain` in the planning frame.

The raster's own CRS is honoured (a raster without one is an error): planning metres go to
lon/lat through the plan's frame and on to the raster's CRS through pyproj. Elevations are
interpolated bilinearly between cell centres; nodata and points outside the raster are NaN,
which the terrain stage turns into an error naming the place. Band 1 is read whole: a DEM
of a survey site is a few million cells at most.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import InputError, MissingExtra
from ..geo import LONLAT, transformer
from ..terrain import Terrain


def read_dem(path: str | Path, frame) -> Terrain:
    """The elevation of the DEM at ``path`` for points in ``frame``'s planning metres."""
    try:
        import rasterio
    except ImportError:
        raise MissingExtra(f"{path}: reading a DEM", "terrain") from None
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: no such file (`dem`)")
    try:
        with rasterio.open(p) as src:
            if src.crs is None:
                raise InputError(f"{p}: the DEM has no CRS (`dem`): georeference it first")
            band = src.read(1, masked=True).astype(float).filled(np.nan)
            inverse = ~src.transform
            crs = src.crs.to_string()
            res = src.res
            geographic = src.crs.is_geographic
            lat = min(abs(src.bounds.bottom), abs(src.bounds.top))
    except rasterio.errors.RasterioError as e:
        raise InputError(f"{p}: cannot be read as a raster ({e}) (`dem`)") from None
    to_dem = transformer(LONLAT, crs)

    def ground(pts: np.ndarray) -> np.ndarray:
        ll = frame.to_lonlat(np.asarray(pts, float)[:, :2])
        x, y = to_dem.transform(ll[:, 0], ll[:, 1])
        a, b, c, d, e, f = inverse[:6]
        x, y = np.asarray(x), np.asarray(y)
        col, row = a * x + b * y + c, d * x + e * y + f
        return _bilinear(band, row - 0.5, col - 0.5)

    cell = min(res)
    if geographic:  # degrees: a cell's size on the ground, at the raster's latitude
        cell *= 111_320.0 * math.cos(math.radians(min(lat, 89.0)))
    return Terrain(ground, max(cell, 0.5), name=str(p))


def _bilinear(band: np.ndarray, r: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``band`` at fractional (row, column) positions of cell centres (clamped to the
    outermost centres within the raster's edge cells); NaN outside the raster."""
    h, w = band.shape
    inside = (r >= -0.5) & (c >= -0.5) & (r <= h - 0.5) & (c <= w - 0.5)
    r, c = np.clip(r, 0, h - 1), np.clip(c, 0, w - 1)
    r0 = np.clip(np.floor(r).astype(int), 0, max(h - 2, 0))
    c0 = np.clip(np.floor(c).astype(int), 0, max(w - 2, 0))
    r1, c1 = np.minimum(r0 + 1, h - 1), np.minimum(c0 + 1, w - 1)
    fr, fc = r - r0, c - c0
    z = (band[r0, c0] * (1 - fr) * (1 - fc) + band[r0, c1] * (1 - fr) * fc
         + band[r1, c0] * fr * (1 - fc) + band[r1, c1] * fr * fc)
    return np.where(inside, z, np.nan)


__all__ = ["read_dem"]
