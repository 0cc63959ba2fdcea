"""Writes examples/hill.tif: a synthetic DEM (EPSG:4326, about 2 m cells, deflate) of flat
ground at 100 m AMSL with an 80 m cone hill 120 m round at 23.8010 E, 61.5008 N, under the
a_L_2holes field. Run: .venv/bin/python examples/make_hill.py"""

import math
from pathlib import Path

import numpy as np
import rasterio
from rasterio.transform import from_origin

APEX, M_PER_DEG = (23.8010, 61.5008), 111_320.0
res_x, res_y = 2 / (M_PER_DEG * math.cos(math.radians(61.5))), 2 / M_PER_DEG
x0, y0, w, h = 23.7975, 61.5030, 225, 325
lon = x0 + (np.arange(w) + 0.5) * res_x
lat = y0 - (np.arange(h) + 0.5) * res_y
LON, LAT = np.meshgrid(lon, lat)
r = np.hypot((LON - APEX[0]) * M_PER_DEG * math.cos(math.radians(APEX[1])),
             (LAT - APEX[1]) * M_PER_DEG)
z = (100 + np.clip(80 * (1 - r / 120), 0, None)).astype("float32")
with rasterio.open(Path(__file__).with_name("hill.tif"), "w", driver="GTiff", width=w,
                   height=h, count=1, dtype="float32", crs="EPSG:4326", compress="deflate",
                   transform=from_origin(x0, y0, res_x, res_y), nodata=-9999) as dst:
    dst.write(z, 1)
