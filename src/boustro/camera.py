"""Camera geometry: ground sampling distance, footprint, line spacing and trigger distance.

Pinhole model over flat ground: a sensor ``w x h`` mm behind a lens of focal length ``f`` mm
sees, from ``altitude`` m, a ground footprint of ``altitude * w / f`` by ``altitude * h / f`` m.
In landscape mode the sensor's long side lies across the track (it sets the line spacing); in
portrait mode along it. Overlaps are fractions (0.8 = 80 %).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import cache
from importlib import resources

from .errors import InvalidSettings

DEFAULT_SIDE_OVERLAP = 0.8
DEFAULT_FRONT_OVERLAP = 0.8


@dataclass(frozen=True)
class Camera:
    """Sensor size (mm), focal length (mm), image size (px) and how it is mounted."""

    sensor_width: float
    sensor_height: float
    focal: float
    image_width: int
    image_height: int
    portrait: bool = False
    name: str = "custom"

    def __post_init__(self) -> None:
        for opt, what, v in (("sensor_width", "the width", self.sensor_width),
                             ("sensor_height", "the height", self.sensor_height),
                             ("focal", "it", self.focal),
                             ("image_width", "the width", self.image_width),
                             ("image_height", "the height", self.image_height)):
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise InvalidSettings(opt, f"{what} must be a positive number, got {v!r}")

    def gsd(self, altitude: float) -> float:
        """Ground sampling distance in cm/px at ``altitude`` m (across the image width)."""
        return altitude * self.sensor_width * 100.0 / (self.image_width * self.focal)

    def altitude_for_gsd(self, gsd_cm: float) -> float:
        """The altitude (m) that gives a ground sampling distance of ``gsd_cm`` cm/px."""
        if not (math.isfinite(gsd_cm) and gsd_cm > 0):
            raise InvalidSettings("gsd", f"must be a positive number of cm/px, got {gsd_cm!r}")
        return gsd_cm * self.image_width * self.focal / (self.sensor_width * 100.0)

    def footprint(self, altitude: float) -> tuple[float, float]:
        """Ground footprint (across track, along track) in metres at ``altitude`` m."""
        wide = altitude * self.sensor_width / self.focal
        tall = altitude * self.sensor_height / self.focal
        return (tall, wide) if self.portrait else (wide, tall)

    def spacing(self, altitude: float, side_overlap: float = DEFAULT_SIDE_OVERLAP) -> float:
        """Distance between neighbouring legs: across-track footprint times (1 - overlap)."""
        _overlap("side_overlap", side_overlap)
        return self.footprint(altitude)[0] * (1.0 - side_overlap)

    def trigger_distance(self, altitude: float,
                         front_overlap: float = DEFAULT_FRONT_OVERLAP) -> float:
        """Distance between photos along a leg: along-track footprint times (1 - overlap)."""
        _overlap("front_overlap", front_overlap)
        return self.footprint(altitude)[1] * (1.0 - front_overlap)


def _overlap(option: str, value: float) -> None:
    if not (math.isfinite(value) and 0.0 <= value < 1.0):
        raise InvalidSettings(option, f"must be a fraction in [0, 1) (0.8 = 80 %), got {value!r}")


@cache
def presets() -> dict[str, tuple[Camera, str, str]]:
    """Camera presets by name: (camera, label, source of the numbers)."""
    text = resources.files("boustro").joinpath("data/cameras.json").read_text(encoding="utf-8")
    out = {}
    for c in json.loads(text)["cameras"]:
        cam = Camera(c["sensor_width"], c["sensor_height"], c["focal"], c["image_width"],
                     c["image_height"], name=c["name"])
        out[c["name"]] = (cam, c["label"], c["source"])
    return out


def preset(name: str, portrait: bool = False) -> Camera:
    """The preset camera ``name`` (see ``boustro cameras``)."""
    table = presets()
    if name not in table:
        raise InvalidSettings("camera", f"unknown camera {name!r}; known: {', '.join(table)}")
    cam = table[name][0]
    return Camera(cam.sensor_width, cam.sensor_height, cam.focal, cam.image_width,
                  cam.image_height, portrait, cam.name)


__all__ = ["DEFAULT_FRONT_OVERLAP", "DEFAULT_SIDE_OVERLAP", "Camera", "preset", "presets"]
