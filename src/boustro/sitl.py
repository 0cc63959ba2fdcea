"""Flying a mission in ArduPilot's software-in-the-loop simulator (SITL): the judge of the
time model, the margins and the fence (the ``sitl`` extra: pymavlink).

The simulator is a separate program the user builds from ArduPilot (``./waf configure --board
sitl && ./waf copter``) and names (``binary``, or the ``BOUSTRO_SITL`` environment variable).
:func:`fly` starts it in a temporary folder at the mission's planned home, uploads the
mission and its fence with the MAVLink mission protocol, arms in GUIDED, starts the mission
and records, every 0.1 s of simulated time, the simulator's true position (SIMSTATE) and the
autopilot's estimate (GLOBAL_POSITION_INT) until the vehicle has landed and disarmed. Every
time is simulated time (``time_boot_ms``), whatever the speed-up.

Only loopback: the simulator serves MAVLink on ``127.0.0.1:5760 + 10 * instance``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import InputError, MissingExtra

#: Commands of a QGroundControl ``.plan`` fence, as the mission protocol's fence items.
FENCE_INCLUSION, FENCE_EXCLUSION = 5001, 5002
#: MAVLink message ids asked for: SIMSTATE, GLOBAL_POSITION_INT, FENCE_STATUS,
#: EXTENDED_SYS_STATE.
_STREAMS = {164: 100_000, 33: 100_000, 162: 500_000, 245: 500_000}
#: ArduCopter's flight modes by number (GUIDED to arm, AUTO for the mission).
GUIDED, AUTO = 4, 3


@dataclass
class Flight:
    """What SITL flew: ``t`` seconds of simulated time since boot, ``truth`` and
    ``estimate`` ``(n, 2)`` (lat, lon) degrees, ``alt`` metres above home and ``amsl``
    metres above mean sea level (both the estimate), the mission's upload result and the
    fence breaches the autopilot reported."""

    t: np.ndarray
    truth: np.ndarray
    estimate: np.ndarray
    alt: np.ndarray
    amsl: np.ndarray
    accepted: bool
    items: int
    breaches: int = 0
    messages: list[str] = field(default_factory=list)

    def airborne(self, above: float = 0.3) -> tuple[float, float]:
        """Take-off and touchdown times (s): the first and last sample more than ``above``
        metres above home."""
        up = np.flatnonzero(self.alt > above)
        if not len(up):
            raise RuntimeError("the vehicle never left the ground")
        return float(self.t[up[0]]), float(self.t[up[-1]])


def binary(given: str | Path | None = None) -> Path | None:
    """The SITL program: ``given``, else ``$BOUSTRO_SITL``, else ``../shared/sitl/arducopter``
    beside a checkout; ``None`` where none exists."""
    for c in (given, os.environ.get("BOUSTRO_SITL"),
              Path(__file__).resolve().parents[2].parent / "shared" / "sitl" / "arducopter"):
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return Path(c)
    return None


def plan_items(doc: dict) -> tuple[list[tuple], list[tuple], tuple[float, float, float]]:
    """A ``.plan`` document's mission items as ``(command, frame, p1..p4, lat, lon, alt)``,
    its fence items as ``(command, vertex count, lat, lon)`` and its planned home."""
    items = []
    for it in doc["mission"]["items"]:
        p = it["params"]
        items.append((it["command"], it["frame"], *(float(v or 0) for v in p[:4]),
                      float(p[4] or 0), float(p[5] or 0), float(p[6] or 0)))
    fence = []
    for poly in doc["geoFence"]["polygons"]:
        cmd = FENCE_INCLUSION if poly["inclusion"] else FENCE_EXCLUSION
        fence += [(cmd, len(poly["polygon"]), lat, lon) for lat, lon in poly["polygon"]]
    lat, lon, alt = doc["mission"]["plannedHomePosition"]
    return items, fence, (float(lat), float(lon), float(alt))


def fly(plan: dict, program: str | Path | None = None, *, speedup: float = 10.0,
        params: dict[str, float] | None = None, instance: int | None = None,
        timeout_s: float = 900.0, defaults: str | Path | None = None) -> Flight:
    """Fly the ``.plan`` document ``plan`` in SITL (see the module docstring); ``params``
    are set before the upload (``FENCE_ENABLE`` and the like); ``timeout_s`` bounds the wall
    time. Raises :class:`~boustro.errors.InputError` where no SITL program is found."""
    try:
        from pymavlink import mavutil
    except ImportError:
        raise MissingExtra("flying a mission in SITL", "sitl") from None
    exe = binary(program)
    if exe is None:
        raise InputError("no SITL program found: build ArduCopter's (./waf configure --board "
                         "sitl && ./waf copter) and name it (BOUSTRO_SITL=...)")
    items, fence, home = plan_items(plan)
    instance = _free_instance() if instance is None else instance
    defaults = defaults or exe.parent / "copter.parm"
    with tempfile.TemporaryDirectory(prefix="boustro-sitl-") as tmp:
        cmd = [str(exe), "--model", "quad", "--speedup", f"{speedup:g}", "--home",
               f"{home[0]},{home[1]},{home[2]},0", f"-I{instance}", "-w"]
        if Path(defaults).is_file():
            cmd += ["--defaults", str(defaults)]
        proc = subprocess.Popen(cmd, cwd=tmp, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        try:
            link = _connect(mavutil, 5760 + 10 * instance, proc)
            return _run(link, mavutil.mavlink, items, fence, params or {},
                        time.monotonic() + timeout_s)
        finally:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
            shutil.rmtree(tmp, ignore_errors=True)


def _free_instance() -> int:
    """The first SITL instance whose MAVLink port (5760 + 10 n) is free on loopback."""
    import socket

    for n in range(32):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", 5760 + 10 * n))
                return n
            except OSError:
                continue
    raise RuntimeError("no free SITL instance port on 127.0.0.1 (5760-6070)")


def _connect(mavutil, port: int, proc):
    deadline = time.monotonic() + 30
    while True:
        try:
            link = mavutil.mavlink_connection(f"tcp:127.0.0.1:{port}", source_system=255,
                                              autoreconnect=False)
            if link.wait_heartbeat(timeout=10) is not None:
                return link
        except OSError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError("the SITL program did not start")
        time.sleep(0.5)


def _run(link, mav, items, fence, params, deadline) -> Flight:
    sysid, comp = link.target_system, 1  # the autopilot (its first heartbeat may be another's)
    link.target_component = comp
    for msg_id, us in _STREAMS.items():
        link.mav.command_long_send(sysid, comp, mav.MAV_CMD_SET_MESSAGE_INTERVAL, 0, msg_id,
                                   us, 0, 0, 0, 0, 0)
    for name, value in params.items():
        link.mav.param_set_send(sysid, comp, name.encode(), float(value),
                                mav.MAV_PARAM_TYPE_REAL32)
    log = _Log()
    # The mission protocol refuses an upload straight after boot (MAV_MISSION_NO_SPACE):
    # try again until it is accepted.
    accepted = False
    while not accepted and time.monotonic() < deadline:
        accepted = _upload(link, mav, _mission(mav, items), mav.MAV_MISSION_TYPE_MISSION, log)
        if not accepted:
            log.wait(link, 2.0)
    if fence:
        _upload(link, mav, _fence_items(mav, fence), mav.MAV_MISSION_TYPE_FENCE, log)
    # Arming is refused until the EKF has a position; once armed, the mission starts at
    # once (GUIDED disarms a vehicle left on the ground).
    while time.monotonic() < deadline and log.mode != AUTO:
        link.set_mode(GUIDED)
        log.acks.clear()
        link.mav.command_long_send(sysid, comp, mav.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1,
                                   0, 0, 0, 0, 0, 0)
        log.wait(link, 1.0, until=lambda: mav.MAV_CMD_COMPONENT_ARM_DISARM in log.acks)
        if log.acks.get(mav.MAV_CMD_COMPONENT_ARM_DISARM) == mav.MAV_RESULT_ACCEPTED:
            link.mav.command_long_send(sysid, comp, mav.MAV_CMD_MISSION_START, 0, 0, 0, 0, 0,
                                       0, 0, 0)
            log.wait(link, 1.0, until=lambda: log.mode == AUTO)
        else:
            log.wait(link, 1.0)
    while time.monotonic() < deadline and (log.armed or log.mode != AUTO):
        log.wait(link, 1.0)
        if not log.armed:
            break
    return log.flight(accepted, len(items))


def _mission(mav, items) -> list:
    """MISSION_ITEM_INT messages: home first (item 0, which ArduPilot overwrites), then the
    plan's items."""
    out = []
    seq = [(16, 0, 0, 0, 0, 0, *items[0][6:8], 0.0), *items]
    for k, (cmd, frame, p1, p2, p3, p4, lat, lon, alt) in enumerate(seq):
        out.append(mav.MAVLink_mission_item_int_message(
            0, 0, k, frame, cmd, 0, 1, p1, p2, p3, p4, round(lat * 1e7),
            round(lon * 1e7), alt, mav.MAV_MISSION_TYPE_MISSION))
    return out


def _fence_items(mav, fence) -> list:
    return [mav.MAVLink_mission_item_int_message(
        0, 0, k, mav.MAV_FRAME_GLOBAL, cmd, 0, 1, float(n), 0, 0, 0, round(lat * 1e7),
        round(lon * 1e7), 0, mav.MAV_MISSION_TYPE_FENCE)
        for k, (cmd, n, lat, lon) in enumerate(fence)]


def _upload(link, mav, msgs, kind, log) -> bool:
    sysid, comp = link.target_system, link.target_component
    link.mav.mission_count_send(sysid, comp, len(msgs), kind)
    end = time.monotonic() + 20
    while time.monotonic() < end:
        m = link.recv_match(type=["MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK",
                                  "SIMSTATE", "GLOBAL_POSITION_INT", "HEARTBEAT",
                                  "STATUSTEXT", "COMMAND_ACK"], blocking=True, timeout=1)
        if m is None:
            continue
        if log.take(m):
            continue
        if m.get_type() == "MISSION_ACK" and getattr(m, "mission_type", kind) == kind:
            return m.type == mav.MAV_MISSION_ACCEPTED
        if getattr(m, "mission_type", kind) != kind:
            continue
        msg = msgs[m.seq]
        msg.target_system, msg.target_component = sysid, comp
        link.mav.send(msg)
    return False


class _Log:
    """The samples and state read off the link."""

    def __init__(self) -> None:
        self.t: list[float] = []
        self.truth: list[tuple[float, float]] = []
        self.est: list[tuple[float, float]] = []
        self.alt: list[float] = []
        self.amsl: list[float] = []
        self.armed = False
        self.mode = -1
        self.acks: dict[int, int] = {}
        self.breaches = 0
        self.texts: list[str] = []
        self._sim: tuple[float, float] | None = None

    def take(self, m) -> bool:
        kind = m.get_type()
        if kind == "SIMSTATE":
            self._sim = (m.lat / 1e7, m.lng / 1e7)
        elif kind == "GLOBAL_POSITION_INT":
            if self._sim is not None:
                self.t.append(m.time_boot_ms / 1000.0)
                self.truth.append(self._sim)
                self.est.append((m.lat / 1e7, m.lon / 1e7))
                self.alt.append(m.relative_alt / 1000.0)
                self.amsl.append(m.alt / 1000.0)
        elif kind == "HEARTBEAT" and m.get_srcComponent() == 1:
            self.armed, self.mode = bool(m.base_mode & 128), int(m.custom_mode)
        elif kind == "COMMAND_ACK":
            self.acks[int(m.command)] = int(m.result)
        elif kind == "FENCE_STATUS":
            self.breaches = max(self.breaches, int(m.breach_count))
        elif kind == "STATUSTEXT":
            self.texts.append(m.text)
        else:
            return False
        return True

    def wait(self, link, seconds: float, until=None) -> None:
        """Read the link for ``seconds`` of wall time, or until ``until()`` holds."""
        end = time.monotonic() + seconds
        while time.monotonic() < end and not (until is not None and until()):
            m = link.recv_match(blocking=True, timeout=0.2)
            if m is not None:
                self.take(m)

    def flight(self, accepted: bool, items: int) -> Flight:
        return Flight(np.asarray(self.t), np.asarray(self.truth).reshape(-1, 2),
                      np.asarray(self.est).reshape(-1, 2), np.asarray(self.alt),
                      np.asarray(self.amsl), accepted, items, self.breaches, self.texts)


def local_track(flight: Flight, frame, estimate: bool = True, airborne: bool = True):
    """The flight's positions in ``frame``'s local metres (``(n, 2)``), the autopilot's
    estimate or the simulator's truth, while airborne."""
    pts = flight.estimate if estimate else flight.truth
    keep = np.ones(len(pts), bool)
    if airborne:
        t0, t1 = flight.airborne()
        keep = (flight.t >= t0) & (flight.t <= t1)
    from .geo import LONLAT, transformer

    x, y = transformer(LONLAT, frame.local).transform(pts[keep, 1], pts[keep, 0])
    return np.column_stack([x, y])



@dataclass(frozen=True)
class Judgement:
    """A flight held to its plan (metres, seconds): SITL's take-off-to-touchdown time, the
    closest the autopilot's estimate and the simulator's truth came to any exclusion fence
    (the zones), how far the estimate went outside the inclusion fence (0 inside) and the
    least room it kept inside it."""

    flown_s: float
    closest_zone_m: float | None
    closest_zone_truth_m: float | None
    outside_fence_m: float
    fence_room_m: float
    breaches: int
    accepted: bool


def judge(plan: dict, flight: Flight) -> Judgement:
    """:class:`Judgement` of ``flight`` against the ``.plan`` document it flew: its zones and
    its inclusion fence are the plan's own fence polygons, in a frame centred on home."""
    import shapely
    from shapely.geometry import MultiPolygon, Polygon

    from .geo import LONLAT, transformer

    lat0, lon0, _ = plan["mission"]["plannedHomePosition"]
    crs = (f"+proj=tmerc +lat_0={lat0} +lon_0={lon0} +k=1 +x_0=0 +y_0=0 +ellps=WGS84 "
           "+units=m +no_defs")
    to = transformer(LONLAT, crs).transform

    def local(latlon: np.ndarray) -> np.ndarray:
        x, y = to(latlon[:, 1], latlon[:, 0])
        return np.column_stack([x, y])

    polys = {True: [], False: []}
    for f in plan["geoFence"]["polygons"]:
        polys[bool(f["inclusion"])].append(Polygon(local(np.asarray(f["polygon"], float))))
    t0, t1 = flight.airborne()
    up = (flight.t >= t0) & (flight.t <= t1)
    est = shapely.points(local(flight.estimate[up]))
    truth = shapely.points(local(flight.truth[up]))
    zones = MultiPolygon(polys[False]) if polys[False] else None
    fence = shapely.union_all(polys[True])
    outside = shapely.distance(fence, est)
    room = shapely.distance(fence.boundary, est)
    return Judgement(
        t1 - t0,
        None if zones is None else float(shapely.distance(zones, est).min()),
        None if zones is None else float(shapely.distance(zones, truth).min()),
        float(outside.max()), float(np.where(outside > 0, 0.0, room).min()), flight.breaches,
        flight.accepted)


__all__ = [
    "AUTO",
    "FENCE_EXCLUSION",
    "FENCE_INCLUSION",
    "GUIDED",
    "Flight",
    "Judgement",
    "binary",
    "fly",
    "judge",
    "local_track",
    "plan_items",
]
