"""Shared fixtures: paths to the test regions (tests/data, and ../shared for the GPL-3
reference regions) and small region builders."""

from __future__ import annotations

import os
import socket
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

import boustro

# CI (`.ci/run`) draws the same examples every run, so a red CI is a change's doing, not the
# draw's; `make test` elsewhere draws new ones each time (and `bench/fuzz.py` thousands).
settings.register_profile("ci", derandomize=True, database=None)
if os.environ.get("HYPOTHESIS_PROFILE"):
    settings.load_profile(os.environ["HYPOTHESIS_PROFILE"])

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"
DATA = Path(__file__).resolve().parent / "data"


#: Shared folders copied into tests/data (see tests/data/PROVENANCE.md).
COPIED = {("cases",): DATA / "cases", ("reference", "fields"): DATA / "fields"}


def shared(*parts: str) -> Path:
    """A test region: from tests/data where it was copied, else from ../shared (the GPL-3
    reference regions), skipping the test when that is not there."""
    for prefix, folder in COPIED.items():
        if parts[: len(prefix)] == prefix:
            return folder.joinpath(*parts[len(prefix):])
    p = SHARED.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"the GPL-3 reference regions are not copied into tests/data; not found: {p}")
    return p


def rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], float)


def region(outer, *holes) -> boustro.Region:
    return boustro.region_from_polygon(outer, holes)


@pytest.fixture(scope="session")
def mavsdk_system():
    """A MAVSDK ground station connected over UDP on 127.0.0.1 to a fake autopilot that
    pymavlink makes by sending heartbeats (MAVSDK's import calls need a connected system)."""
    mavsdk = pytest.importorskip("mavsdk.mavsdk")
    from mavsdk.component_type import ComponentType
    from pymavlink import mavutil

    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    m = mavsdk.Mavsdk(mavsdk.Configuration.create_with_component_type(
        ComponentType.GROUND_STATION))
    m.add_any_connection(f"udpin://127.0.0.1:{port}")
    stop = threading.Event()

    def beat():
        conn = mavutil.mavlink_connection(f"udpout:127.0.0.1:{port}", source_system=1,
                                          source_component=1)
        deadline = time.monotonic() + 120
        while not stop.is_set() and time.monotonic() < deadline:
            conn.mav.heartbeat_send(mavutil.mavlink.MAV_TYPE_QUADROTOR,
                                    mavutil.mavlink.MAV_AUTOPILOT_PX4, 0, 0, 0)
            time.sleep(0.2)

    t = threading.Thread(target=beat, daemon=True)
    t.start()
    system = m.first_autopilot(10.0)
    if system is None:
        stop.set()
        pytest.skip("MAVSDK saw no system on loopback")
    yield system
    stop.set()
    t.join(timeout=2)


@pytest.fixture(scope="module")
def server_url():
    """The web app served by uvicorn on a free loopback port, for the browser tests."""
    uvicorn = pytest.importorskip("uvicorn")
    from boustro.server import create_app

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    server = uvicorn.Server(uvicorn.Config(create_app(), host="127.0.0.1", port=port,
                                           log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    while not server.started:
        time.sleep(0.02)
    yield f"http://127.0.0.1:{port}/"
    server.should_exit = True
    thread.join(5)


def tightest_radius(path) -> float:
    """The oracle: the smallest circle through three consecutive vertices, vertices closer
    than a tenth of a millimetre taken as one (where pieces meet, arithmetic leaves such
    pairs, and the file rounds to 1e-9)."""
    p = np.asarray(path, float)
    p = p[np.r_[True, np.hypot(*np.diff(p, axis=0).T) > 1e-4]]
    best = np.inf
    for a, b, c in zip(p[:-2], p[1:-1], p[2:], strict=True):
        area2 = abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        if area2 > 1e-12 * np.hypot(*(b - a)) * np.hypot(*(c - b)):
            best = min(best, np.hypot(*(b - a)) * np.hypot(*(c - b)) * np.hypot(*(a - c))
                       / (2 * area2))
    return best


#: Tests started first. The planner on two processes forks, which it does only while this
#: process has no other threads (MAVSDK's fixture starts some for the session): first, it
#: runs. Then the slowest (tens of seconds each here: ``pytest --durations``), so that the
#: two workers of ``make test`` (xdist hands tests out in turn) finish together instead of
#: one waiting on a long test that began last.
SLOW_FIRST = ("test_candidates_planned_on_two_processes_give_the_same_choice",
              "test_a_thousand_zones_plan_safely",
              "test_a_batch_with_bad_fields_in_a_pool_and_on_a_dask_cluster",
              "test_random_regions_plan_safely_or_fail_by_name",
              "test_draw_plan_download_and_drag_in_chromium")


def pytest_collection_modifyitems(items: list) -> None:
    rank = {name: k for k, name in enumerate(SLOW_FIRST)}
    items.sort(key=lambda item: rank.get(getattr(item, "originalname", item.name), len(rank)))
