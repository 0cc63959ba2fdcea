"""Lon/lat to local metres and back (pyproj), so that every distance is planned in metres.

The planning CRS is a transverse Mercator centred on the region with scale factor 1, which
works the same everywhere (across UTM zone edges, near the poles, across the antimeridian).
It is preferred over the region's UTM zone because UTM's scale factor (0.9996 on the central
meridian, up to 1.0004 at the zone edge) and its grid convergence (degrees away from the
central meridian) would put legs centimetres to decimetres off the true spacing and heading on
a field a few hundred metres across. Never Web Mercator. For regions up to 50 km across the
round trip is well within 1 mm and the scale error below 1e-5.

Sweep angles and wind directions are true headings; :meth:`GeoFrame.grid_north` gives the
bearing of true north in the planning grid so the planner can turn one into the other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from pyproj import Transformer

from .errors import InvalidRegion, InvalidSettings

LONLAT = "EPSG:4326"


@dataclass(frozen=True)
class GeoFrame:
    """A pair of CRSs: the input's (``source``) and the planning one (``local``, metres).

    ``lon_shift`` (degrees) is added to longitudes before projecting, to unwrap regions that
    cross the antimeridian; it is taken off again on the way back.
    """

    source: str
    local: str
    lon_shift: float = 0.0
    _fwd: Transformer | None = field(default=None, compare=False, repr=False)
    _inv: Transformer | None = field(default=None, compare=False, repr=False)

    @property
    def identity(self) -> bool:
        return self.source == self.local

    def _transformers(self) -> tuple[Transformer, Transformer]:
        if self._fwd is None:
            fwd, inv = transformer(self.source, self.local), transformer(self.local,
                                                                           self.source)
            object.__setattr__(self, "_fwd", fwd)
            object.__setattr__(self, "_inv", inv)
        return self._fwd, self._inv  # type: ignore[return-value]

    def to_local(self, pts: np.ndarray) -> np.ndarray:
        """``(n, 2)`` input coordinates (lon, lat for a geographic input) to metres."""
        pts = np.asarray(pts, float).reshape(-1, 2)
        if self.identity:
            return pts.copy()
        lon = pts[:, 0]
        if self.lon_shift:
            lon = np.where(lon < 0, lon + self.lon_shift, lon)
        x, y = self._transformers()[0].transform(lon, pts[:, 1])
        return np.column_stack([x, y])

    def to_source(self, pts: np.ndarray) -> np.ndarray:
        """``(n, 2)`` metres back to input coordinates."""
        pts = np.asarray(pts, float).reshape(-1, 2)
        if self.identity:
            return pts.copy()
        lon, lat = self._transformers()[1].transform(pts[:, 0], pts[:, 1])
        lon = np.asarray(lon)
        if self.lon_shift:
            lon = np.where(lon > 180.0, lon - 360.0, lon)
        return np.column_stack([lon, lat])

    def grid_north(self, x: float, y: float) -> float:
        """Bearing of true north in the planning grid at local point ``(x, y)``, degrees
        clockwise from grid north; 0 for a frame without a known CRS (``"local"``)."""
        if self.local == "local":
            return 0.0
        geo, back = transformer(self.local, LONLAT), transformer(LONLAT, self.local)
        lon, lat = geo.transform(x, y)
        dlat = 1e-4 if lat < 89.0 else -1e-4
        x1, y1 = back.transform(lon, lat + dlat)
        bearing = math.degrees(math.atan2(x1 - x, y1 - y))
        return bearing if dlat > 0 else bearing - 180.0

    def point_to_source(self, x: float, y: float) -> tuple[float, float]:
        p = self.to_source(np.array([[x, y]]))[0]
        return float(p[0]), float(p[1])

    def place(self, x: float, y: float) -> str:
        """A planning point as the user wrote points: ``(lon, lat)`` to 6 decimals (about
        0.1 m) for a geographic input, else the input's metres to 2."""
        sx, sy = self.point_to_source(x, y)
        if self.source == LONLAT:
            return f"({sx:.6f}, {sy:.6f})"
        return f"({sx:.2f}, {sy:.2f})"

    @property
    def placed(self) -> bool:
        """Whether the frame knows where it is on Earth (every frame but ``"local"``)."""
        return self.local != "local"

    def to_lonlat(self, pts: np.ndarray) -> np.ndarray:
        """``(n, 2)`` planning metres to WGS84 ``(lon, lat)`` degrees, whatever the input CRS:
        what mission files need. Raises :class:`NotPlaced` for a ``"local"`` frame."""
        pts = np.asarray(pts, float).reshape(-1, 2)
        if not self.placed:
            raise NotPlaced()
        if self.source == LONLAT:
            return self.to_source(pts)
        lon, lat = _to_wgs84(self.local).transform(pts[:, 0], pts[:, 1])
        lon = (np.asarray(lon) + 180.0) % 360.0 - 180.0
        return np.column_stack([lon, lat])


class NotPlaced(InvalidSettings):
    """A mission was asked of a region in local metres with no place on Earth."""

    def __init__(self) -> None:
        super().__init__("crs", "the input is in local metres with no place on Earth, so a "
                         "mission file cannot say where to fly: give its CRS (crs='EPSG:...') "
                         "or place its origin (origin=(lon, lat))")


def _to_wgs84(crs: str) -> Transformer:
    return transformer(crs, LONLAT)


@lru_cache(maxsize=64)
def transformer(a, b) -> Transformer:
    """A pyproj transformer from CRS ``a`` to ``b``, x/y order, cached (imported here: pyproj
    takes a tenth of a second to import, which a run that needs no projection should not
    pay)."""
    from pyproj import Transformer

    return Transformer.from_crs(a, b, always_xy=True)


def origin_frame(lon: float, lat: float) -> GeoFrame:
    """A frame for local metres whose origin ``(0, 0)`` lies at ``(lon, lat)``: a transverse
    Mercator centred there (scale 1), x east and y north."""
    if not (math.isfinite(lon) and math.isfinite(lat) and abs(lon) <= 180 and abs(lat) < 90):
        raise InvalidSettings("origin", f"must be lon,lat in degrees (|lon| <= 180, |lat| < 90), "
                              f"got {lon!r},{lat!r}")
    crs = _tmerc(lon, lat)
    return GeoFrame(crs, crs)


def _tmerc(lon0: float, lat0: float) -> str:
    return (f"+proj=tmerc +lat_0={lat0:.9f} +lon_0={lon0:.9f} +k=1 +x_0=0 +y_0=0 "
            "+ellps=WGS84 +units=m +no_defs")


def local_frame(crs: str) -> GeoFrame:
    """A frame for input already in a metric CRS (plan in it directly)."""
    return GeoFrame(crs, crs)


def check_lonlat(rings: list[tuple[str, np.ndarray]]) -> None:
    """Refuse longitudes outside [-180, 180] and latitudes outside [-90, 90], naming the ring
    and vertex; a ring whose 'latitudes' look like longitudes is reported as swapped."""
    for label, pts in rings:
        pts = np.asarray(pts, float)
        if not len(pts):
            continue
        bad = ~np.isfinite(pts[:, :2]).all(axis=1)
        if bad.any():
            raise InvalidRegion("coordinate is NaN or infinite", ring=label,
                                vertex=int(np.argmax(bad)))
        lon, lat = pts[:, 0], pts[:, 1]
        bad_lat = np.abs(lat) > 90
        bad_lon = np.abs(lon) > 180
        if bad_lat.any():
            i = int(np.argmax(bad_lat))
            hint = (" (are longitude and latitude swapped? GeoJSON is [lon, lat])"
                    if np.all(np.abs(lon) <= 90) else "")
            raise InvalidRegion(f"latitude {lat[i]:.9g} is outside [-90, 90]{hint}", ring=label,
                                vertex=i, point=(float(lon[i]), float(lat[i])))
        if bad_lon.any():
            i = int(np.argmax(bad_lon))
            raise InvalidRegion(f"longitude {lon[i]:.9g} is outside [-180, 180]", ring=label,
                                vertex=i, point=(float(lon[i]), float(lat[i])))


def lonlat_frame(points: np.ndarray) -> GeoFrame:
    """The planning frame for lon/lat points: a transverse Mercator centred on their bounding
    box, to a thousandth of a degree (longitudes unwrapped across the antimeridian)."""
    pts = np.asarray(points, float).reshape(-1, 2)
    lon, lat = pts[:, 0], pts[:, 1]
    shift = 0.0
    if np.ptp(lon) > 180.0:  # across the antimeridian: unwrap the western longitudes
        shift = 360.0
        lon = np.where(lon < 0, lon + 360.0, lon)
    # The centre to a thousandth of a degree (100 m or less off the box's centre costs a scale
    # error below 1e-9): a drawing being edited keeps its projection, and its transformers.
    lon0 = round(0.5 * (float(lon.min()) + float(lon.max())), 3)
    lat0 = round(0.5 * (float(lat.min()) + float(lat.max())), 3)
    return GeoFrame(LONLAT, _tmerc(lon0, lat0), shift)


def frame_for(rings: list[tuple[str, np.ndarray]], declared: str | None, crs: str = "auto",
              origin: tuple[float, float] | None = None) -> GeoFrame:
    """The planning frame for labelled rings ``(label, (n, 2) coordinates)`` read from a file.

    ``declared`` is the CRS the file states (``None`` for lon/lat, ``"local"`` for a format
    always in metres). ``crs``: ``"auto"`` (the declared CRS, else lon/lat), ``"lonlat"``,
    ``"local"`` (coordinates already in metres) or any pyproj CRS string. Lon/lat and Web
    Mercator inputs are projected to a transverse Mercator centred on the region; other
    metric CRSs are planned in directly. ``origin`` (lon, lat) places local metres on Earth:
    their (0, 0) lies there; it applies to local metres only.
    """
    choice = crs.strip()
    if choice == "auto":
        choice = declared or "lonlat"
    if origin is not None and choice != "local":
        raise InvalidSettings("origin", f"places local metres on Earth; the input is in "
                              f"{'lon/lat' if choice == 'lonlat' else choice} already")
    if choice == "local":
        return origin_frame(*origin) if origin is not None else local_frame("local")
    pts = np.vstack([c[:, :2] for _, c in rings if len(c)])
    pts = pts[np.isfinite(pts).all(axis=1)]
    if choice == "lonlat":
        check_lonlat(rings)
        return lonlat_frame(pts)
    from pyproj import CRS
    from pyproj.exceptions import CRSError

    try:
        src = CRS.from_user_input(choice)
    except CRSError as e:
        raise InvalidSettings("crs", f"unknown CRS {choice!r} ({e})") from None
    if src.is_geographic:
        check_lonlat(rings)
        f = lonlat_frame(pts)
        return GeoFrame(choice, f.local, f.lon_shift)
    units = {ax.unit_name for ax in src.axis_info}
    web_mercator = "pseudo-mercator" in src.name.lower() or src.to_epsg() == 3857
    if units <= {"metre"} and not web_mercator:
        return local_frame(choice)
    lon, lat = transformer(src.to_wkt(), LONLAT).transform(pts[:, 0], pts[:, 1])
    f = lonlat_frame(np.column_stack([lon, lat]))
    return GeoFrame(choice, f.local, f.lon_shift)


__all__ = [
    "LONLAT",
    "GeoFrame",
    "NotPlaced",
    "check_lonlat",
    "frame_for",
    "local_frame",
    "lonlat_frame",
    "origin_frame",
    "transformer",
]
